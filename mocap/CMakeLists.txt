# Mocap files: BVH read/write, CMU ASF/AMC read, forward kinematics, skeleton
# mapping to the body's semantic joints. Layer rule: graph/ (for the value types),
# QtCore and Eigen only; never QtGui or QtWidgets.
add_library(kg_mocap STATIC
  motion_clip.h motion_clip.cpp
  rotation_channels.h rotation_channels.cpp
  text_scan.h text_scan.cpp
  units.h units.cpp
  bvh_reader.h bvh_reader.cpp
  bvh_writer.h bvh_writer.cpp
  asf_reader.h asf_reader.cpp
  amc_reader.h amc_reader.cpp
  skeleton_mapping.h skeleton_mapping.cpp
  rig_binding.h rig_binding.cpp
  data_dir.h data_dir.cpp
)
target_link_libraries(kg_mocap PUBLIC kg_graph kg_io Qt6::Core Eigen3::Eigen PRIVATE kg_warnings)
