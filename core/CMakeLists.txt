# Core modules, plain C++20 without Qt. Each module globs its own src/*.cpp.
# Order = dependency order (docs/architecture.md): a module links only modules above it.
add_subdirectory(geometry)
add_subdirectory(hardware)
add_subdirectory(faults)  # fault-injecting devices for tests and bench faults
add_subdirectory(recording)  # recording and replay of runs (docs/recording.md)
# Controller-side modules (never link sim or engine: cmake/VisNavLayering.cmake).
add_subdirectory(vision)
add_subdirectory(calibration)  # omni image circle, hand-eye extrinsics (docs/calibration.md)
add_subdirectory(servo)
add_subdirectory(tuning)  # gain tuning (CMA-ES), pure Eigen
add_subdirectory(store)
foreach(m navigation viewgraph mission)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
add_subdirectory(sim)
add_subdirectory(engine)
# Engine-side modules built on the engine's task interface.
foreach(m teach)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
