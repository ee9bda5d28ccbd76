vtk_module_add_module(NNSVolume::Sorting
  CLASSES
    vtkNNSPistonSource
    vtkNNSVisibilitySort)
