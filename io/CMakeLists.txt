# Bounded input: the one file reader of every format and the quoting of user input
# in messages; line splitting for the text readers. QtCore only; below every other library.
add_library(kg_io STATIC bounded_file.h bounded_file.cpp text_lines.h text_lines.cpp input_bounds.h)
target_link_libraries(kg_io PUBLIC Qt6::Core PRIVATE kg_warnings)
target_include_directories(kg_io PUBLIC ${CMAKE_SOURCE_DIR})
