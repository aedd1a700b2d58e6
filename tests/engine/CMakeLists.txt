visnav_qtest(test_engine SOURCES test_engine.cpp LIBS visnav::engine LABELS engine)
set_tests_properties(test_engine PROPERTIES RUN_SERIAL TRUE)  # wall-clock timing
