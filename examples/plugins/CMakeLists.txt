# Both example node plugins in one build, out of the Kinegraph tree, against an
# installed SDK:
#   cmake -S examples/plugins -B build-plugins -DCMAKE_PREFIX_PATH=/where/the/sdk/is
#   cmake --build build-plugins
# Each folder also builds alone (cmake -S examples/plugins/one_euro ...).
cmake_minimum_required(VERSION 3.24)
project(KinegraphExamplePlugins LANGUAGES CXX)

add_subdirectory(one_euro)
add_subdirectory(latency)
