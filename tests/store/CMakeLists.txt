visnav_qtest(test_store SOURCES test_store.cpp LIBS visnav::store)
visnav_qtest(test_map_store SOURCES test_map_store.cpp test_capture_writer.cpp map_fixtures.h
             LIBS visnav::store)
visnav_qtest(test_feature_codec SOURCES test_feature_codec.cpp LIBS visnav::store)
visnav_qtest(test_map_editing SOURCES test_map_editing.cpp map_fixtures.h LIBS visnav::store
             SQLite::SQLite3)
# visnav-cli map list / export / import through the executable.
if(TARGET visnav-cli)
  visnav_qtest(test_map_cli SOURCES test_map_cli.cpp map_fixtures.h ../support/cli_run.h
               LIBS visnav::store SQLite::SQLite3 LABELS store TIMEOUT 120)
  add_dependencies(test_map_cli visnav-cli)
endif()
