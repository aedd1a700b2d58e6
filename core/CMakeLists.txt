# Core modules, plain C++20 without Qt. Each module globs its own src/*.cpp.
# Order = dependency order (docs/architecture.md): a module links only modules above it.
add_subdirectory(geometry)
add_subdirectory(hardware)
# Controller-side modules (never link sim or engine: cmake/VisNavLayering.cmake).
foreach(m vision servo navigation viewgraph)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
add_subdirectory(sim)
add_subdirectory(store)
add_subdirectory(engine)
