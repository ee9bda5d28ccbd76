# The NNSVolume ParaView 5.11 plugin, built in the same configuration as the modules
# (the project builds against ParaView's VTK): the NNS volume representation and the
# NNSVisibilityOrder filter.
find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager RemotingViews)

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  nnsvolume_plugins
  ENABLE_BY_DEFAULT ON)

paraview_plugin_build(
  PLUGINS              ${nnsvolume_plugins}
  AUTOLOAD             ${nnsvolume_plugins}
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  TARGET               NNSVolume::ParaViewPlugins
  HEADERS_DESTINATION  "${CMAKE_INSTALL_INCLUDEDIR}/nnsvolume")


if (BUILD_TESTING)
  # pvpython (python3-paraview's, under the Xvfb of make test) with a builtin session.
  find_program(NNSVOLUME_PVPYTHON pvpython REQUIRED)
  add_test(NAME NNSVolume-ParaViewPlugin
    COMMAND "${NNSVOLUME_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/Testing/TestNNSVolumePlugin.py"
      "$<TARGET_FILE:NNSVolume>"
      "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data/Baseline/TestNNSVolumePlugin.png"
      "${PROJECT_SOURCE_DIR}/Testing/Data/openfoam/flange-case/case.foam")
  set_tests_properties(NNSVolume-ParaViewPlugin PROPERTIES
    LABELS "NNSVolume;ParaView"
    ENVIRONMENT "NNSVOLUME_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary")
  # "NNS Volume" under `mpiexec -n 2 pvbatch` and in a pvserver driven by a pvpython
  # client, each against one builtin pvbatch process (TestNNSVolumeParallel.py).
  find_program(NNSVOLUME_MPIEXEC mpiexec REQUIRED)
  find_program(NNSVOLUME_PVBATCH pvbatch REQUIRED)
  find_program(NNSVOLUME_PVSERVER pvserver REQUIRED)
  set(nnsvolume_paraview_tests NNSVolume-ParaViewPlugin)
  foreach (mode IN ITEMS mpi client-server)
    set(name "NNSVolume-ParaView-${mode}")
    add_test(NAME "${name}"
      COMMAND "${Python3_EXECUTABLE}"
        "${CMAKE_CURRENT_SOURCE_DIR}/Testing/TestNNSVolumeParallel.py" "${mode}"
        "$<TARGET_FILE:NNSVolume>" "${CMAKE_BINARY_DIR}/Testing/Temporary")
    # Three pvbatch/pvserver processes at a time on a 2-core machine: alone, so that the
    # rest of the suite does not slow it past its timeouts.
    set_tests_properties("${name}" PROPERTIES
      LABELS "NNSVolume;ParaView"
      RUN_SERIAL ON
      TIMEOUT 600)
    list(APPEND nnsvolume_paraview_tests "${name}")
  endforeach ()
  if (NNSVOLUME_SANITIZER_PRELOAD)
    foreach (name IN LISTS nnsvolume_paraview_tests)
      set_property(TEST "${name}" APPEND PROPERTY
        ENVIRONMENT "LD_PRELOAD=${NNSVOLUME_SANITIZER_PRELOAD}" "ASAN_OPTIONS=detect_leaks=0")
    endforeach ()
  endif ()
endif ()
