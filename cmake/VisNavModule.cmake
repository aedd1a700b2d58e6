include(${CMAKE_CURRENT_LIST_DIR}/VisNavMoc.cmake)

# visnav_core_module(NAME SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...)
# A core module lives in core/<name>/{include/visnav/<name>,src}; its headers are visible
# only to targets that link it, so the compiler enforces the layering of docs/architecture.md.
function(visnav_core_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target visnav_${name})
  if(M_SOURCES)
    add_library(${target} STATIC ${M_SOURCES})
    target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(${target} PUBLIC ${M_PUBLIC_DEPS} PRIVATE ${M_PRIVATE_DEPS})
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(${target} INTERFACE ${M_PUBLIC_DEPS})
  endif()
  add_library(visnav::${name} ALIAS ${target})
endfunction()

# visnav_qtest(NAME SOURCES ... LIBS ... [LABELS ...] [TIMEOUT s])
function(visnav_qtest name)
  cmake_parse_arguments(T "" "TIMEOUT;COST;SANITIZER_COST" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  visnav_moc(${name})
  # visnav_build_paths: where the checkout, visnav-cli and the plugins are (CMakeLists.txt).
  target_link_libraries(${name} PRIVATE Qt6::Test visnav_build_paths ${T_LIBS})
  if(VISNAV_SANITIZER_FLAGS)
    # A test may skip a pure performance assertion in a sanitizer tree, never a functional one:
    # the instrumentation alone makes code several times slower (docs/safety.md).
    target_compile_definitions(${name} PRIVATE VISNAV_SANITIZER_TREE=1)
  endif()
  # Shares a precompiled header with the tests of the same build flags (cmake/VisNavTestPch.cmake).
  # -Winvalid-pch: a test whose flags stop matching its group's says so instead of silently
  # parsing everything again.
  set_target_properties(${name} PROPERTIES VISNAV_QTEST TRUE)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${name} PRIVATE -Winvalid-pch)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  if(VISNAV_SANITIZER_FLAGS)
    # The same work instrumented runs 2-5x slower (ThreadSanitizer up to 10x), more on a
    # loaded machine: the timeout guards against a hang, not against the instrumentation.
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 5")
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;OPENCV_FOR_THREADS_NUM=1;VISNAV_PLUGIN_PATH=")
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
  # COST / SANITIZER_COST: the test's seconds under `ctest -j` in the release / sanitizer tree
  # (docs/benchmarks.md). CTest starts the costliest tests first; without a cost (a fresh clone
  # has no CTestCostData.txt) it keeps the declared order, and a 170 s test declared late made
  # the whole stage wait for it.
  if(VISNAV_SANITIZER_FLAGS AND T_SANITIZER_COST)
    set_tests_properties(${name} PROPERTIES COST ${T_SANITIZER_COST})
  elseif(NOT VISNAV_SANITIZER_FLAGS AND T_COST)
    set_tests_properties(${name} PROPERTIES COST ${T_COST})
  endif()
endfunction()
