# handover_ui: the Qt widgets (QCustomPlot plots, parameter panel, state view, camera view, main
# window); filled by the GUI issue. Linked now so the build already finds Widgets and QCustomPlot.
add_library(handover_ui INTERFACE)
target_link_libraries(handover_ui INTERFACE handover_app Qt6::Widgets Qt6::PrintSupport
  QCustomPlotQt6::QCustomPlotQt6)
