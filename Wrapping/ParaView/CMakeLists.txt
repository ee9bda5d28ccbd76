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
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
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
  if (NNSVOLUME_SANITIZER_PRELOAD)
    set_property(TEST NNSVolume-ParaViewPlugin APPEND PROPERTY
      ENVIRONMENT "LD_PRELOAD=${NNSVOLUME_SANITIZER_PRELOAD}" "ASAN_OPTIONS=detect_leaks=0")
  endif ()
endif ()
