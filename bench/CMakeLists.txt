# Benchmark suites behind `visnav-cli bench <suite> --json OUT [--check]` (numbers, not tests).
# The commit the benchmark JSON names, refreshed at every build (cmake/WriteGitCommit.cmake).
set(_visnav_commit_source ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp)
add_custom_target(visnav_git_commit
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                          -DOUT=${_visnav_commit_source} -P ${CMAKE_SOURCE_DIR}/cmake/WriteGitCommit.cmake
                  BYPRODUCTS ${_visnav_commit_source}
                  COMMENT "Recording the git commit for benchmark provenance")
# Servo scenario files (docs/servo-scenarios.md) and one run of them: core only, so the GUI's servo
# panel reads the same files as `visnav-cli servo`.
add_library(visnav_servo_scenario STATIC servo_bench_scenario.cpp)
target_include_directories(visnav_servo_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(visnav_servo_scenario PUBLIC visnav::servo visnav::sim
                      nlohmann_json::nlohmann_json)
# One visual-homing run on the projected-feature simulator (tests/navigation and the bench).
add_library(visnav_homing_episode STATIC homing_episode.cpp)
target_include_directories(visnav_homing_episode PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(visnav_homing_episode PUBLIC visnav::navigation visnav::sim)
# Global servoing over reference views on the projected-feature camera (tests/viewgraph, bench).
add_library(visnav_viewgraph_episode STATIC viewgraph_scenario.cpp global_servo_episode.cpp
            cost_model_training.cpp
            look_then_move.cpp affine_recognition.cpp object_alignment.cpp)
target_include_directories(visnav_viewgraph_episode PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(visnav_viewgraph_episode PUBLIC visnav::viewgraph visnav::sim
                      visnav::navigation
                      nlohmann_json::nlohmann_json)
add_library(visnav_bench STATIC engine_bench.cpp bench_machine.cpp perception_bench.cpp
            perception_bench_scenes.cpp map_bench.cpp map_corridor_replay.cpp map_global_scale.cpp servo_bench.cpp
            tune_problem.cpp tune_bench.cpp servo_bench_rendered.cpp navigation_bench.cpp
            navigation_bench_homing.cpp
            navigation_bench_docking_final.cpp navigation_bench_docking_mission.cpp
            reactive_scenario.cpp reactive_scenes.cpp navigation_bench_obstacles.cpp
            navigation_bench_doors.cpp door_layouts.cpp door_visibility.cpp door_matching.cpp
            door_set.cpp door_dump.cpp door_dataset_failures.cpp faults_bench.cpp
            faults_bench_mission.cpp
            hardware_bench.cpp viewgraph_bench.cpp viewgraph_rendered.cpp panorama_texture.cpp manipulation_bench.cpp pose_rendered.cpp recorded_corridor.cpp recorded_docking.cpp replay_comparison.cpp)
target_sources(visnav_bench PRIVATE ${_visnav_commit_source})
add_dependencies(visnav_bench visnav_git_commit)
target_include_directories(visnav_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(visnav_bench PUBLIC visnav_servo_scenario visnav_appcommon nlohmann_json::nlohmann_json
                      visnav::vision visnav::navigation visnav::tuning visnav_osg_render
                      visnav_homing_episode visnav_viewgraph_episode visnav::faults visnav_rosbridge_fake
                      opencv_imgproc opencv_imgcodecs)
target_compile_definitions(visnav_bench PRIVATE VISNAV_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
