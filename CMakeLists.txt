cmake_minimum_required(VERSION 3.24)
project(Kinegraph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(KG_WERROR "Treat warnings as errors" OFF)
set(KG_SANITIZE "" CACHE STRING "Sanitizers to build with: empty, address (ASan+UBSan) or thread")
option(KG_BUILD_TESTS "Build the QtTest suites" ON)
option(KG_BUILD_BENCH "Build the benchmarks" ON)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets ShaderTools Test)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

set(CMAKE_AUTOMOC ON)

# Warnings for our own targets only.
add_library(kg_warnings INTERFACE)
target_compile_options(kg_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-deprecated-enum-enum-conversion)
if(KG_WERROR)
  target_compile_options(kg_warnings INTERFACE -Werror)
endif()

if(KG_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(KG_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT KG_SANITIZE STREQUAL "")
  message(FATAL_ERROR "KG_SANITIZE must be empty, 'address' or 'thread', not '${KG_SANITIZE}'")
endif()

# Plugins built by this tree land here so tests and the apps find them.
set(KG_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)

add_subdirectory(io)
add_subdirectory(graph)
add_subdirectory(fitting)
add_subdirectory(body)
add_subdirectory(mocap)
add_subdirectory(take)
add_subdirectory(capture)
add_subdirectory(synthetic)
add_subdirectory(devices)
add_subdirectory(nodes)
add_subdirectory(ui)
add_subdirectory(app)

if(KG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
