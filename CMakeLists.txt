# NNSVolume: exact visibility sorting and projected-tetrahedra volume rendering of unstructured
# grids (Stein, Becker & Max 1994) as a VTK external module.
cmake_minimum_required(VERSION 3.20)
project(NNSVolume VERSION 0.1.0 LANGUAGES C CXX)

list(INSERT CMAKE_MODULE_PATH 0 "${CMAKE_CURRENT_SOURCE_DIR}/Module")
include(NNSVolumeHelpers)

set(BUILD_SHARED_LIBS ON CACHE BOOL "NNSVolume is always built as shared libraries" FORCE)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
include(CTest)

option(NNSVOLUME_WRAP_PYTHON "Build the nnsvolume Python package" ON)
option(NNSVOLUME_BUILD_PARAVIEW_PLUGIN "Build the ParaView plugin (needs the VTK of ParaView 5.11)" ON)
option(NNSVOLUME_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (make test-sanitize)" OFF)
option(NNSVOLUME_FUZZ "Build the libFuzzer harness of the sort, Testing/Fuzz (Clang only; make test-fuzz)" OFF)

if (NNSVOLUME_SANITIZE)
  # Our code only: VTK's libraries are not instrumented.  Python and pvpython are not
  # either, so their tests preload the ASan runtime (NNSVOLUME_SANITIZER_PRELOAD).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libasan.so
    OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libubsan.so
    OUTPUT_VARIABLE ubsan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  get_filename_component(asan_runtime "${asan_runtime}" REALPATH)
  get_filename_component(ubsan_runtime "${ubsan_runtime}" REALPATH)
  set(NNSVOLUME_SANITIZER_PRELOAD "${asan_runtime}:${ubsan_runtime}")
endif ()

if (NNSVOLUME_FUZZ)
  # libFuzzer ships with Clang only.  All of our code gets the coverage instrumentation
  # that guides the fuzzer (fuzzer-no-link) and ASan + UBSan to turn silent memory errors
  # and undefined behaviour into findings; only the harness links libFuzzer's main().
  if (NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "NNSVOLUME_FUZZ needs Clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
      "configure with CC=clang-14 CXX=clang++-14 (sh Module/install-dependencies.sh --fuzz "
      "installs them), or run make test-fuzz.")
  endif ()
  if (NNSVOLUME_SANITIZE)
    message(FATAL_ERROR "NNSVOLUME_FUZZ already builds with ASan and UBSan: leave NNSVOLUME_SANITIZE off.")
  endif ()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif ()

# The one VTK: ParaView 5.11's (VTK 9.2) by default; any VTK >= 9.1 through VTK_DIR.
nnsvolume_find_vtk()

# Where the system Python imports from under the install prefix, so that an install needs
# no PYTHONPATH: on Debian lib/python3/dist-packages for /usr, lib/python3.X/dist-packages
# for /usr/local -- not the lib/python3.X/site-packages that VTK's helper proposes.
# It follows CMAKE_INSTALL_PREFIX when that changes (make install PREFIX=... on an existing
# build tree) unless it was set by hand.
nnsvolume_python_destination(nnsvolume_default_python_destination)
if (NOT DEFINED NNSVOLUME_PYTHON_DESTINATION OR
    NNSVOLUME_PYTHON_DESTINATION STREQUAL "${NNSVOLUME_PYTHON_DESTINATION_DEFAULT}")
  set(NNSVOLUME_PYTHON_DESTINATION "${nnsvolume_default_python_destination}"
    CACHE STRING "Where the nnsvolume Python package is installed, relative to the prefix" FORCE)
endif ()
set(NNSVOLUME_PYTHON_DESTINATION_DEFAULT "${nnsvolume_default_python_destination}"
  CACHE INTERNAL "NNSVOLUME_PYTHON_DESTINATION's default for the current prefix")
set(NNSVOLUME_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/NNSVolume")
set(NNSVOLUME_PYTHON_BUILD_DIR "${CMAKE_BINARY_DIR}/${NNSVOLUME_PYTHON_DESTINATION}")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

# Tests of the modules live beside them (<Module>/Testing); VTK's module system adds those
# directories when BUILD_TESTING is on.  Baselines are plain PNG files, used in place.
set(NNSVOLUME_TEST_DATA_TARGET NNSVolumeData)
set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")

vtk_module_scan(
  MODULE_FILES        "${CMAKE_CURRENT_SOURCE_DIR}/Sorting/vtk.module"
                      "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/vtk.module"
  REQUEST_MODULES     NNSVolume::Sorting NNSVolume::Rendering
  PROVIDES_MODULES    nnsvolume_modules
  ENABLE_TESTS        "${BUILD_TESTING}")

vtk_module_build(
  MODULES             ${nnsvolume_modules}
  PACKAGE             NNSVolume
  INSTALL_EXPORT      NNSVolume
  INSTALL_HEADERS     ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/nnsvolume"
  CMAKE_DESTINATION   "${NNSVOLUME_CMAKE_DESTINATION}"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/NNSVolume"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "${PROJECT_VERSION_MAJOR}"
  TEST_DATA_TARGET    "${NNSVOLUME_TEST_DATA_TARGET}"
  TEST_INPUT_DATA_DIRECTORY  "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data"
  TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/ExternalData/Testing/Data"
  TEST_OUTPUT_DIRECTORY      "${CMAKE_CURRENT_BINARY_DIR}/Testing/Temporary")

# Only what a header exports (the NNSVOLUME*_EXPORT macros) is visible outside the
# libraries, on Linux as on Windows: the private classes stay private.
foreach (module IN ITEMS NNSVolume::Sorting NNSVolume::Rendering)
  vtk_module_set_properties("${module}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endforeach ()

if (NNSVOLUME_WRAP_PYTHON)
  add_subdirectory(Wrapping/Python)
endif ()

# The plugin only when the VTK is ParaView's.
if (NNSVOLUME_BUILD_PARAVIEW_PLUGIN AND NNSVOLUME_PARAVIEW_CMAKE_DIR AND
    VTK_DIR STREQUAL "${NNSVOLUME_PARAVIEW_CMAKE_DIR}/vtk")
  add_subdirectory(Wrapping/ParaView)
endif ()

# The fuzz harness does not need BUILD_TESTING (nor GoogleTest).
if (NNSVOLUME_FUZZ)
  add_subdirectory(Testing/Fuzz)
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
  ExternalData_Add_Target("${NNSVOLUME_TEST_DATA_TARGET}")
endif ()

include(NNSVolumePackage)
