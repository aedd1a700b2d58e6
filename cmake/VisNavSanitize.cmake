# Sanitizer and fuzzing builds (docs/safety.md). Each uses its own build directory:
#   -DVISNAV_SANITIZE=address,undefined   AddressSanitizer + UndefinedBehaviorSanitizer (gcc or clang)
#   -DVISNAV_SANITIZE=thread              ThreadSanitizer (build-tsan)
#   -DVISNAV_FUZZ=ON                      libFuzzer targets in tests/fuzz + ASan/UBSan, clang only
#                                         (build-asan: also the ASan + UBSan core tests)
# Every finding is fatal (-fno-sanitize-recover=all), so a test that trips one fails.
# `visnav_core_tests` / `visnav_engine_tests` (cmake/VisNavCoreTests.cmake) build only the test
# executables that need nothing beyond core, so these builds skip the GUI, the app and OSG.
set(VISNAV_SANITIZE "" CACHE STRING "Sanitizers for every target: address,undefined or thread")
option(VISNAV_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)

set(VISNAV_SANITIZER_FLAGS "")
if(VISNAV_SANITIZE)
  string(REPLACE ";" "," _visnav_san "${VISNAV_SANITIZE}")
  if(_visnav_san MATCHES "thread" AND _visnav_san MATCHES "address")
    message(FATAL_ERROR "VISNAV_SANITIZE: thread cannot be combined with address")
  endif()
  set(VISNAV_SANITIZER_FLAGS -fsanitize=${_visnav_san})
endif()
if(VISNAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VISNAV_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Instrument everything for coverage; only the fuzz targets link libFuzzer's main.
  set(VISNAV_SANITIZER_FLAGS -fsanitize=fuzzer-no-link,address,undefined)
endif()
if(VISNAV_SANITIZER_FLAGS)
  # Line tables only (-g1) instead of full debug info: enough for the symbolized stack of every
  # finding, and these trees build much faster cold (docs/safety.md, stage times). -O2 as in
  # RelWithDebInfo: the servo and tuning tests are Eigen-heavy and crawl at -O1.
  foreach(lang C CXX)
    set(CMAKE_${lang}_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")
  endforeach()
  add_compile_options(${VISNAV_SANITIZER_FLAGS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  string(REPLACE "fuzzer-no-link," "" _visnav_link "${VISNAV_SANITIZER_FLAGS}")
  add_link_options(${_visnav_link})
endif()
