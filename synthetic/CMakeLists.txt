# The synthetic performer: deterministic takes of the defined motions with ground
# truth (poses, swivels, phases). kinegraph-synth, which writes them as take files,
# is in app/. Layer rule: graph/, body/, take/, QtCore and Eigen only.
add_library(kg_synthetic STATIC
  curves.h curves.cpp
  tracker_noise.h tracker_noise.cpp
  body_drive.h body_drive.cpp
  keyframe_motions.h keyframe_motions.cpp
  golf_swing.h golf_swing.cpp
  synthetic.h synthetic.cpp
)
target_link_libraries(kg_synthetic PUBLIC kg_body kg_take PRIVATE kg_warnings)
