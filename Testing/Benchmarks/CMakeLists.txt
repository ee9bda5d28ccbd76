# Benchmark programs: they print tables and are run by `make bench`
# (Testing/Benchmarks/run_benchmarks.py, see docs/benchmarks.md) or by hand, never by ctest.
# Each takes named options; --help lists them.
set(nnsvolume_benchmark_vtk_modules
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonSystem
  VTK::FiltersGeneral
  VTK::ImagingCore
  VTK::IOXML
  VTK::RenderingCore)

add_executable(NNSVolumeBenchmarkSort BenchmarkSort.cxx)
target_link_libraries(NNSVolumeBenchmarkSort
  PRIVATE
    NNSVolume::Sorting
    ${nnsvolume_benchmark_vtk_modules})
target_compile_definitions(NNSVolumeBenchmarkSort
  PRIVATE NNSVOLUME_TEST_DATA="${PROJECT_SOURCE_DIR}/Testing/Data")

add_executable(NNSVolumeBenchmarkRender BenchmarkRender.cxx)
target_link_libraries(NNSVolumeBenchmarkRender
  PRIVATE
    NNSVolume::Rendering
    ${nnsvolume_benchmark_vtk_modules}
    VTK::RenderingOpenGL2
    VTK::RenderingVolume
    VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS NNSVolumeBenchmarkRender
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

add_executable(NNSVolumeBenchmarkSortMemory BenchmarkSortMemory.cxx)
target_link_libraries(NNSVolumeBenchmarkSortMemory
  PRIVATE
    NNSVolume::Sorting
    ${nnsvolume_benchmark_vtk_modules})

# Writes the wavelets above as .vtu files once, for --wavelet-dir.
add_executable(NNSVolumeBenchmarkWavelets BenchmarkWavelets.cxx)
target_link_libraries(NNSVolumeBenchmarkWavelets
  PRIVATE
    ${nnsvolume_benchmark_vtk_modules})
