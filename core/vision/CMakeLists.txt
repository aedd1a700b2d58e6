# core/vision: augmented features, matching, reference-feature selection, calibration files,
# omni perspective views, optical flow and the time-to-contact grid (docs/perception.md).
file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_core_module(vision SOURCES ${_src}
  PUBLIC_DEPS visnav::geometry opencv_core Eigen3::Eigen
  PRIVATE_DEPS opencv_features2d opencv_calib3d opencv_video opencv_imgproc opencv_flann)
