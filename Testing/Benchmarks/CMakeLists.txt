# Benchmark programs: they print tables and are run by hand (see README), never by ctest.
add_executable(NNSVolumeBenchmarkSort BenchmarkSort.cxx)
target_link_libraries(NNSVolumeBenchmarkSort
  PRIVATE
    NNSVolume::Sorting
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonSystem
    VTK::FiltersGeneral
    VTK::ImagingCore
    VTK::IOXML
    VTK::RenderingCore)
target_compile_definitions(NNSVolumeBenchmarkSort
  PRIVATE NNSVOLUME_TEST_DATA="${PROJECT_SOURCE_DIR}/Testing/Data")

add_executable(NNSVolumeBenchmarkRender BenchmarkRender.cxx)
target_link_libraries(NNSVolumeBenchmarkRender
  PRIVATE
    NNSVolume::Rendering
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonSystem
    VTK::FiltersGeneral
    VTK::ImagingCore
    VTK::RenderingCore
    VTK::RenderingOpenGL2
    VTK::RenderingVolume
    VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS NNSVolumeBenchmarkRender
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

add_executable(NNSVolumeBenchmarkSortMemory BenchmarkSortMemory.cxx)
target_link_libraries(NNSVolumeBenchmarkSortMemory
  PRIVATE
    NNSVolume::Sorting
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersGeneral
    VTK::ImagingCore
    VTK::RenderingCore)
