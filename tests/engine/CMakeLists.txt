visnav_qtest(test_engine SOURCES test_engine.cpp ../support/wall_clock_attempts.h LIBS visnav::engine LABELS engine)
set_tests_properties(test_engine PROPERTIES RUN_SERIAL TRUE)  # wall-clock timing
