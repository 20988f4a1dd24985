# gui/: the Qt5 desktop GUI (issue 6): widgets that turn session snapshots into pictures,
# the session worker thread and the snapshot bridge. No algorithm code: the session, the
# maps and every writer come from server/. nxtmap-server (server/app) opens it when run
# without --headless: this file links nxtmap_gui into that executable.
set(CMAKE_AUTOMOC ON)

add_library(nxtmap_gui STATIC
  cell_palette.cpp
  gui_session_core.cpp
  gui_settings.cpp
  main_window.cpp
  map_files.cpp
  map_set_panel.cpp
  map_view.cpp
  replay_bar.cpp
  replay_pacer.cpp
  robot_chooser.cpp
  run_gui.cpp
  session_worker.cpp
  snapshot_bridge.cpp
)
target_include_directories(nxtmap_gui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nxtmap_gui
  PUBLIC nxtmap_app nxtmap_session nxtmap_mapping Qt5::Widgets Threads::Threads)

if(TARGET nxtmap-server)
  target_link_libraries(nxtmap-server PRIVATE nxtmap_gui)
  target_compile_definitions(nxtmap-server PRIVATE NXTMAP_WITH_GUI=1)
endif()

if(BUILD_TESTING)
  add_library(nxtmap_qt_test_main STATIC qt_test_main.cpp)
  target_link_libraries(nxtmap_qt_test_main PUBLIC Qt5::Widgets GTest::gtest)
  nxtmap_add_test(NAME gui_test
    SOURCES map_view_test.cpp map_set_panel_test.cpp robot_chooser_test.cpp snapshot_bridge_test.cpp
            gui_session_test.cpp replay_pacer_test.cpp replay_control_test.cpp gui_settings_test.cpp
    LIBS nxtmap_gui nxtmap_qt_test_main Qt5::Test
    TIMEOUT 120)
endif()
