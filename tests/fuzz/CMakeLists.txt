# libFuzzer targets for every parser of untrusted files (docs/safety.md), built with
# -DVISNAV_FUZZ=ON and clang (cmake/VisNavSanitize.cmake). Seeds: corpus/<target>/.
#   ./dev.sh test        runs each for a few seconds (build-asan, which also holds the ASan tests)
#   ./dev.sh fuzz 600    runs each for 600 s (corpus growth goes to build-asan/corpus/<target>)
# Without VISNAV_FUZZ each target is instead built with replay_main.cpp. Either way the CTest
# test_fuzz_<corpus> replays corpus/<corpus>/ and regressions/<corpus>/ (every kept crash).
function(visnav_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  string(REGEX REPLACE "^fuzz_" "" corpus ${name})
  if(NOT VISNAV_FUZZ)
    set(name test_fuzz_${corpus})
    list(APPEND F_SOURCES replay_main.cpp)
  endif()
  add_executable(${name} ${F_SOURCES})
  # visnav_build_paths: tests/support/visnav_build_paths.h
  target_link_libraries(${name} PRIVATE ${F_LIBS} visnav_build_paths)
  if(VISNAV_FUZZ)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endif()
  # Every seed and every kept crash, once: libFuzzer's binary runs the files it is given, the
  # replay binary does the same without libFuzzer.
  file(GLOB inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus}/*
       ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${corpus}/*)
  if(inputs)
    add_test(NAME test_fuzz_${corpus} COMMAND ${name} ${inputs})
    set_tests_properties(test_fuzz_${corpus} PROPERTIES TIMEOUT 60 LABELS fuzz)
    set_property(GLOBAL APPEND PROPERTY VISNAV_FUZZ_REPLAY_TESTS test_fuzz_${corpus})
  endif()
  set(_target ${name})
  list(APPEND VISNAV_FUZZ_TARGETS ${name})
  set(VISNAV_FUZZ_TARGETS ${VISNAV_FUZZ_TARGETS} PARENT_SCOPE)
  set(_target ${name} PARENT_SCOPE)
endfunction()

set(VISNAV_FUZZ_TARGETS "")
visnav_fuzz_target(fuzz_world SOURCES fuzz_world.cpp LIBS visnav::sim)
visnav_fuzz_target(fuzz_drive_script SOURCES fuzz_drive_script.cpp LIBS visnav::engine)
visnav_fuzz_target(fuzz_calibration SOURCES fuzz_calibration.cpp
  LIBS visnav::vision visnav::calibration)
visnav_fuzz_target(fuzz_map_import SOURCES fuzz_map_import.cpp LIBS visnav::store)
visnav_fuzz_target(fuzz_hardware_profile SOURCES fuzz_hardware_profile.cpp LIBS visnav::hardware)
visnav_fuzz_target(fuzz_recording SOURCES fuzz_recording.cpp LIBS visnav::recording)
visnav_fuzz_target(fuzz_rosbridge_message SOURCES fuzz_rosbridge_message.cpp
  LIBS visnav_rosbridge_protocol)
# The scenario reader lives with the servo bench; compiled here without the bench's renderer.
visnav_fuzz_target(fuzz_servo_scenario
  SOURCES fuzz_servo_scenario.cpp ${CMAKE_SOURCE_DIR}/bench/servo_bench_scenario.cpp
  LIBS visnav::servo visnav::sim nlohmann_json::nlohmann_json)
target_include_directories(${_target} PRIVATE ${CMAKE_SOURCE_DIR}/bench)
if(NOT VISNAV_FUZZ)
  return()
endif()

add_executable(make_map_seed make_map_seed.cpp)
target_link_libraries(make_map_seed PRIVATE visnav::store)
target_link_options(make_map_seed PRIVATE -fsanitize=address,undefined)

add_custom_target(visnav_fuzzers DEPENDS ${VISNAV_FUZZ_TARGETS})
string(REPLACE ";" "\n" _f "${VISNAV_FUZZ_TARGETS}")
file(WRITE ${CMAKE_BINARY_DIR}/fuzz-targets.txt "${_f}\n")
