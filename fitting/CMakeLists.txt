# Statistics for fitting swivel regressions (METHOD.md section 5) and any exported
# signal: least squares by pivoted QR, correlations, stepwise selection, polynomial
# degree selection by cross-validation, diagnostics, the NIST StRD reader, delimited
# tables, and the SVG plots and markdown tables of fit reports.
# Layer: below body/ (body/fit_set uses the least squares); QtCore + Eigen only.
add_library(kg_fitting STATIC
  least_squares.h least_squares.cpp
  ridge.h ridge.cpp
  strd_file.h strd_file.cpp
  correlation.h correlation.cpp
  stepwise.h stepwise.cpp
  degree_selection.h degree_selection.cpp
  diagnostics.h diagnostics.cpp
  delimited_table.h delimited_table.cpp
  svg_plot.h svg_plot.cpp
  report.h report.cpp
  fit_figures.h fit_figures.cpp
)
target_include_directories(kg_fitting PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(kg_fitting PUBLIC Qt6::Core Eigen3::Eigen kg_io PRIVATE kg_warnings)
