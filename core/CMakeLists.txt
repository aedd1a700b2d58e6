# Core modules, plain C++20 without Qt. Each module globs its own src/*.cpp.
# Order = dependency order (docs/architecture.md): a module links only modules above it.
add_subdirectory(geometry)
add_subdirectory(hardware)
add_subdirectory(sim)
add_subdirectory(store)
add_subdirectory(engine)
