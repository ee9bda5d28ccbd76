vtk_module_add_module(NNSVolume::Rendering
  CLASSES
    vtkNNSProjectedTetrahedraMapper)
