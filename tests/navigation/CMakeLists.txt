# core/navigation tests. test_navigation: recognition rule, neighbourhood, localization on
# synthetic places, store loading, planning, the engine task (no rendering).
# test_localization_render: the issue's rendered acceptance cases (corridor replay, scale):
# about 40 s on an idle machine (160 SIFT extractions of 640x640 omni views dominate); the
# timeout leaves room for a machine shared by several builds.
visnav_qtest(test_navigation SOURCES test_navigation.cpp synthetic_places.h
  LIBS visnav::navigation visnav_appcommon opencv_imgproc LABELS navigation TIMEOUT 60)
if(TARGET visnav_osg_render AND TARGET visnav_bench)
  visnav_qtest(test_localization_render SOURCES test_localization_render.cpp
    LIBS visnav::navigation visnav_bench LABELS navigation render TIMEOUT 600)
endif()
visnav_qtest(test_subsumption SOURCES test_subsumption.cpp LIBS visnav::navigation
  LABELS navigation TIMEOUT 30)
visnav_qtest(test_behaviour_task SOURCES test_behaviour_task.cpp LIBS visnav_appcommon
  LABELS navigation engine TIMEOUT 30)
visnav_qtest(test_door_ekf SOURCES test_door_ekf.cpp LIBS visnav::navigation
  LABELS navigation TIMEOUT 30)
if(TARGET visnav_osg_render AND TARGET visnav_bench)
  # test_door_detection: 100 rendered, labelled images plus rendered control scenes (20-36 s).
  visnav_qtest(test_door_detection SOURCES test_door_detection.cpp
    LIBS visnav::navigation visnav_bench LABELS navigation render TIMEOUT 120)
endif()
