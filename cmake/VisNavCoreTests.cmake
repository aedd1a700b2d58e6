# The test executables that need nothing beyond core (no visnav_ui, app, bench, OSG renderer
# and no extra targets such as plugins or visnav-cli), found from the link graph after all
# tests are defined, so a new tests/<area> joins the sanitizer stages by itself:
#   visnav_core_tests    all of them (ASan + UBSan stage of ./dev.sh test)
#   visnav_engine_tests  those that link visnav_engine directly, plus the tests of other threaded
#                        services that declare themselves with
#                        set_property(GLOBAL APPEND PROPERTY VISNAV_THREAD_TESTS <test>)
#                        (the OSG render service's test_render) (ThreadSanitizer stage)
# The names are written to <build>/core-tests.txt and <build>/engine-tests.txt for ctest -R.
set(_visnav_not_core visnav_ui visnav_appcommon visnav_bench visnav_osg_render)

function(_visnav_tests_in dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    _visnav_tests_in(${sub} sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

_visnav_tests_in(${CMAKE_SOURCE_DIR}/tests _visnav_test_targets)
set(_visnav_core_tests "")
set(_visnav_engine_tests "")
foreach(t IN LISTS _visnav_test_targets)
  get_target_property(type ${t} TYPE)
  if(NOT type STREQUAL "EXECUTABLE" OR NOT t MATCHES "^test_")  # tools, fuzz targets
    continue()
  endif()
  get_target_property(extra ${t} MANUALLY_ADDED_DEPENDENCIES)
  if(extra)
    continue()  # needs visnav-cli, plugins, ...
  endif()
  set(_links "")
  _visnav_collect_links(${t} _links)
  set(core TRUE)
  foreach(bad IN LISTS _visnav_not_core)
    if(bad IN_LIST _links)
      set(core FALSE)
    endif()
  endforeach()
  if(core)
    list(APPEND _visnav_core_tests ${t})
    # Threaded: links the engine itself (not through e.g. teach, whose tests are pure
    # functions) and is not a fuzz replay (single-threaded parsers).
    get_target_property(direct ${t} LINK_LIBRARIES)
    if((visnav::engine IN_LIST direct OR visnav_engine IN_LIST direct) AND NOT t MATCHES "^test_fuzz_")
      list(APPEND _visnav_engine_tests ${t})
    endif()
  endif()
endforeach()
get_property(_visnav_thread_tests GLOBAL PROPERTY VISNAV_THREAD_TESTS)
foreach(t IN LISTS _visnav_thread_tests)
  if(TARGET ${t} AND NOT t IN_LIST _visnav_engine_tests)
    list(APPEND _visnav_engine_tests ${t})
  endif()
endforeach()
add_custom_target(visnav_core_tests DEPENDS ${_visnav_core_tests})
add_custom_target(visnav_engine_tests DEPENDS ${_visnav_engine_tests})
# The fuzz replays (tests/fuzz) are core-only too; in a VISNAV_FUZZ tree their executables are
# the fuzz_* targets (built by visnav_fuzzers), so only the test names join the list.
get_property(_visnav_replays GLOBAL PROPERTY VISNAV_FUZZ_REPLAY_TESTS)
set(_c_names ${_visnav_core_tests})
foreach(t IN LISTS _visnav_replays)
  if(NOT t IN_LIST _c_names)
    list(APPEND _c_names ${t})
  endif()
endforeach()
string(REPLACE ";" "\n" _c "${_c_names}")
string(REPLACE ";" "\n" _e "${_visnav_engine_tests}")
file(WRITE ${CMAKE_BINARY_DIR}/core-tests.txt "${_c}\n")
file(WRITE ${CMAKE_BINARY_DIR}/engine-tests.txt "${_e}\n")
