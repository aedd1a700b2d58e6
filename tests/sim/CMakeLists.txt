visnav_qtest(test_kinematics SOURCES test_kinematics.cpp LIBS visnav::sim)
