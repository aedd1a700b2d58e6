file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_core_module(geometry SOURCES ${_src} PUBLIC_DEPS Eigen3::Eigen)
