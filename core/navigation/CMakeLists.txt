# core/navigation: topological localization (node similarity, recognition rule, global place
# index, continuing localization) and route planning over the directed map graph
# (docs/navigation.md). A controller module: it never links sim or engine.
file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_core_module(navigation SOURCES ${_src}
  PUBLIC_DEPS visnav::vision visnav::store
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_features2d opencv_flann)
