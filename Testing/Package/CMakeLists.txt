# A project that uses an installed NNSVolume, as a user's would.
cmake_minimum_required(VERSION 3.20)
project(NNSVolumeConsumer LANGUAGES C CXX)
find_package(NNSVolume REQUIRED)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE NNSVolume::Rendering)
vtk_module_autoinit(TARGETS consumer MODULES NNSVolume::Rendering)
