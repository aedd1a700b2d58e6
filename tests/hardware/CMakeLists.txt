visnav_qtest(test_opencv_camera SOURCES test_opencv_camera.cpp
             LIBS visnav::engine opencv_imgcodecs opencv_videoio nlohmann_json::nlohmann_json)
add_dependencies(test_opencv_camera visnav-plugin-opencv-camera visnav-plugin-sim-osg)
visnav_qtest(test_hardware_profile SOURCES test_hardware_profile.cpp
             LIBS visnav::engine nlohmann_json::nlohmann_json opencv_imgcodecs)
add_dependencies(test_hardware_profile visnav-plugin-opencv-camera visnav-plugin-sim-osg)
visnav_qtest(test_gamepad_mapping SOURCES test_gamepad_mapping.cpp LIBS visnav::hardware)
visnav_qtest(test_sensor_history SOURCES test_sensor_history.cpp LIBS visnav::engine)
