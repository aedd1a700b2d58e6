# core/navigation: topological localization (node similarity, recognition rule, global place
# index, continuing localization) and route planning over the directed map graph
# (docs/navigation.md), and visual homing on a virtual camera plane with gaze control.
# A controller module: it never links sim or engine.
file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_core_module(navigation SOURCES ${_src}
  PUBLIC_DEPS visnav::vision visnav::store
  PRIVATE_DEPS visnav::servo opencv_core opencv_imgproc opencv_features2d opencv_flann
               opencv_calib3d)  # homing: homography on the virtual camera plane; doors: edges
