# GoogleTest suites of the geometry, and the benchmark programs.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(NNSVolumeUnitTests
  Unit/TestRoughSort.cxx)
target_link_libraries(NNSVolumeUnitTests
  PRIVATE
    NNSVolume::Sorting
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonTransforms
    VTK::RenderingCore
    GTest::gtest_main)
gtest_discover_tests(NNSVolumeUnitTests
  TEST_PREFIX "NNSVolumeUnit."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS "NNSVolume;GTest")

add_subdirectory(Benchmarks)
