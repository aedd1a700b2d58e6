# core/calibration (docs/calibration.md). test_hand_eye: hand-eye from synthetic pose pairs and
# the files. test_image_circle: the omni image circle on synthetic images and on omni images
# rendered by the simulator (plugins/sim-osg's render service).
visnav_qtest(test_hand_eye SOURCES test_hand_eye.cpp
  LIBS visnav::calibration nlohmann_json::nlohmann_json LABELS calibration TIMEOUT 60)
if(TARGET visnav_osg_render)
  visnav_qtest(test_image_circle SOURCES test_image_circle.cpp
    LIBS visnav::calibration visnav_osg_render opencv_imgproc LABELS calibration render
    TIMEOUT 120)
endif()
