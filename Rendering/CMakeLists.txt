vtk_module_add_module(NNSVolume::Rendering
  CLASSES
    vtkNNSProjectedTetrahedraMapper
  SOURCES
    vtkNNSCellTetrahedra.cxx
  PRIVATE_HEADERS
    vtkNNSCellTetrahedra.h
    vtkNNSRayIntegral.h)
