# Figure 7 of the paper: one test per panel, the same program with --case.
foreach (case IN ITEMS a b c d e parallel inside)
  set(TestNNSFigure7_${case}_ARGS --case ${case})
endforeach ()

vtk_add_test_cxx(NNSVolumeRenderingCxxTests tests
  NO_DATA
  TestNNSProjectedTetrahedraMapper.cxx
  TestNNSExactness.cxx,NO_VALID
  TestNNSProjectedTetrahedraFeatures.cxx,NO_VALID
  TestNNSBadInput.cxx,NO_VALID
  TestNNSFigure7_a,TestNNSFigure7.cxx
  TestNNSFigure7_b,TestNNSFigure7.cxx
  TestNNSFigure7_c,TestNNSFigure7.cxx
  TestNNSFigure7_d,TestNNSFigure7.cxx
  TestNNSFigure7_e,TestNNSFigure7.cxx
  TestNNSFigure7_parallel,TestNNSFigure7.cxx
  TestNNSFigure7_inside,TestNNSFigure7.cxx)
vtk_test_cxx_executable(NNSVolumeRenderingCxxTests tests RENDERING_FACTORY)
target_compile_definitions(NNSVolumeRenderingCxxTests
  PRIVATE NNSVOLUME_TEST_DATA="${PROJECT_SOURCE_DIR}/Testing/Data")
