# The Qt side of Puttkin; depends on core, core never depends on it. Three libraries, so that
# puttkin-cli's `report` needs no Widgets, Charts or VTK:
#   puttkin_ui_common  ui/common   what plots and report figures draw alike (QtGui)
#   puttkin_report     ui/report   the report's PDF painter (QtGui, core)
#   puttkin_ui         the rest    widgets, plots, the VTK view, the workers
add_library(puttkin_ui_common STATIC
  common/plot_style.cpp
  common/plot_style.h
)
target_include_directories(puttkin_ui_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(puttkin_ui_common PUBLIC Qt5::Gui)
puttkin_set_warnings(puttkin_ui_common)

# QPdfWriter is QtGui's: painting the report needs no PrintSupport.
add_library(puttkin_report STATIC
  report/pdf_report.cpp
  report/pdf_report.h
)
target_include_directories(puttkin_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(puttkin_report PUBLIC puttkin_core Qt5::Gui PRIVATE puttkin_ui_common)
puttkin_set_warnings(puttkin_report)

set(CMAKE_AUTOMOC ON)
add_library(puttkin_ui STATIC
  mainwindow/main_window.cpp
  mainwindow/main_window.h
  mainwindow/trial_display.cpp
  mainwindow/trial_display.h
  model/calibration_worker.cpp
  model/calibration_worker.h
  model/model_panel.cpp
  model/model_panel.h
  plots/chart_view.cpp
  plots/chart_view.h
  plots/session_plots.cpp
  plots/session_plots.h
  plots/trial_plots.cpp
  plots/trial_plots.h
  run/analysis_runner.cpp
  run/analysis_runner.h
  run/background_thread.cpp
  run/background_thread.h
  run/export_controller.cpp
  run/export_controller.h
  run/report_exporter.cpp
  run/report_exporter.h
  run/run_controller.cpp
  run/run_controller.h
  run/status_progress.cpp
  run/status_progress.h
  session/import_dialog.cpp
  session/import_dialog.h
  session/session_document.cpp
  session/session_document.h
  session/session_editor.cpp
  session/session_editor.h
  session/session_files.cpp
  session/session_files.h
  session/session_panel.cpp
  session/session_panel.h
  session/snapshot_command.h
  settings/settings_fields.cpp
  settings/settings_fields.h
  settings/settings_panel.cpp
  settings/settings_panel.h
  view3d/playback_bar.cpp
  view3d/playback_bar.h
  view3d/putter_view.cpp
  view3d/putter_view.h
)
target_include_directories(puttkin_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(puttkin_ui
  PUBLIC puttkin_core puttkin_report puttkin_ui_common Qt5::Widgets Qt5::Charts
         Qt5::PrintSupport Qt5::Concurrent Qt5::Svg
         VTK::GUISupportQt VTK::RenderingOpenGL2 VTK::RenderingCore VTK::InteractionStyle
  PRIVATE VTK::RenderingAnnotation VTK::RenderingFreeType VTK::FiltersSources VTK::FiltersCore
          VTK::IOImage VTK::CommonCore VTK::CommonDataModel VTK::CommonMath)
vtk_module_autoinit(TARGETS puttkin_ui MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
                    VTK::RenderingFreeType)
puttkin_set_warnings(puttkin_ui)
