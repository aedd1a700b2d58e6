# Executables: visnav (the operator window, ui/) and visnav-cli (headless: demo, bench, plugins).
add_library(visnav_appcommon STATIC common/app_paths.cpp common/session.cpp common/demo.cpp
  common/frame_digest.cpp common/profile_session.cpp common/localization_task.cpp
  common/perception_control.cpp common/perception_task.cpp common/behaviour_task.cpp
  common/navigation_schedule.cpp
  common/mission_task.cpp common/mission_demo.cpp common/docking_route.cpp
  common/scripted_drive.cpp common/mission_demo_monitor.cpp
  common/mission_host.cpp common/mission_behaviours.cpp common/replay_session.cpp
  common/view_graph_storage.cpp common/gripper_alignment.cpp)
target_include_directories(visnav_appcommon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(visnav_appcommon PUBLIC visnav::engine visnav::vision visnav::store visnav::navigation
  visnav::mission visnav::teach visnav::recording visnav::viewgraph visnav_viewgraph_episode
  nlohmann_json::nlohmann_json
  PRIVATE opencv_imgcodecs)
target_compile_definitions(visnav_appcommon PRIVATE VISNAV_VERSION="${PROJECT_VERSION}")

add_executable(visnav-cli cli/main.cpp cli/demo_command.cpp cli/bench_command.cpp
  cli/plugins_command.cpp cli/cli_args.cpp cli/servo_command.cpp
  cli/hardware_command.cpp cli/tune_command.cpp cli/mission_command.cpp
  cli/calibrate_command.cpp cli/record_command.cpp cli/map_command.cpp
  cli/viewgraph_command.cpp)
target_link_libraries(visnav-cli PRIVATE visnav_appcommon visnav_bench visnav::calibration
  opencv_imgcodecs)
target_compile_definitions(visnav-cli PRIVATE VISNAV_VERSION="${PROJECT_VERSION}")
install(TARGETS visnav-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(TARGET visnav_ui)
  # The window's sessions and their switch (File > Connect to hardware…), and the replay panel's
  # corridor-centering runs (bench/recorded_corridor): a library for visnav and tests/ui.
  add_library(visnav_gui_sessions STATIC gui/operator_sessions.cpp gui/replay_runs.cpp)
  target_include_directories(visnav_gui_sessions PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gui)
  # the servo panel's renderer
  target_link_libraries(visnav_gui_sessions PUBLIC visnav_ui visnav_appcommon
    PRIVATE visnav_osg_render visnav_bench)
  add_executable(visnav gui/main.cpp gui/gui_options.cpp)
  visnav_moc(visnav)
  target_link_libraries(visnav PRIVATE visnav_gui_sessions)
  target_compile_definitions(visnav PRIVATE VISNAV_VERSION="${PROJECT_VERSION}")
  # The simulator plugin is loaded at run time; build it with the GUI.
  add_dependencies(visnav visnav-plugin-sim-osg)
  install(TARGETS visnav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY ${CMAKE_SOURCE_DIR}/resources/ DESTINATION ${VISNAV_RESOURCE_SUBDIR})
