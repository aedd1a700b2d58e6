# Fault injection into the engine (docs/safety.md): frozen and silent cameras, odometry jumps
# and staleness, cycle overruns (test_stop_faults, wall clock where the latency is measured),
# and the property test of the safety stage with adversarial controller outputs
# (test_command_bounds). Core only: both also run under the sanitizers of ./dev.sh test.
visnav_qtest(test_stop_faults SOURCES test_stop_faults.cpp LIBS visnav::engine visnav::faults
  LABELS reliability TIMEOUT 120)
set_tests_properties(test_stop_faults PROPERTIES RUN_SERIAL TRUE)  # measures wall-clock latency
visnav_qtest(test_command_bounds SOURCES test_command_bounds.cpp
  LIBS visnav::engine visnav::faults LABELS reliability TIMEOUT 120)
# SIGINT / SIGTERM to `visnav-cli demo` (needs the CLI, so not in the sanitizer stages).
if(TARGET visnav-cli)
  visnav_qtest(test_cli_signals SOURCES test_cli_signals.cpp LIBS nlohmann_json::nlohmann_json
    LABELS reliability TIMEOUT 60)
  add_dependencies(test_cli_signals visnav-cli)
endif()
# Plugins that throw or block in every call, a telemetry consumer blocked for 2 s (wall clock).
visnav_qtest(test_plugin_faults SOURCES test_plugin_faults.cpp LIBS visnav::engine visnav::faults
  LABELS reliability TIMEOUT 120)
set_tests_properties(test_plugin_faults PROPERTIES RUN_SERIAL TRUE)  # measures wall-clock latency
# Feature loss below the controller minimum in the middle of a servo run (projected features).
# The same during visual homing (the projected-feature homing episode of bench/).
visnav_qtest(test_feature_loss SOURCES test_feature_loss.cpp
  LIBS visnav::servo visnav::sim visnav_homing_episode LABELS reliability TIMEOUT 120)
# Faults in a running mission (wall clock): frozen camera -> paused until back and confirmed,
# odometry jump / stale -> stop and relocalize, read-only database -> stopped, nothing written.
if(TARGET visnav_appcommon)
  visnav_qtest(test_mission_fault_stops SOURCES test_mission_fault_stops.cpp
    LIBS visnav_appcommon visnav::faults LABELS reliability mission TIMEOUT 120)
  set_tests_properties(test_mission_fault_stops PROPERTIES RUN_SERIAL TRUE)  # wall-clock latency
endif()
