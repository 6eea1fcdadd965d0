# The runners every front end shares (kinegraph-cli's commands, the editor, benches):
# offline and live runs, source capture, calibration, eval and eval --cv, fit
# training and reports, graph editing by --set. Plain option structs in, results or
# runs::RunError out; no command-line parsing and no ui/ here.
add_library(kg_runs STATIC
  run_error.h
  node_plugins.h node_plugins.cpp
  tracker_validity.h tracker_validity.cpp
  offline_run.h offline_run.cpp
  graph_edit.h graph_edit.cpp
  source_capture.h source_capture.cpp
  calibration_run.h calibration_run.cpp
  mocap_input.h mocap_input.cpp
  eval_run.h eval_run.cpp
  eval_cv.h eval_cv.cpp
  fit_training.h fit_training.cpp
  fit_report.h fit_report.cpp
)
target_link_libraries(kg_runs PUBLIC kg_model kg_nodes kg_capture kg_fitting kg_io kg_devices PRIVATE kg_warnings)
