# GoogleTest suites of the geometry, and the benchmark programs.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(NNSVolumeUnitTests
  Unit/NNSExteriorSelfCheck.cxx
  Unit/TestBadInput.cxx
  Unit/TestCellTetrahedra.cxx
  Unit/TestCurvedCells.cxx
  Unit/TestDeterminism.cxx
  Unit/TestExactSort.cxx
  Unit/TestExteriorSpace.cxx
  Unit/TestFanBuilder.cxx
  Unit/TestGraphAlgorithms.cxx
  Unit/TestOpacityTable.cxx
  Unit/TestOracle.cxx
  Unit/TestPairTests.cxx
  Unit/TestPreIntegrationTable.cxx
  Unit/TestRayIntegral.cxx
  Unit/TestRoughSort.cxx
  Unit/TestScalarColors.cxx
  Unit/TestSegmentTable.cxx
  Unit/TestTetrahedronProjection.cxx
  Unit/TestViewPoints.cxx)
# The private classes the tests reach come from the modules' object libraries (the same
# objects the libraries are made of).
target_link_libraries(NNSVolumeUnitTests
  PRIVATE
    NNSVolumeSortingPrivate
    NNSVolumeRenderingPrivate
    NNSVolume::Sorting
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonMath
    VTK::CommonSystem
    VTK::CommonTransforms
    VTK::FiltersGeneral
    VTK::FiltersSources
    VTK::IOXML
    VTK::RenderingCore
    GTest::gtest_main)
target_include_directories(NNSVolumeUnitTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Common")
target_compile_definitions(NNSVolumeUnitTests
  PRIVATE NNSVOLUME_TEST_DATA="${PROJECT_SOURCE_DIR}/Testing/Data")
gtest_discover_tests(NNSVolumeUnitTests
  TEST_PREFIX "NNSVolumeUnit."
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS "NNSVolume;GTest")
# Every unit test once more, all in one process: a test that changes the process's state
# (VTK's global warning display, say) fails the tests after it here, where one process per
# test would hide it.
add_test(NAME NNSVolumeUnit.AllInOneProcess COMMAND NNSVolumeUnitTests)
set_tests_properties(NNSVolumeUnit.AllInOneProcess PROPERTIES LABELS "NNSVolume;GTest")

# The same orders in separate processes: STDThread with 1 and 2 threads and the build's
# default backend (Sequential in ParaView's VTK, TBB in Debian's 9.1) with 2 threads each
# write a hash of every case's order (TestDeterminism.cxx); the last test compares them.
set(_nns_fingerprints "${CMAKE_CURRENT_BINARY_DIR}/Determinism")
file(MAKE_DIRECTORY "${_nns_fingerprints}")
set(_nns_runs "STDThread-1;STDThread-2;default-2")
set(_nns_compare)
foreach(_run IN LISTS _nns_runs)
  string(REPLACE "-" ";" _parts "${_run}")
  list(GET _parts 0 _backend)
  list(GET _parts 1 _threads)
  set(_env "VTK_SMP_MAX_THREADS=${_threads}"
    "NNSVOLUME_ORDER_FINGERPRINTS=${_nns_fingerprints}/${_run}.txt")
  if(NOT _backend STREQUAL "default")
    list(APPEND _env "VTK_SMP_BACKEND_IN_USE=${_backend}")
  endif()
  add_test(NAME NNSVolume.Determinism.${_run}
    COMMAND NNSVolumeUnitTests
      "--gtest_filter=Determinism.WriteOrderFingerprints:\
BadInput.HugeAndTinyCoordinatesGiveTheSameOrder")
  set_tests_properties(NNSVolume.Determinism.${_run} PROPERTIES
    ENVIRONMENT "${_env}"
    FIXTURES_SETUP NNSVolumeFingerprints
    LABELS "NNSVolume;GTest")
  list(APPEND _nns_compare "${_nns_fingerprints}/${_run}.txt")
endforeach()
add_test(NAME NNSVolume.Determinism.SameOrderEveryRun
  COMMAND "${CMAKE_COMMAND}" "-DFILES=${_nns_compare}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Unit/CompareFingerprints.cmake")
set_tests_properties(NNSVolume.Determinism.SameOrderEveryRun PROPERTIES
  FIXTURES_REQUIRED NNSVolumeFingerprints
  LABELS "NNSVolume;GTest")

# The sources laid out as .clang-format says (VTK's layout; clang-format-14 is installed
# with the other dependencies).
find_program(NNSVOLUME_CLANG_FORMAT NAMES clang-format-14 DOC "clang-format for NNSVolume.Format")
if (NNSVOLUME_CLANG_FORMAT)
  add_test(NAME NNSVolume.Format
    COMMAND "${CMAKE_COMMAND}" "-DCLANG_FORMAT=${NNSVOLUME_CLANG_FORMAT}"
      "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckFormat.cmake")
  set_tests_properties(NNSVolume.Format PROPERTIES LABELS "NNSVolume")
else ()
  message(WARNING "clang-format-14 not found: the NNSVolume.Format test is left out")
endif ()

# The limits that keep the libraries readable: no function over 150 lines, no source file
# over 900 (Module/function-lengths.py --check), and the checker's own test.
add_test(NAME NNSVolume.SourceLimits
  COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Module/function-lengths.py" --check
    "${PROJECT_SOURCE_DIR}/Sorting" "${PROJECT_SOURCE_DIR}/Rendering")
add_test(NAME NNSVolume.SourceLimitsChecker
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Tools/TestSourceLimits.py")
set_tests_properties(NNSVolume.SourceLimits NNSVolume.SourceLimitsChecker
  PROPERTIES LABELS "NNSVolume")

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
