vtk_module_scan(
  MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  REQUEST_MODULES  NNSVolume::ParaView
  PROVIDES_MODULES nnsvolume_paraview_modules)
vtk_module_build(
  MODULES             ${nnsvolume_paraview_modules}
  PACKAGE             NNSVolumeParaView
  INSTALL_HEADERS     OFF
  CMAKE_DESTINATION   "${NNSVOLUME_CMAKE_DESTINATION}")

paraview_add_plugin(NNSVolume
  VERSION "${PROJECT_VERSION}"
  MODULES NNSVolume::ParaView NNSVolume::Sorting NNSVolume::Rendering
  SERVER_MANAGER_XML NNSVolume.xml
  XML_DOCUMENTATION OFF)
