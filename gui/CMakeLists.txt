# gui/: the Qt5 desktop GUI: widgets that turn session snapshots into pictures, and the
# snapshot bridge that turns the session host's reports (server/app/host, Qt-free) into Qt
# signals. No algorithm code and no session control: the session, the maps, every writer
# and the host's thread come from server/. nxtmap-server (server/main) opens it when run
# without --headless: server/main/CMakeLists.txt links nxtmap_gui into that executable.
set(CMAKE_AUTOMOC ON)

add_library(nxtmap_gui STATIC
  cell_palette.cpp
  emergency_key.cpp
  filter_charts.cpp
  gui_settings.cpp
  link_label.cpp
  main_window.cpp
  main_window_files.cpp
  main_window_menus.cpp
  main_window_reports.cpp
  main_window_session_dock.cpp
  map_decorations.cpp
  map_set_panel.cpp
  map_view.cpp
  replay_bar.cpp
  robot_chooser.cpp
  robot_panel.cpp
  run_gui.cpp
  snapshot_bridge.cpp
  window_fit.cpp
)
target_include_directories(nxtmap_gui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nxtmap_gui
  PUBLIC nxtmap_host nxtmap_run nxtmap_session nxtmap_mapping Qt5::Widgets Qt5::Charts Threads::Threads)

if(BUILD_TESTING)
  add_library(nxtmap_qt_test_main STATIC testing/qt_test_main.cpp)
  target_link_libraries(nxtmap_qt_test_main PUBLIC Qt5::Widgets GTest::gtest)
  nxtmap_add_test(NAME gui_test
    SOURCES map_view_test.cpp map_set_panel_test.cpp robot_chooser_test.cpp snapshot_bridge_test.cpp
            gui_session_test.cpp main_window_test.cpp gui_settings_test.cpp window_fit_test.cpp main_window_fit_test.cpp
            link_label_test.cpp robot_panel_test.cpp filter_charts_test.cpp map_decorations_test.cpp
            main_window_estop_test.cpp main_window_quit_test.cpp main_window_config_test.cpp
            main_window_reports_test.cpp main_window_menus_test.cpp main_window_files_test.cpp
            main_window_checks_test.cpp main_window_continue_test.cpp
    LIBS nxtmap_gui nxtmap_qt_test_main Qt5::Test Qt5::Charts
    TIMEOUT 120)
endif()
