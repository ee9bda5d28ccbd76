add_subdirectory(Cxx)
if (NNSVOLUME_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
