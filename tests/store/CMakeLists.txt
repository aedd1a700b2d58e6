visnav_qtest(test_store SOURCES test_store.cpp LIBS visnav::store)
visnav_qtest(test_map_store SOURCES test_map_store.cpp test_capture_writer.cpp map_fixtures.h
             LIBS visnav::store)
visnav_qtest(test_feature_codec SOURCES test_feature_codec.cpp LIBS visnav::store)
visnav_qtest(test_map_editing SOURCES test_map_editing.cpp map_fixtures.h LIBS visnav::store
             SQLite::SQLite3)
