# core/calibration: calibration of real rigs (docs/calibration.md): the omni mirror's image
# circle, hand-eye (camera-to-tool) extrinsics, their files.
file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_core_module(calibration SOURCES ${_src}
  PUBLIC_DEPS visnav::geometry opencv_core Eigen3::Eigen
  PRIVATE_DEPS opencv_imgproc opencv_calib3d nlohmann_json::nlohmann_json)
