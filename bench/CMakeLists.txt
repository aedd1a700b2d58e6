# Benchmark suites behind `visnav-cli bench <suite> --json OUT [--check]` (numbers, not tests).
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE _visnav_commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
add_library(visnav_bench STATIC engine_bench.cpp bench_machine.cpp perception_bench.cpp
            perception_bench_scenes.cpp map_bench.cpp servo_bench.cpp
            servo_bench_scenario.cpp tune_problem.cpp tune_bench.cpp servo_bench_rendered.cpp)
target_include_directories(visnav_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(visnav_bench PUBLIC visnav_appcommon nlohmann_json::nlohmann_json
                      visnav::vision visnav::tuning visnav_osg_render)
target_compile_definitions(visnav_bench PRIVATE VISNAV_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                           VISNAV_GIT_COMMIT="${_visnav_commit}")
