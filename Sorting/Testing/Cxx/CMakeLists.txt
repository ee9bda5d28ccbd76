vtk_add_test_cxx(NNSVolumeSortingCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestNNSPistonSource.cxx
  TestNNSVisibilityOrder.cxx
  TestNNSVisibilitySortRough.cxx)
vtk_test_cxx_executable(NNSVolumeSortingCxxTests tests)
target_include_directories(NNSVolumeSortingCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Common")
