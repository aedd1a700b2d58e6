# The simulator's kinematics and world model. Only engine, plugins, tests, bench and app may
# link it (cmake/VisNavLayering.cmake).
file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_core_module(sim SOURCES ${_src}
  PUBLIC_DEPS visnav::geometry visnav::hardware Eigen3::Eigen opencv_core
              visnav::vision visnav::servo  # projected-feature camera, servo episodes
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
