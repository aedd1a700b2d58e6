file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_core_module(engine SOURCES ${_src}
  PUBLIC_DEPS visnav::hardware visnav::sim visnav::geometry Threads::Threads
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
