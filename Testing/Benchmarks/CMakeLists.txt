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
    VTK::RenderingCore)
