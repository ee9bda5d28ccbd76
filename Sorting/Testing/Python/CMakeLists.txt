nnsvolume_add_python_test(NNSVolume::SortingPython-TestNNSVisibilitySortPython
  "${CMAKE_CURRENT_SOURCE_DIR}/TestNNSVisibilitySortPython.py")
