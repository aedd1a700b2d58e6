# Executables: visnav-cli (headless) now; the visnav GUI arrives with the operator-window issue.
add_library(visnav_appcommon STATIC common/app_paths.cpp common/session.cpp common/demo.cpp
  common/frame_digest.cpp)
target_include_directories(visnav_appcommon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(visnav_appcommon PUBLIC visnav::engine visnav::store nlohmann_json::nlohmann_json
  PRIVATE opencv_imgcodecs)
target_compile_definitions(visnav_appcommon PRIVATE VISNAV_VERSION="${PROJECT_VERSION}")

add_executable(visnav-cli cli/main.cpp cli/demo_command.cpp cli/bench_command.cpp
  cli/plugins_command.cpp cli/cli_args.cpp)
target_link_libraries(visnav-cli PRIVATE visnav_appcommon visnav_bench)
target_compile_definitions(visnav-cli PRIVATE VISNAV_VERSION="${PROJECT_VERSION}")
install(TARGETS visnav-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/resources/ DESTINATION ${VISNAV_RESOURCE_SUBDIR})
