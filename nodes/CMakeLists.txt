# The node library. Layer rule: graph/ and QtCore only, never QtGui or QtWidgets.
add_library(kg_nodes STATIC
  builtin_library.h builtin_library.cpp
  basic/basic_nodes.h
  basic/constant_nodes.cpp
  basic/clock_node.cpp
  basic/oscillator_node.cpp
  math/scalar_math_nodes.cpp
  math/vec3_nodes.cpp
  math/transform_nodes.cpp
  math/transform_channels_nodes.cpp
  body/body_nodes.h
  body/root_from.h
  body/performer_node.cpp
  body/segment_node.cpp
  body/tool_grip_node.cpp
  body/foot_lock_node.cpp
  body/two_bone_ik_node.cpp
  body/swivel_measure_node.cpp
  body/yaw_state_node.cpp
  body/regression_swivel_node.cpp
  body/pole_swivel_node.cpp
  body/learned_swivel_node.cpp
  body/pose_channel.h body/pose_channel.cpp
  body/pose_assembler_node.cpp
  body/view_frame.h
  body/skeleton_render_node.cpp
  body/truth_pose_node.cpp
  body/bvh_writer_node.cpp
  body/regression_inputs_node.cpp
  body/swing_phase_node.cpp
  sources/take_playback.h sources/take_playback.cpp
  sources/take_source_node.cpp
  sources/tracker_source_node.cpp
  sources/tracker_split_node.cpp
  sources/vmc_listener.h sources/vmc_listener.cpp
  sources/vmc_in_node.cpp
  io/live_io_nodes.h
  io/osc_stream.h io/osc_stream.cpp
  io/osc_output_node.h
  io/vmc_out_node.cpp
  io/vrchat_trackers_node.cpp
  io/recording_nodes.h io/take_recorder_node.cpp
  io/output_files.h io/output_files.cpp
)
target_link_libraries(kg_nodes PUBLIC kg_body kg_take kg_capture kg_io kg_devices kg_net PRIVATE kg_warnings)
# The built-in library reports the program's version (the palette and `kinegraph-cli nodes`).
set_source_files_properties(builtin_library.cpp PROPERTIES COMPILE_DEFINITIONS KINEGRAPH_VERSION="${PROJECT_VERSION}")
