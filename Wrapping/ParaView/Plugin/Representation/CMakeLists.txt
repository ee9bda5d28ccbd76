vtk_module_add_module(NNSVolume::ParaView
  CLASSES
    vtkNNSUnstructuredGridVolumeRepresentation)
