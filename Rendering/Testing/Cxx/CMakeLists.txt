# Figure 7 of the paper: one test per panel, the same program with --case.
foreach (case IN ITEMS a b c d e parallel inside)
  set(TestNNSFigure7_${case}_ARGS --case ${case})
endforeach ()

vtk_add_test_cxx(NNSVolumeRenderingCxxTests tests
  NO_DATA
  TestNNSProjectedTetrahedraMapper.cxx
  TestNNSExactness.cxx,NO_VALID
  TestNNSRealMeshes.cxx,NO_VALID
  TestNNSProjectedTetrahedraFeatures.cxx,NO_VALID
  TestNNSBadInput.cxx,NO_VALID
  TestNNSEdgeOn.cxx,NO_VALID
  TestNNSPreIntegrated.cxx,NO_VALID
  TestNNSCurvedCells.cxx,NO_VALID
  TestNNSGLState.cxx,NO_VALID
  TestNNSFigure7_a,TestNNSFigure7.cxx
  TestNNSFigure7_b,TestNNSFigure7.cxx
  TestNNSFigure7_c,TestNNSFigure7.cxx
  TestNNSFigure7_d,TestNNSFigure7.cxx
  TestNNSFigure7_e,TestNNSFigure7.cxx
  TestNNSFigure7_parallel,TestNNSFigure7.cxx
  TestNNSFigure7_inside,TestNNSFigure7.cxx)
vtk_test_cxx_executable(NNSVolumeRenderingCxxTests tests RENDERING_FACTORY)
target_include_directories(NNSVolumeRenderingCxxTests
  PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Common" "${PROJECT_SOURCE_DIR}/Testing/Unit")
# The mapper's private split (NNSMapperPicture.h), from the module's object library.
target_link_libraries(NNSVolumeRenderingCxxTests PRIVATE NNSVolumeRenderingPrivate)
# TestNNSGLState reads the state back from OpenGL itself.
# (VTK 9.4 and later load OpenGL through glad.)
if (TARGET VTK::glad)
  target_link_libraries(NNSVolumeRenderingCxxTests PRIVATE VTK::glad)
else ()
  target_link_libraries(NNSVolumeRenderingCxxTests PRIVATE VTK::opengl)
endif ()
target_compile_definitions(NNSVolumeRenderingCxxTests
  PRIVATE NNSVOLUME_TEST_DATA="${PROJECT_SOURCE_DIR}/Testing/Data")

# Sanitizer builds: keep Mesa's driver loaded until exit so LeakSanitizer sees its memory
# as reachable (Testing/Sanitizers/KeepDriversLoaded.cxx says why).
if (NNSVOLUME_SANITIZE)
  find_file(NNSVOLUME_DRI_DRIVER swrast_dri.so
    PATHS "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri" /usr/lib/dri /usr/lib64/dri
    NO_DEFAULT_PATH)
  if (NNSVOLUME_DRI_DRIVER)
    target_sources(NNSVolumeRenderingCxxTests
      PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Sanitizers/KeepDriversLoaded.cxx")
    target_compile_definitions(NNSVolumeRenderingCxxTests
      PRIVATE NNSVOLUME_DRI_DRIVER="${NNSVOLUME_DRI_DRIVER}")
    target_link_libraries(NNSVolumeRenderingCxxTests PRIVATE ${CMAKE_DL_LIBS})
  endif ()
endif ()
