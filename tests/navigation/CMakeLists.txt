# core/navigation tests. test_navigation: recognition rule, neighbourhood, localization on
# synthetic places, store loading, planning, the engine task (no rendering).
# test_localization_render: the issue's rendered acceptance cases (corridor replay, scale):
# about 40 s on an idle machine (160 SIFT extractions of 640x640 omni views dominate); the
# timeout leaves room for a machine shared by several builds.
visnav_qtest(test_navigation SOURCES test_navigation.cpp synthetic_places.h
  LIBS visnav::navigation visnav_appcommon opencv_imgproc LABELS navigation TIMEOUT 60)
# The matrix-product ratio test equals the brute-force Matcher (a few seconds).
visnav_qtest(test_similarity_products SOURCES test_similarity_products.cpp synthetic_places.h
  LIBS visnav::navigation LABELS navigation TIMEOUT 60)
if(TARGET visnav_osg_render AND TARGET visnav_bench)
  visnav_qtest(test_localization_render SOURCES test_localization_render.cpp
    LIBS visnav::navigation visnav_bench LABELS navigation render TIMEOUT 600 COST 141)
endif()
# The heading against a taught omni view from shared features' azimuths (projected features).
visnav_qtest(test_omni_heading SOURCES test_omni_heading.cpp synthetic_places.h
  LIBS visnav::navigation LABELS navigation TIMEOUT 60)
# The lowest layer of a taught edge: the taught course by odometry, in another odometry frame.
visnav_qtest(test_taught_course SOURCES test_taught_course.cpp LIBS visnav::navigation visnav::sim
  LABELS navigation TIMEOUT 30)
visnav_qtest(test_subsumption SOURCES test_subsumption.cpp LIBS visnav::navigation
  LABELS navigation TIMEOUT 30)
visnav_qtest(test_behaviour_task SOURCES test_behaviour_task.cpp LIBS visnav_appcommon
  LABELS navigation engine TIMEOUT 30)
# Visual homing (thesis sec. 4.2-4.4) on the projected-feature simulator: virtual camera plane,
# gaze control, controllers (b) and (c), reference-view switch. A few seconds.
visnav_qtest(test_homing SOURCES test_homing.cpp LIBS visnav_homing_episode
  LABELS navigation TIMEOUT 60 COST 22 SANITIZER_COST 42)
visnav_qtest(test_homing_gaze SOURCES test_homing_gaze.cpp LIBS visnav_homing_episode
  LABELS navigation TIMEOUT 60)
if(TARGET visnav_osg_render AND TARGET visnav_bench)
  # Docking with controller (a): ideal-marker controller runs, rendered detector accuracy, and
  # three closed-loop docking runs in the simulator, one of them the old controller on a former
  # stall start (about 110 s on the loaded 2-core machine; 2 s without the rendered runs).
  visnav_qtest(test_docking SOURCES test_docking.cpp docking_kinematics.h
    LIBS visnav::navigation visnav_bench LABELS navigation render
    TIMEOUT 240 COST 49)
  add_dependencies(test_docking visnav-plugin-sim-osg)
endif()
# Reactive layers (issue 7 items 4, 6): rendered closed-loop runs in the default world (sim-osg,
# lock-step, seeded; bench/reactive_scenes.h), 20-50 s each on an idle machine; the memory and
# layer-stack cases run on synthetic perception frames.
if(TARGET visnav_osg_render AND TARGET visnav_bench)
  foreach(_t test_reactive_pillar test_reactive_pillar_controls test_corridor_centering
          test_turn_around)
    visnav_qtest(${_t} SOURCES ${_t}.cpp reactive_test_paths.h
      LIBS visnav_bench LABELS navigation render TIMEOUT 180)
    add_dependencies(${_t} visnav-plugin-sim-osg)
  endforeach()
endif()
visnav_qtest(test_reactive_layers SOURCES test_reactive_layers.cpp LIBS visnav_appcommon
  LABELS navigation TIMEOUT 30)
visnav_qtest(test_door_ekf SOURCES test_door_ekf.cpp LIBS visnav::navigation
  LABELS navigation TIMEOUT 30)
if(TARGET visnav_osg_render AND TARGET visnav_bench)
  # test_door_detection: 100 rendered, labelled images plus rendered control scenes (20-36 s).
  visnav_qtest(test_door_detection SOURCES test_door_detection.cpp
    LIBS visnav::navigation visnav_bench LABELS navigation render TIMEOUT 120)
endif()
if(TARGET visnav_osg_render AND TARGET visnav_bench)
  # Door passing closed-loop in the rendered default world: corridor -> room, room -> corridor,
  # a closed door, negative controls (each run 10-40 s of simulated time).
  visnav_qtest(test_door_passing SOURCES test_door_passing.cpp
    LIBS visnav::navigation visnav_bench LABELS navigation render TIMEOUT 300 COST 58)
  add_dependencies(test_door_passing visnav-plugin-sim-osg)
endif()
visnav_qtest(test_door_opening_check SOURCES test_door_opening_check.cpp LIBS visnav::navigation
  LABELS navigation TIMEOUT 30)
