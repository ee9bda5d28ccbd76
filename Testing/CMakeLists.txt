# GoogleTest suites of the geometry, and the benchmark programs.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(NNSVolumeUnitTests
  Unit/TestBadInput.cxx
  Unit/TestExactSort.cxx
  Unit/TestOracle.cxx
  Unit/TestPairTests.cxx
  Unit/TestRayIntegral.cxx
  Unit/TestRoughSort.cxx)
target_link_libraries(NNSVolumeUnitTests
  PRIVATE
    NNSVolume::Sorting
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonTransforms
    VTK::FiltersGeneral
    VTK::IOXML
    VTK::RenderingCore
    GTest::gtest_main)
# The renderer's private header-only pieces are tested here too.
target_include_directories(NNSVolumeUnitTests
  PRIVATE "${PROJECT_SOURCE_DIR}/Rendering" "${CMAKE_CURRENT_SOURCE_DIR}/Common")
target_compile_definitions(NNSVolumeUnitTests
  PRIVATE NNSVOLUME_TEST_DATA="${PROJECT_SOURCE_DIR}/Testing/Data")
gtest_discover_tests(NNSVolumeUnitTests
  TEST_PREFIX "NNSVolumeUnit."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS "NNSVolume;GTest")

add_subdirectory(Benchmarks)

# find_package(NNSVolume) from another project, against an install of this build.
add_test(NAME NNSVolume.InstalledPackage
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Package"
    "-DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary/InstalledPackage"
    "-DVTK_DIR=${VTK_DIR}"
    "-DSANITIZE_FLAGS=$<$<BOOL:${NNSVOLUME_SANITIZE}>:-fsanitize=address,undefined>"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Package/TestInstalledPackage.cmake")
set_tests_properties(NNSVolume.InstalledPackage PROPERTIES LABELS "NNSVolume;Package")
