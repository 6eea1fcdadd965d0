# ui/inspector sources (kg_ui): the inspector panel, its per-type parameter editors,
# how a picked file is stored, and the device picker of a live source's URI.
target_sources(kg_ui PRIVATE
  inspector.h inspector.cpp
  param_editors.h param_editors.cpp
  file_paths.h file_paths.cpp
  device_choices.h device_choices.cpp
  device_picker.h device_picker.cpp)
