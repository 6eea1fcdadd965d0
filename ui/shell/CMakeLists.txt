# ui/shell: the main window, docks, files, autosave, transport, problems.
target_sources(kg_ui PRIVATE
  autosave.h autosave.cpp
  problems_panel.h problems_panel.cpp
  transport.h transport.cpp
  transport_icons.h transport_icons.cpp
  undo_routing.h undo_routing.cpp
  recording.h recording.cpp
  performer_calibration.h performer_calibration.cpp
  calibration_dialog.h calibration_dialog.cpp
  main_window.h main_window.cpp main_window_files.cpp)
