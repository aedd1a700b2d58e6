# core/servo: generic image moments (thesis sec. 5.2, app. B), the control laws behind
# VisualServoController (moments PD, classical IBVS, virtual camera plane) and velocity
# saturation. A controller module: it must not link visnav_sim or visnav_engine
# (cmake/VisNavLayering.cmake).
file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_core_module(servo SOURCES ${_src}
  PUBLIC_DEPS visnav::vision visnav::geometry Eigen3::Eigen opencv_core
  PRIVATE_DEPS opencv_calib3d)  # homography of the virtual camera plane (table 5.2)
