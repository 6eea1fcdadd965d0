# ui/scopes: live probe scopes (model, QCustomPlot widget, dock panel).
target_sources(kg_ui PRIVATE
  port_unit.h port_unit.cpp
  scope_channels.h scope_channels.cpp
  take_timeline.h take_timeline.cpp
  take_time_ticker.h take_time_ticker.cpp
  scope_model.h scope_model.cpp
  scope_palette.h scope_palette.cpp
  state_lane.h state_lane.cpp
  scope_cursor.h scope_cursor.cpp
  scope_widget.h scope_widget.cpp
  scope_panel.h scope_panel.cpp)
