# opencv-camera: USB/V4L2 cameras through OpenCV's VideoCapture, and recordings (video files,
# image folders) replayed with their timestamps (docs/hardware.md).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_plugin(opencv-camera SOURCES ${_src}
  LIBS visnav::vision opencv_imgproc opencv_imgcodecs opencv_videoio nlohmann_json::nlohmann_json
       Threads::Threads)
target_compile_options(visnav-plugin-opencv-camera PRIVATE -Wall -Wextra)
install(TARGETS visnav-plugin-opencv-camera LIBRARY DESTINATION ${VISNAV_PLUGIN_SUBDIR})
