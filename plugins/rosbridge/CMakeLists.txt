# rosbridge: robots running ROS 1 or ROS 2 with rosbridge_suite, over its websocket JSON
# protocol (docs/hardware.md, "rosbridge"). The protocol (JSON operations, ROS message <->
# sample conversion, the inbox of received samples, the settings) is plain C++ in
# visnav_rosbridge_protocol, which the tests and the fuzz target use directly; the Qt WebSockets
# transport and the devices are the plugin. testing/ holds the fake rosbridge robot of the tests
# and the hardware bench.
add_library(visnav_rosbridge_protocol STATIC protocol/rosbridge_protocol.cpp protocol/base64.cpp
            protocol/ros_messages.cpp protocol/rosbridge_settings.cpp protocol/robot_inbox.cpp)
set_target_properties(visnav_rosbridge_protocol PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(visnav_rosbridge_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/protocol)
target_link_libraries(visnav_rosbridge_protocol PUBLIC visnav::hardware visnav::vision
                      nlohmann_json::nlohmann_json opencv_imgcodecs opencv_imgproc)
target_compile_options(visnav_rosbridge_protocol PRIVATE -Wall -Wextra -Wpedantic)

file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_plugin(rosbridge SOURCES ${_src}
  LIBS visnav_rosbridge_protocol Qt6::Core Qt6::WebSockets Threads::Threads)
target_compile_options(visnav-plugin-rosbridge PRIVATE -Wall -Wextra)
install(TARGETS visnav-plugin-rosbridge LIBRARY DESTINATION ${VISNAV_PLUGIN_SUBDIR})

add_library(visnav_rosbridge_fake STATIC testing/fake_rosbridge_robot.cpp testing/rosbridge_rig.cpp)
target_include_directories(visnav_rosbridge_fake PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/testing)
target_link_libraries(visnav_rosbridge_fake PUBLIC visnav_rosbridge_protocol visnav::engine
                      Qt6::Core Qt6::WebSockets)
