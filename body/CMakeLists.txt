# Body kinematics shared by nodes, capture, synthetic, evaluation and fitting: the
# skeleton definition, body dimensions, the swivel (UA) definition, two-bone IK, Euler
# angles, the golf swing-phase classifier.
# Layer: after graph/ (value types), before mocap/, take/, capture/, synthetic/,
# devices/ and nodes/. QtCore + Eigen.
add_library(kg_body STATIC
  euler.h euler.cpp
  skeleton.h skeleton.cpp
  body_file.h body_file.cpp
  body_bounds.h body_bounds.cpp
  body_value.h
  swivel.h swivel.cpp
  swivel_features.h swivel_features.cpp
  swivel_model.h swivel_model.cpp
  swivel_model_fit.h swivel_model_fit.cpp
  foot_sensor.h foot_sensor.cpp
  pivot_calibration.h pivot_calibration.cpp
  anthropometry.h anthropometry.cpp
  tracker_calibration.h tracker_calibration.cpp
  two_bone_ik.h two_bone_ik.cpp
  regression.h regression.cpp
  fit_set.h fit_set.cpp
  swing_phase.h swing_phase.cpp
  unity_frame.h unity_frame.cpp
  humanoid_bones.h humanoid_bones.cpp
)
target_link_libraries(kg_body PUBLIC kg_graph kg_fitting PRIVATE kg_warnings)
