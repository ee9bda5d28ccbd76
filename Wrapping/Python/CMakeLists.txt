# The nnsvolume Python package: the wrapped modules (nnsvolume.NNSVolumeSorting,
# nnsvolume.NNSVolumeRendering) plus the pure-Python helpers and the command line.
# VTK 9.2 installs the wrapping's load header (named after TARGET) where it is told; 9.1
# has no HEADERS_DESTINATION and puts it in include/.
set(nnsvolume_python_headers_destination)
if (VTK_VERSION VERSION_GREATER_EQUAL 9.2)
  set(nnsvolume_python_headers_destination
    HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/nnsvolume")
endif ()
vtk_module_wrap_python(
  MODULES             ${nnsvolume_modules}
  TARGET              NNSVolume::PythonModules
  WRAPPED_MODULES     nnsvolume_wrapped_modules
  PYTHON_PACKAGE      nnsvolume
  MODULE_DESTINATION  "${NNSVOLUME_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION   "${NNSVOLUME_CMAKE_DESTINATION}"
  INSTALL_EXPORT      NNSVolumePython
  BUILD_STATIC        OFF
  INSTALL_HEADERS     ON
  ${nnsvolume_python_headers_destination})

# The wrapping makes no __init__.py; ours is generated so it carries the version.
configure_file(nnsvolume/__init__.py.in "${CMAKE_CURRENT_BINARY_DIR}/nnsvolume/__init__.py" @ONLY)
set(nnsvolume_python_sources
  "${CMAKE_CURRENT_BINARY_DIR}/nnsvolume/__init__.py"
  "${CMAKE_CURRENT_SOURCE_DIR}/nnsvolume/__main__.py"
  "${CMAKE_CURRENT_SOURCE_DIR}/nnsvolume/cli.py"
  "${CMAKE_CURRENT_SOURCE_DIR}/nnsvolume/scene.py")

set(nnsvolume_python_outputs)
foreach (source IN LISTS nnsvolume_python_sources)
  get_filename_component(name "${source}" NAME)
  set(output "${NNSVOLUME_PYTHON_BUILD_DIR}/nnsvolume/${name}")
  add_custom_command(
    OUTPUT  "${output}"
    DEPENDS "${source}"
    COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${source}" "${output}"
    COMMENT "Copying nnsvolume/${name} to the build tree")
  list(APPEND nnsvolume_python_outputs "${output}")
endforeach ()
add_custom_target(nnsvolume_python_package ALL DEPENDS ${nnsvolume_python_outputs})

install(FILES ${nnsvolume_python_sources}
  DESTINATION "${NNSVOLUME_PYTHON_DESTINATION}/nnsvolume"
  COMPONENT python)
# The `nnsvolume` command.
install(PROGRAMS "${CMAKE_CURRENT_SOURCE_DIR}/nnsvolume-launcher"
  DESTINATION "${CMAKE_INSTALL_BINDIR}"
  RENAME nnsvolume
  COMPONENT python)

# `build/bin/nnsvolume`: the command run from the build tree, with the build tree's package.
configure_file(nnsvolume-build-launcher.in "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/nnsvolume"
  @ONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
  WORLD_READ WORLD_EXECUTE)

if (BUILD_TESTING)
  nnsvolume_add_python_test(NNSVolume::Python-TestCommandLine
    "${CMAKE_CURRENT_SOURCE_DIR}/Testing/TestCommandLine.py")
endif ()
