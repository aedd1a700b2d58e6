# core/mission tests: the executor's state machine on scripted inputs with test-only behaviour
# doubles (every transition, pause/resume/abort, LOST -> bounded relocalization ->
# AwaitingOperator, failure policies), and stored runs (rows in the database). No rendering.
visnav_qtest(test_mission_executor SOURCES test_mission_executor.cpp executor_rig.h mission_doubles.h
  LIBS visnav::mission LABELS mission navigation TIMEOUT 30)
# When localization may end a leg (the arrival gate), through the executor.
visnav_qtest(test_arrival_gate SOURCES test_arrival_gate.cpp executor_rig.h mission_doubles.h
  LIBS visnav::mission LABELS mission navigation TIMEOUT 30)
# The course frame of the registry factory: oriented at the start, turned by headings measured.
visnav_qtest(test_registry_course_frame SOURCES test_registry_course_frame.cpp mission_doubles.h
  LIBS visnav::mission LABELS mission TIMEOUT 30)
# Fault handling of the executor: safe stop -> paused until cleared and confirmed, odometry
# jump / stale -> stop and relocalize, faults reported from outside (scripted inputs).
visnav_qtest(test_mission_faults SOURCES test_mission_faults.cpp mission_doubles.h
  LIBS visnav::mission LABELS mission reliability TIMEOUT 30)
visnav_qtest(test_mission_store SOURCES test_mission_store.cpp mission_doubles.h
  LIBS visnav::mission LABELS mission store TIMEOUT 30)
# The mission console offscreen against the simulator (wall clock, no rendering) with
# test-double behaviours: launch, progress, pause, resume, completion, the stored run.
if(TARGET visnav_ui)
  visnav_qtest(test_mission_console SOURCES test_mission_console.cpp LIBS visnav_ui Qt6::Widgets
    LABELS mission ui TIMEOUT 240 COST 49)
  add_dependencies(test_mission_console visnav-plugin-sim-osg)
endif()
# The behaviours' mission plumbing (issue 7): the homing layer's reference hand-over to
# perception and its engagement, the factory's layer order and per-stack reactive memory.
visnav_qtest(test_mission_behaviours SOURCES test_mission_behaviours.cpp
  LIBS visnav::mission visnav::navigation LABELS mission navigation TIMEOUT 30)
# The real registration (app/common/mission_behaviours.h): every layer of the stacks registered,
# door passing towards a door node; without it the stack is refused by name.
visnav_qtest(test_mission_registration SOURCES test_mission_registration.cpp
  LIBS visnav_appcommon LABELS mission navigation TIMEOUT 30)
# A rendered mission leg with the real behaviours (sim-osg, lock-step, seed 1): the docking
# demo's last leg, door 4 -> docking station, with homing always active (it docks) and its
# negative control (features mapped with the current joints: holds in the doorway), and the
# teach repeated to the last bit. Two rendered cameras and SIFT: about 105 s of wall time alone
# (docs/missions.md); label "render" to leave it out (ctest -LE render).
if(TARGET visnav_osg_render)
  visnav_qtest(test_mission_render SOURCES test_mission_render.cpp LIBS visnav_appcommon
    LABELS mission navigation render TIMEOUT 600 COST 150)
  set_property(TEST test_mission_render APPEND PROPERTY ENVIRONMENT
    "QTEST_FUNCTION_TIMEOUT=550000")
  add_dependencies(test_mission_render visnav-plugin-sim-osg)
  # The whole docking route, seed 1 (teach + a 108 s mission; 157 s of wall time with two
  # rendered runs at once).
  visnav_qtest(test_mission_route SOURCES test_mission_route.cpp LIBS visnav_appcommon
    LABELS mission navigation render TIMEOUT 900 COST 198)
  set_property(TEST test_mission_route APPEND PROPERTY ENVIRONMENT
    "QTEST_FUNCTION_TIMEOUT=850000")
  add_dependencies(test_mission_route visnav-plugin-sim-osg)
endif()
