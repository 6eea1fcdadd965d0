# A Kinegraph node plugin: a MODULE library linking Kinegraph::graph, built with
# AUTOMOC (its root object carries Q_PLUGIN_METADATA, whose JSON is latency.json).
cmake_minimum_required(VERSION 3.24)
project(KinegraphLatency VERSION 1.0.0 LANGUAGES CXX)

find_package(Kinegraph 0.1 REQUIRED)

add_library(kinegraph-latency MODULE latency_plugin.cpp predict_ahead.h latency.json)
target_link_libraries(kinegraph-latency PRIVATE Kinegraph::graph)
set_target_properties(kinegraph-latency PROPERTIES AUTOMOC ON PREFIX "lib")
