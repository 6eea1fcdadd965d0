# Devices and motion sources. Layer rule: graph/ (for the value types), QtCore and
# Eigen only; never QtGui or QtWidgets.

# Mocap files: BVH read/write, CMU ASF/AMC read, forward kinematics, skeleton
# mapping to the body's semantic joints.
add_library(kg_mocap STATIC
  mocap/motion_clip.h mocap/motion_clip.cpp
  mocap/rotation_channels.h mocap/rotation_channels.cpp
  mocap/text_scan.h mocap/text_scan.cpp
  mocap/units.h mocap/units.cpp
  mocap/bvh_reader.h mocap/bvh_reader.cpp
  mocap/bvh_writer.h mocap/bvh_writer.cpp
  mocap/asf_reader.h mocap/asf_reader.cpp
  mocap/amc_reader.h mocap/amc_reader.cpp
  mocap/skeleton_mapping.h mocap/skeleton_mapping.cpp
  mocap/rig_binding.h mocap/rig_binding.cpp
  mocap/data_dir.h mocap/data_dir.cpp
)
target_link_libraries(kg_mocap PUBLIC kg_graph Qt6::Core Eigen3::Eigen PRIVATE kg_warnings)

# Takes: tracker streams in memory and as CSV files.
add_library(kg_take STATIC take/take.h take/take.cpp)
target_link_libraries(kg_take PUBLIC kg_graph Qt6::Core PRIVATE kg_warnings)

# The synthetic performer: deterministic takes of the defined motions with ground
# truth (poses, swivels, phases), and kinegraph-synth, which writes them as take files.
add_library(kg_synthetic STATIC
  synthetic/curves.h synthetic/curves.cpp
  synthetic/tracker_noise.h synthetic/tracker_noise.cpp
  synthetic/body_drive.h synthetic/body_drive.cpp
  synthetic/keyframe_motions.h synthetic/keyframe_motions.cpp
  synthetic/golf_swing.h synthetic/golf_swing.cpp
  synthetic/synthetic.h synthetic/synthetic.cpp
)
target_link_libraries(kg_synthetic PUBLIC kg_body kg_take PRIVATE kg_warnings)

add_executable(kinegraph-synth synthetic/synth_main.cpp)
target_link_libraries(kinegraph-synth PRIVATE kg_synthetic kg_warnings)

# Virtual capture: the paper's trackers, body dimensions and ground truth from a
# mocap clip (evaluation and example takes); Pose sequences as BVH-ready clips;
# accuracy metrics against the truth.
add_library(kg_virtual STATIC
  virtual/segment_frames.h virtual/segment_frames.cpp
  virtual/virtual_capture.h virtual/virtual_capture.cpp
  virtual/pose_clip.h virtual/pose_clip.cpp
  virtual/pose_bvh_recorder.h virtual/pose_bvh_recorder.cpp
  virtual/eval_metrics.h virtual/eval_metrics.cpp
)
target_link_libraries(kg_virtual PUBLIC kg_mocap kg_body kg_take PRIVATE kg_warnings)
