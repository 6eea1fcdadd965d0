# A Kinegraph node plugin: a MODULE library linking Kinegraph::graph, built with
# AUTOMOC (its root object carries Q_PLUGIN_METADATA, whose JSON is one_euro.json).
cmake_minimum_required(VERSION 3.24)
project(KinegraphOneEuro VERSION 1.0.0 LANGUAGES CXX)

find_package(Kinegraph 0.1 REQUIRED)

add_library(kinegraph-one-euro MODULE one_euro_plugin.cpp one_euro_nodes.h one_euro.json)
target_link_libraries(kinegraph-one-euro PRIVATE Kinegraph::graph)
set_target_properties(kinegraph-one-euro PROPERTIES AUTOMOC ON PREFIX "lib")
