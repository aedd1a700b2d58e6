# Render service tests: offscreen OSG rendering through EGL (plugins/sim-osg/src/render).
# Regenerate the golden images with VISNAV_UPDATE_GOLDEN=1 (see test_render.cpp).
visnav_qtest(test_render SOURCES test_render.cpp
  LIBS visnav_osg_render Qt6::Test opencv_imgcodecs opencv_imgproc Threads::Threads
  LABELS render TIMEOUT 120)
# The render service's worker thread and its concurrent callers run under ThreadSanitizer too.
set_property(GLOBAL APPEND PROPERTY VISNAV_THREAD_TESTS test_render)
# The operator's 3D scene view and geometry::lookAt, on resources/worlds/default.json.
# VISNAV_SAVE_SCENE_VIEW=file.png saves the oblique view (docs/screenshots/scene-view.png).
visnav_qtest(test_render_scene_view SOURCES test_scene_view.cpp
  LIBS visnav_osg_render Qt6::Test opencv_imgcodecs opencv_imgproc
  LABELS render TIMEOUT 120)
