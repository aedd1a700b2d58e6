# Precompiled headers shared by the QtTest executables (included after all tests are defined).
# <QtTest>, Eigen, OpenCV core and nlohmann/json cost a test file about 3 s to parse; most test
# executables have one or two files, so a header per test would not pay. Instead the tests are
# grouped by everything a precompiled header must agree on: the Qt modules whose usage
# requirements reach the test (they define QT_<MODULE>_LIB, and <QtTest> changes with
# QT_GUI_LIB / QT_WIDGETS_LIB), the test's own compile definitions and options. Each group of
# at least three gets one header target (visnav_test_pch_<n>, built from tests/pch/main.cpp with
# the same definitions) and its tests reuse it. A test that fits no group compiles as before.
# Our own libraries add no interface definitions; if one ever does, the compiler refuses the
# header for the tests it reaches (gcc falls back to parsing, clang fails the build): add its
# definitions to the key below.
set(_visnav_pch_headers <QtTest/QtTest> <Eigen/Core> <Eigen/Geometry> <opencv2/core.hpp>
    <nlohmann/json.hpp> <algorithm> <chrono> <cmath> <functional> <map> <memory> <optional>
    <string> <vector>)

# The Qt targets whose usage requirements reach `target`: its direct link libraries and their
# INTERFACE_LINK_LIBRARIES, transitively ($<LINK_ONLY:...> entries carry no usage requirements).
function(_visnav_qt_usage target out)
  get_target_property(pending ${target} LINK_LIBRARIES)
  set(seen "")
  set(qt "")
  while(pending)
    list(POP_FRONT pending lib)
    if(NOT TARGET ${lib} OR lib IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${lib})
    get_target_property(real ${lib} ALIASED_TARGET)
    if(real)
      set(lib ${real})
    endif()
    if(lib MATCHES "^Qt6::")
      list(APPEND qt ${lib})
    endif()
    get_target_property(next ${lib} INTERFACE_LINK_LIBRARIES)
    if(next)
      list(APPEND pending ${next})
    endif()
  endwhile()
  list(REMOVE_DUPLICATES qt)
  list(SORT qt)
  set(${out} ${qt} PARENT_SCOPE)
endfunction()

set(_visnav_pch_keys "")
foreach(t IN LISTS _visnav_test_targets)
  get_target_property(is_qtest ${t} VISNAV_QTEST)
  if(NOT is_qtest)
    continue()
  endif()
  _visnav_qt_usage(${t} qt)
  get_target_property(defs ${t} COMPILE_DEFINITIONS)
  get_target_property(opts ${t} COMPILE_OPTIONS)
  string(MD5 key "${qt}|${defs}|${opts}")
  if(NOT key IN_LIST _visnav_pch_keys)
    list(APPEND _visnav_pch_keys ${key})
    set(_visnav_pch_qt_${key} ${qt})
    set(_visnav_pch_first_${key} ${t})
  endif()
  list(APPEND _visnav_pch_tests_${key} ${t})
endforeach()

set(_visnav_pch_n 0)
foreach(key IN LISTS _visnav_pch_keys)
  list(LENGTH _visnav_pch_tests_${key} count)
  if(count LESS 3)
    continue()
  endif()
  set(pch visnav_test_pch_${_visnav_pch_n})
  math(EXPR _visnav_pch_n "${_visnav_pch_n} + 1")
  set(first ${_visnav_pch_first_${key}})
  add_executable(${pch} EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/tests/pch/main.cpp)
  target_link_libraries(${pch} PRIVATE ${_visnav_pch_qt_${key}} Eigen3::Eigen opencv_core
                                       nlohmann_json::nlohmann_json)
  foreach(prop COMPILE_DEFINITIONS COMPILE_OPTIONS)
    get_target_property(value ${first} ${prop})
    if(value)
      set_property(TARGET ${pch} PROPERTY ${prop} "${value}")
    endif()
  endforeach()
  target_precompile_headers(${pch} PRIVATE ${_visnav_pch_headers})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # No input timestamps in the header, so one restored from ccache into a fresh checkout is
    # valid (ccache manual, "Precompiled headers").
    target_compile_options(${pch} PRIVATE -Xclang -fno-pch-timestamp)
  endif()
  foreach(t IN LISTS _visnav_pch_tests_${key})
    target_precompile_headers(${t} REUSE_FROM ${pch})
  endforeach()
  string(REPLACE ";" " " qt "${_visnav_pch_qt_${key}}")
  message(STATUS "${pch}: ${count} tests (${qt})")
endforeach()
