# puttkin_ui: Qt widgets and the VTK view. Depends on core; core never depends on it.
set(CMAKE_AUTOMOC ON)
add_library(puttkin_ui STATIC
  mainwindow/main_window.cpp
  mainwindow/main_window.h
  view3d/putter_view.cpp
  view3d/putter_view.h
)
target_include_directories(puttkin_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(puttkin_ui
  PUBLIC puttkin_core Qt5::Widgets Qt5::Charts Qt5::PrintSupport Qt5::Concurrent Qt5::Svg
         VTK::GUISupportQt VTK::RenderingOpenGL2 VTK::RenderingCore VTK::InteractionStyle
  PRIVATE VTK::RenderingAnnotation VTK::FiltersSources VTK::CommonCore)
vtk_module_autoinit(TARGETS puttkin_ui MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
puttkin_set_warnings(puttkin_ui)
