# CMake helpers of the NNSVolume project.

# The VTK components the modules, their tests and the Python package use.  Listing them
# (rather than finding ParaView with no components) keeps ParaView's Qt parts out.
set(NNSVOLUME_VTK_COMPONENTS
  CommonCore
  CommonDataModel
  CommonExecutionModel
  CommonMath
  CommonSystem
  CommonTransforms
  FiltersCore
  FiltersGeneral
  FiltersSources
  IOImage
  IOLegacy
  IOXML
  ImagingCore
  InteractionStyle
  RenderingCore
  RenderingOpenGL2
  RenderingVolume
  RenderingVolumeOpenGL2
  TestingCore
  TestingRendering)

# Find the project's one VTK.  With no VTK_DIR given this is the VTK that ParaView carries
# (Debian: <libdir>/cmake/paraview-5.11/vtk); a plain VTK >= 9.1 is used when VTK_DIR points
# at it.
macro(nnsvolume_find_vtk)
  if (NOT VTK_DIR)
    find_path(NNSVOLUME_PARAVIEW_CMAKE_DIR
      NAMES paraview-config.cmake
      PATH_SUFFIXES
        lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11
        lib/cmake/paraview-5.11
      DOC "ParaView's CMake package folder, whose vtk/ subfolder holds ParaView's VTK")
    if (NNSVOLUME_PARAVIEW_CMAKE_DIR)
      set(VTK_DIR "${NNSVOLUME_PARAVIEW_CMAKE_DIR}/vtk" CACHE PATH "VTK's CMake package folder")
    endif ()
  endif ()
  find_package(VTK 9.1 REQUIRED
    COMPONENTS ${NNSVOLUME_VTK_COMPONENTS}
    OPTIONAL_COMPONENTS Python WrappingPythonCore)
  message(STATUS "NNSVolume: VTK ${VTK_VERSION} from ${VTK_DIR}")
endmacro()

# Run a Python test with the system interpreter (vtk_add_test_python's default one passes
# --enable-bt, which /usr/bin/python3 rejects) with the build tree's package on the path.
# NNSVOLUME_TEST_PYTHONPATH and NNSVOLUME_TEST_LIBRARY_PATH add the Python modules and
# libraries of a VTK outside the system paths (the plain-VTK configuration of `make test`).
set(NNSVOLUME_TEST_PYTHONPATH "" CACHE STRING "Extra PYTHONPATH for the Python tests (a private VTK)")
set(NNSVOLUME_TEST_LIBRARY_PATH "" CACHE STRING "Extra LD_LIBRARY_PATH for the tests (a private VTK)")
function(nnsvolume_add_python_test name script)
  add_test(NAME "${name}"
    COMMAND "${Python3_EXECUTABLE}" "${script}" ${ARGN})
  set(python_path "${NNSVOLUME_PYTHON_BUILD_DIR}")
  if (NNSVOLUME_TEST_PYTHONPATH)
    string(APPEND python_path ":${NNSVOLUME_TEST_PYTHONPATH}")
  endif ()
  set(environment
    "PYTHONPATH=${python_path}"
    "NNSVOLUME_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary"
    "NNSVOLUME_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if (NNSVOLUME_TEST_LIBRARY_PATH)
    list(APPEND environment "LD_LIBRARY_PATH=${NNSVOLUME_TEST_LIBRARY_PATH}")
  endif ()
  if (NNSVOLUME_SANITIZER_PRELOAD)
    # The interpreter itself leaks by design at exit: errors are checked, leaks are not.
    list(APPEND environment "LD_PRELOAD=${NNSVOLUME_SANITIZER_PRELOAD}" "ASAN_OPTIONS=detect_leaks=0")
  endif ()
  set_tests_properties("${name}" PROPERTIES
    LABELS "NNSVolume;Python"
    ENVIRONMENT "${environment}"
    SKIP_RETURN_CODE 125)
endfunction()

# The folder, relative to CMAKE_INSTALL_PREFIX, from which Python3_EXECUTABLE imports
# packages installed under that prefix (Debian patches sysconfig with its own schemes).
function(nnsvolume_python_destination out)
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" -c [=[
import os, sys, sysconfig
prefix = os.path.normpath(sys.argv[1])
schemes = sysconfig.get_scheme_names()
if prefix == "/usr" and "deb_system" in schemes:
    path = sysconfig.get_path("purelib", "deb_system", vars={"base": "/usr", "platbase": "/usr"})
elif prefix == "/usr/local" and "posix_local" in schemes:
    path = sysconfig.get_path("purelib", "posix_local", vars={"base": "/usr", "platbase": "/usr"})
else:
    path = sysconfig.get_path("purelib", "posix_prefix", vars={"base": prefix, "platbase": prefix})
print(os.path.relpath(path, prefix), end="")
]=] "${CMAKE_INSTALL_PREFIX}"
    OUTPUT_VARIABLE destination
    RESULT_VARIABLE result)
  if (NOT result EQUAL 0 OR NOT destination)
    set(destination "lib/python3/dist-packages")
  endif ()
  set("${out}" "${destination}" PARENT_SCOPE)
endfunction()

# The private classes of a module as an object library <name>, compiled once: the module's
# library takes its objects (SOURCES $<TARGET_OBJECTS:<name>> in vtk_module_add_module), and
# the unit tests link it to reach classes the library does not export.  It is built as the
# module's own sources are: position-independent, hidden by default, with the module's export
# macro in its building form (EXPORT_DEFINE, the module's target name followed by _EXPORTS).
#
#   nnsvolume_add_private_objects(<name> EXPORT_DEFINE <define>
#     SOURCES <file>... [LINK <target>...])
function(nnsvolume_add_private_objects name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EXPORT_DEFINE" "SOURCES;LINK")
  add_library("${name}" OBJECT ${arg_SOURCES})
  target_include_directories("${name}"
    PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}")
  target_link_libraries("${name}" PUBLIC ${arg_LINK})
  target_compile_definitions("${name}" PRIVATE "${arg_EXPORT_DEFINE}")
  set_target_properties("${name}" PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()
