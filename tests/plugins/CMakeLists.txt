# Misbehaving plugins, built into a directory of their own so the real registry never sees them.
set(_modes throws=1 blocks=2 wrong-abi=3 factory-throws=4 factory-fails=5 nan=6)
set(_fault_plugins "")
foreach(entry IN LISTS _modes)
  string(REPLACE "=" ";" pair ${entry})
  list(GET pair 0 mode_name)
  list(GET pair 1 mode_value)
  visnav_plugin(fault-${mode_name} SOURCES faulty_plugins.cpp OUTPUT_DIR ${VISNAV_TEST_PLUGIN_OUTPUT_DIR})
  target_compile_definitions(visnav-plugin-fault-${mode_name} PRIVATE
    VISNAV_FAULT_MODE=${mode_value} VISNAV_FAULT_NAME="fault-${mode_name}")
  list(APPEND _fault_plugins visnav-plugin-fault-${mode_name})
endforeach()

visnav_qtest(test_plugins SOURCES test_plugins.cpp LIBS visnav::engine)
add_dependencies(test_plugins ${_fault_plugins} visnav-plugin-sim-osg)
