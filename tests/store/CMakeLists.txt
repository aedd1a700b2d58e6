# The test class uses Q_OBJECT; visnav_qtest does not turn on moc itself.
visnav_qtest(test_store SOURCES test_store.cpp LIBS visnav::store)
