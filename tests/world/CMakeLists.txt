# The world file loader and the default world (docs/world-format.md).
visnav_qtest(test_world SOURCES test_world.cpp LIBS visnav::sim)
