# The libFuzzer harness of the visibility sort (NNSVOLUME_FUZZ, make test-fuzz).
add_executable(NNSVolumeFuzzSort FuzzSort.cxx)
target_link_libraries(NNSVolumeFuzzSort
  PRIVATE
    NNSVolume::Sorting
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonTransforms
    VTK::IOXML
    VTK::RenderingCore)
# libFuzzer's main() and its runtime: the harness only (the libraries are built with
# fuzzer-no-link, see the top CMakeLists.txt).
target_link_options(NNSVolumeFuzzSort PRIVATE -fsanitize=fuzzer)
set_target_properties(NNSVolumeFuzzSort PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Fuzz")
