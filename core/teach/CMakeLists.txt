# core/teach: teach mode (issue 6) — the live waypoint quality, the capture of waypoints by
# demonstration and the engine task that runs both (docs/user-guide.md, "Teaching a map").
file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_core_module(teach SOURCES ${_src}
  PUBLIC_DEPS visnav::engine visnav::store visnav::vision visnav::navigation Threads::Threads
  PRIVATE_DEPS opencv_core opencv_imgproc)
