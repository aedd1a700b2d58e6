# The demo end to end: lock-step determinism with rendering, and visnav-cli's handling of
# signals and bad input.
visnav_qtest(test_demo SOURCES test_demo.cpp LIBS visnav_appcommon TIMEOUT 180)
add_dependencies(test_demo visnav-cli visnav-plugin-sim-osg)
set_tests_properties(test_demo PROPERTIES RUN_SERIAL TRUE)  # --realtime case measures time
