# The editor: a view of the GraphDocument (ui/canvas), parameter editors (ui/inspector),
# probe scopes (ui/scopes), the main window and its files, transport and autosave
# (ui/shell). Layer rule: ui/ reads the running graph only through GraphRuntime, node
# status snapshots, probe rings and histories, and pose channels; it never builds,
# holds or edits a plan, and nothing below ui/ includes it. Each subfolder adds its own sources to kg_ui.
# QCustomPlot (Debian's libqcustomplot-dev) draws the scopes; its CMake package needs
# Qt6::PrintSupport found first.
find_package(Qt6 REQUIRED COMPONENTS PrintSupport)
find_package(QCustomPlotQt6 REQUIRED)
add_library(kg_ui STATIC)
target_link_libraries(kg_ui PUBLIC kg_model kg_nodes kg_runs Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6 PRIVATE kg_warnings)
target_include_directories(kg_ui PUBLIC ${CMAKE_SOURCE_DIR})
add_subdirectory(canvas)
add_subdirectory(inspector)
add_subdirectory(scopes)
add_subdirectory(shell)
add_subdirectory(viewport)
