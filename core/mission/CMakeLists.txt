# core/mission: the mission executor (an explicit state machine over route legs, sec. 3.1 and
# 4.5) and the recording of its runs in the store (docs/missions.md). A controller module: it
# never links sim or engine; app/common/mission_task.h adapts it to the engine.
file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_core_module(mission SOURCES ${_src} PUBLIC_DEPS visnav::navigation visnav::store)
