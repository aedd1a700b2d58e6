# Recording and replay (issue 9, docs/recording.md): the Recorder (writer thread, bounded frame
# queue, lossless PNG), the recording decorators around devices, the Recording loader, the
# replay DeviceProvider and the replay clock. Plain C++20 on core/hardware.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_core_module(recording SOURCES ${_src}
  PUBLIC_DEPS visnav::hardware
  PRIVATE_DEPS opencv_imgcodecs nlohmann_json::nlohmann_json Threads::Threads)
