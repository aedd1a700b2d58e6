# Teach mode (issue 6). test_view_criteria: the control criteria of sec. 6.2.1 and the waypoint
# quality on synthetic feature sets. test_teach: teaching in the simulator (sim-osg, lock-step)
# into a database, and the warnings of a weak view.
visnav_qtest(test_view_criteria SOURCES test_view_criteria.cpp LIBS visnav::teach LABELS teach
             TIMEOUT 30)
visnav_qtest(test_teach SOURCES test_teach.cpp LIBS visnav_appcommon visnav::teach opencv_imgcodecs
             LABELS teach TIMEOUT 180)
add_dependencies(test_teach visnav-plugin-sim-osg)
