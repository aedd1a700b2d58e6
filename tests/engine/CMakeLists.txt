visnav_qtest(test_engine SOURCES test_engine.cpp LIBS visnav::engine LABELS engine)
