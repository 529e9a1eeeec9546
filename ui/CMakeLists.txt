# handover_ui: the window. model/ (signal store, event log, parameter set, run controller, the
# opened recording and its what-if re-runs, run snapshots, seed batches: no widgets), plots/
# (QCustomPlot views), panels/ (parameters, event log, loop health, camera, cursor, timeline,
# what-if, compare, batch), window/ (the window's workflows: run control and status, the scenario
# and source choice, hardware profiles, recordings and compare, batches, settings) and the main
# window that composes them.
add_library(handover_ui STATIC
  model/signal_catalog.cpp
  model/signal_store.cpp
  model/event_log.cpp
  model/parameter_set.cpp
  model/run_controller.cpp
  model/recording_session.cpp
  model/run_snapshot.cpp
  model/batch_controller.cpp
  plots/time_plots.cpp
  plots/time_plot_grid.cpp
  plots/time_series_layer.cpp
  plots/threshold_layer.cpp
  plots/state_band_layer.cpp
  plots/marker_layer.cpp
  plots/cursor_layer.cpp
  plots/plot_export.cpp
  plots/limit_surface_plot.cpp
  panels/parameter_editor.cpp
  panels/parameter_panel.cpp
  panels/loop_health_panel.cpp
  panels/camera_view.cpp
  panels/event_log_view.cpp
  panels/cursor_readout.cpp
  panels/timeline_bar.cpp
  panels/what_if_panel.cpp
  panels/compare_panel.cpp
  panels/batch_panel.cpp
  figures/figures.cpp
  window/window_widgets.cpp
  window/run_status.cpp
  window/run_control.cpp
  window/scenario_choice.cpp
  window/hardware_workflow.cpp
  window/recordings_workflow.cpp
  window/batch_workflow.cpp
  window/window_settings.cpp
  window/help_dialogs.cpp
  main_window.cpp
  ui_resources.qrc
)
set_target_properties(handover_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(handover_ui PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handover_ui PUBLIC handover_session Qt6::Widgets Qt6::PrintSupport Qt6::Svg
  QCustomPlotQt6::QCustomPlotQt6 PRIVATE handover_warnings)
