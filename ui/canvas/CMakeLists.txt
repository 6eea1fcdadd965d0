# ui/canvas: the node canvas (scene, items, view, Tab palette, palette panel).
target_sources(kg_ui PRIVATE
  type_colors.h type_colors.cpp
  node_geometry.h node_geometry.cpp
  node_item.h node_item.cpp
  node_badge_item.h node_badge_item.cpp
  wire_item.h wire_item.cpp
  comment_item.h comment_item.cpp
  graph_scene.h graph_scene.cpp graph_scene_edits.cpp graph_scene_subnets.cpp
  subnet_item.h subnet_item.cpp
  subnet_breadcrumb.h subnet_breadcrumb.cpp
  node_palette.h node_palette.cpp
  graph_view.h graph_view.cpp graph_view_subnets.cpp
  palette_panel.h palette_panel.cpp
  clipboard.cpp replace_menu.cpp)
