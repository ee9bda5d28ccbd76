# The NNSVolume.Format test: every C++ source and header of the project laid out as the
# top-level .clang-format says (VTK's layout).  -DCLANG_FORMAT=... -DSOURCE_DIR=...
file(GLOB_RECURSE sources RELATIVE "${SOURCE_DIR}"
  "${SOURCE_DIR}/Sorting/*.h" "${SOURCE_DIR}/Sorting/*.cxx"
  "${SOURCE_DIR}/Rendering/*.h" "${SOURCE_DIR}/Rendering/*.cxx"
  "${SOURCE_DIR}/Testing/*.h" "${SOURCE_DIR}/Testing/*.cxx"
  "${SOURCE_DIR}/Wrapping/*.h" "${SOURCE_DIR}/Wrapping/*.cxx")
list(LENGTH sources count)
execute_process(
  COMMAND "${CLANG_FORMAT}" --dry-run -Werror ${sources}
  WORKING_DIRECTORY "${SOURCE_DIR}"
  RESULT_VARIABLE result
  ERROR_VARIABLE errors)
if (NOT result EQUAL 0)
  string(REGEX MATCHALL "[^\n]*: error: [^\n]*" lines "${errors}")
  list(LENGTH lines wrong)
  string(REPLACE ";" "\n" lines "${lines}")
  message(FATAL_ERROR "${wrong} places are not formatted as .clang-format says; fix them with\n"
    "  clang-format-14 -i $(git ls-files '*.h' '*.cxx')\n${lines}")
endif ()
message(STATUS "${count} files formatted as .clang-format says")
