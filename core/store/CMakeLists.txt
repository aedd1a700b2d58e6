file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
visnav_core_module(store SOURCES ${_src} PUBLIC_DEPS SQLite::SQLite3 Threads::Threads)
# Written into meta.created_by of every new database.
target_compile_definitions(visnav_store PRIVATE VISNAV_STORE_VERSION="${PROJECT_VERSION}")
