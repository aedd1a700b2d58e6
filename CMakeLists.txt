cmake_minimum_required(VERSION 3.25)
project(VisNav VERSION 0.1.0 DESCRIPTION "Teach-by-demonstration visual navigation and servoing"
        LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Line tables (-g1) rather than full DWARF in RelWithDebInfo: backtraces, sanitizer reports and
# profiles keep function, file and line; heavy files compile 25-35 % faster and the binaries are
# a fraction of the size (docs/benchmarks.md, "Test command stages"). -DVISNAV_FULL_DEBUG_INFO=ON
# for a gdb session that needs local variables.
option(VISNAV_FULL_DEBUG_INFO "RelWithDebInfo with full debug info (-g), not line tables (-g1)" OFF)
if(NOT VISNAV_FULL_DEBUG_INFO)
  foreach(lang C CXX)
    set(CMAKE_${lang}_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")
  endforeach()
endif()

find_program(VISNAV_CCACHE ccache)
if(VISNAV_CCACHE)
  # The tests share precompiled headers (cmake/VisNavTestPch.cmake); ccache caches what is
  # compiled with one only under this sloppiness (ccache manual, "Precompiled headers").
  set(_visnav_launcher env
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
      ${VISNAV_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${_visnav_launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${_visnav_launcher})
endif()

# gold (binutils, beside GNU ld) links the ~130 executables about 3x faster: 0.23 s instead of
# 0.63 s for test_global_servo (docs/benchmarks.md, "Test command stages"). GCC trees only:
# with clang's AddressSanitizer runtime gold warns about 130 symbols for every executable.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=gold VISNAV_LINKER_GOLD)
  if(VISNAV_LINKER_GOLD)
    add_link_options(-fuse-ld=gold)
  endif()
endif()

# The build tree mirrors the install tree: bin/, lib/visnav/plugins/, share/visnav/.
include(GNUInstallDirs)
set(VISNAV_PLUGIN_SUBDIR ${CMAKE_INSTALL_LIBDIR}/visnav/plugins)
set(VISNAV_RESOURCE_SUBDIR ${CMAKE_INSTALL_DATADIR}/visnav)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(VISNAV_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/${VISNAV_PLUGIN_SUBDIR})
set(VISNAV_TEST_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/test-plugins)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR})
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/resources ${CMAKE_BINARY_DIR}/${VISNAV_RESOURCE_SUBDIR}
     SYMBOLIC RESULT _visnav_link_result)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d video flann ml)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Every Qt module here, at the top, so cmake/VisNavTestPch.cmake sees each test's Qt usage (the
# servo panel's Charts, the rosbridge plugin's WebSockets).
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Test Charts WebSockets)
# Qt defines QT_TESTCASE_BUILDDIR / _SOURCEDIR as each test's own directory, for QFINDTESTDATA,
# which no test here uses (they name files from visnav::build_paths). Without them, tests of equal
# flags can share one precompiled header (cmake/VisNavTestPch.cmake).
get_target_property(_visnav_qttest_defs Qt6::Test INTERFACE_COMPILE_DEFINITIONS)
list(FILTER _visnav_qttest_defs EXCLUDE REGEX "^QT_TESTCASE_")
set_target_properties(Qt6::Test PROPERTIES INTERFACE_COMPILE_DEFINITIONS "${_visnav_qttest_defs}")

include(cmake/VisNavModule.cmake)
include(cmake/VisNavSanitize.cmake)
# The tests' paths (the checkout, visnav-cli, the plugins): tests/support/visnav_build_paths.h,
# defined in one generated file that only this library compiles.
configure_file(cmake/visnav_build_paths.cpp.in ${CMAKE_BINARY_DIR}/build_paths/visnav_build_paths.cpp
               @ONLY)
add_library(visnav_build_paths STATIC ${CMAKE_BINARY_DIR}/build_paths/visnav_build_paths.cpp)
target_include_directories(visnav_build_paths PUBLIC ${CMAKE_SOURCE_DIR}/tests/support)

enable_testing()
add_subdirectory(core)
add_subdirectory(plugins)
if(EXISTS ${CMAKE_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
add_subdirectory(bench)
add_subdirectory(tests)
add_subdirectory(packaging)

include(cmake/VisNavLayering.cmake)
include(cmake/VisNavCoreTests.cmake)
include(cmake/VisNavTestPch.cmake)
