nnsvolume_add_python_test(NNSVolume::RenderingPython-TestNNSRenderPython
  "${CMAKE_CURRENT_SOURCE_DIR}/TestNNSRenderPython.py"
  "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline/TestNNSRenderPython.png")
