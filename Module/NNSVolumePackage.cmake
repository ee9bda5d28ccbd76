# The CMake package of an installed NNSVolume: find_package(NNSVolume) then link
# NNSVolume::Sorting or NNSVolume::Rendering.
include(CMakePackageConfigHelpers)

set(NNSVOLUME_BUILD_VTK_DIR "${VTK_DIR}")
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/NNSVolumeConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/${NNSVOLUME_CMAKE_DESTINATION}/NNSVolumeConfig.cmake"
  INSTALL_DESTINATION "${NNSVOLUME_CMAKE_DESTINATION}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${NNSVOLUME_CMAKE_DESTINATION}/NNSVolumeConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMajorVersion)
install(
  FILES
    "${CMAKE_BINARY_DIR}/${NNSVOLUME_CMAKE_DESTINATION}/NNSVolumeConfig.cmake"
    "${CMAKE_BINARY_DIR}/${NNSVOLUME_CMAKE_DESTINATION}/NNSVolumeConfigVersion.cmake"
  DESTINATION "${NNSVOLUME_CMAKE_DESTINATION}"
  COMPONENT development)
