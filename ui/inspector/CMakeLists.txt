# ui/inspector sources (kg_ui): the inspector panel, its per-type parameter editors
# and how a picked file is stored.
target_sources(kg_ui PRIVATE
  inspector.h inspector.cpp
  param_editors.h param_editors.cpp
  file_paths.h file_paths.cpp)
