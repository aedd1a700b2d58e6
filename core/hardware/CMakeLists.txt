file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_core_module(hardware SOURCES ${_src}
  PUBLIC_DEPS visnav::geometry opencv_core Threads::Threads
  PRIVATE_DEPS ${CMAKE_DL_LIBS} nlohmann_json::nlohmann_json)
