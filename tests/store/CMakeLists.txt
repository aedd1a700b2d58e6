visnav_qtest(test_store SOURCES test_store.cpp LIBS visnav::store)
