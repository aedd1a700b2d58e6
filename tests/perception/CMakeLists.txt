# The perception pipeline and the engine's perception tasks: wall approach in the simulator
# (sim-osg plugin, lock-step), sensor faults from wrong images, no NaN without features, the
# "perception needed" switch and live settings (fake cameras).
visnav_qtest(test_perception_pipeline SOURCES test_perception_pipeline.cpp
  LIBS visnav_appcommon opencv_imgproc LABELS perception TIMEOUT 120)
add_dependencies(test_perception_pipeline visnav-plugin-sim-osg)
