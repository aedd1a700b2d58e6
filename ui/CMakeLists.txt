# visnav_ui: the operator window (Qt 6 Widgets). It talks to the engine only through
# EngineBridge (commands in, telemetry snapshots out); the 3D view is an image rendered by the
# render service on a worker thread, so the whole UI also runs on QT_QPA_PLATFORM=offscreen.
add_library(visnav_ui STATIC
  about_dialog.cpp
  camera_panel.cpp
  connection_dialog.cpp
  engine_bridge.cpp
  estop_banner.cpp
  image_view.cpp
  joystick_widget.cpp
  keyboard_teleop.cpp
  main_window.cpp
  map_commands.cpp
  map_document.cpp
  map_node_details.cpp
  map_painting.cpp
  map_panel.cpp
  map_view.cpp
  gripper_step.cpp
  mission_panel.cpp
  operator_key_filter.cpp
  operator_status_bar.cpp
  orbit_camera.cpp
  pan_tilt_goto.cpp
  perception_overlays.cpp
  perception_panel.cpp
  perception_settings_page.cpp
  profile_catalog.cpp
  recording_control.cpp
  replay_panel.cpp
  replay_run.h
  scene_render_worker.cpp
  scene_view_3d.cpp
  iteration_chart.cpp
  panel_layout.cpp
  servo_error_chart.cpp
  servo_loop.cpp
  servo_match_view.cpp
  servo_panel.cpp
  servo_poster_world.cpp
  servo_reference_store.cpp
  servo_session.cpp
  servo_worker.h
  shortcut_sheet.cpp
  gamepad_input.cpp
  gamepad_teleop.cpp
  teach_panel.cpp
  teach_thresholds_page.cpp
  teleop_panel.cpp
  themed_icon.cpp
  view_graph_view.cpp
  view_map_projection.cpp
  viewgraph_panel.cpp
  viewgraph_session.cpp
  viewgraph_timeline.cpp
  window_layout_store.cpp
  ${CMAKE_SOURCE_DIR}/resources/icons/icons.qrc)
set_target_properties(visnav_ui PROPERTIES AUTORCC ON)
visnav_moc(visnav_ui)
target_include_directories(visnav_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(visnav_ui PUBLIC visnav_appcommon Qt6::Widgets)
# The servo panel: Qt Charts plots, the servo scenario files, Perception's features and selection.
target_link_libraries(visnav_ui PUBLIC Qt6::Charts visnav_servo_scenario visnav::vision)
# The global-servoing panel: the scenes, the cost model's training and one global servo run.
target_link_libraries(visnav_ui PUBLIC visnav_viewgraph_episode)
# Gamepad teleoperation: SDL2's game-controller API (Qt 6 has no gamepad module).
find_package(SDL2 REQUIRED)
target_link_libraries(visnav_ui PRIVATE SDL2::SDL2)
target_compile_options(visnav_ui PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(visnav_ui PRIVATE VISNAV_VERSION="${PROJECT_VERSION}")
