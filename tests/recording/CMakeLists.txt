# Recording and replay (issue 9, docs/recording.md): a seeded corridor-centering run in the
# rendered simulator recorded through the device path, replayed as hardware (recomputed
# commands equal the recorded ones; a changed gain changes them), seek, bad recordings, the
# recorder's bounded queue, the replay clock. About 20-40 s on the shared 2-core machine.
if(TARGET visnav_osg_render AND TARGET visnav_bench)
  visnav_qtest(test_recording SOURCES test_recording.cpp
    LIBS visnav_bench visnav::recording opencv_imgcodecs nlohmann_json::nlohmann_json LABELS recording render TIMEOUT 180)
  add_dependencies(test_recording visnav-plugin-sim-osg visnav-plugin-opencv-camera)
  # The docking leg (homing controller (a) with gaze control) recorded and replayed from its
  # manifest alone: reproduced exactly, a changed k1 changes it, bad runs refused by field.
  visnav_qtest(test_docking_replay SOURCES test_docking_replay.cpp
    LIBS visnav_bench visnav::recording nlohmann_json::nlohmann_json LABELS recording render
    TIMEOUT 240)
  add_dependencies(test_docking_replay visnav-plugin-sim-osg)
endif()
# `visnav-cli record` / `replay` end to end: exit codes, JSON, messages (about 10 s).
if(TARGET visnav-cli AND TARGET visnav_osg_render)
  visnav_qtest(test_record_cli SOURCES test_record_cli.cpp LABELS recording render TIMEOUT 180)
  add_dependencies(test_record_cli visnav-cli visnav-plugin-sim-osg)
endif()
