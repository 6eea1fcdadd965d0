# The 3D viewport. kg_viewport is the renderer and its window (Qt RHI, QtGui only,
# no widgets): used by the editor's panel below and by `kinegraph-cli render`.
add_library(kg_viewport STATIC
  rhi_includes.h
  orbit_camera.h orbit_camera.cpp
  skeleton_scene.h skeleton_scene.cpp
  skeleton_renderer.h skeleton_renderer.cpp
  viewport_hud.h viewport_hud.cpp
  offscreen_viewport.h offscreen_viewport.cpp
  channel_reader.h channel_reader.cpp
  viewport_window.h viewport_window.cpp
)
target_link_libraries(kg_viewport PUBLIC kg_nodes Qt6::Gui Qt6::GuiPrivate PRIVATE kg_warnings)
target_include_directories(kg_viewport PUBLIC ${CMAKE_SOURCE_DIR})
# Vulkan-style GLSL 440 baked to .qsb; resources at :/viewport/shaders/NAME.qsb.
qt6_add_shaders(kg_viewport "viewport_shaders"
  PREFIX "/viewport"
  FILES shaders/skeleton.vert shaders/skeleton.frag shaders/lines.vert shaders/lines.frag shaders/hud.vert shaders/hud.frag)

target_sources(kg_ui PRIVATE viewport_panel.h viewport_panel.cpp)
target_link_libraries(kg_ui PUBLIC kg_viewport)
