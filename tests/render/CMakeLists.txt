# Render service tests: offscreen OSG rendering through EGL (plugins/sim-osg/src/render).
# Regenerate the golden images with VISNAV_UPDATE_GOLDEN=1 (see test_render.cpp).
visnav_qtest(test_render SOURCES test_render.cpp
  LIBS visnav_osg_render Qt6::Test opencv_imgcodecs opencv_imgproc Threads::Threads
  LABELS render TIMEOUT 120)
