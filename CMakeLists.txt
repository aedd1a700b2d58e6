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

find_program(VISNAV_CCACHE ccache)
if(VISNAV_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER ${VISNAV_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${VISNAV_CCACHE})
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
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d video flann)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Test)

include(cmake/VisNavModule.cmake)
include(cmake/VisNavSanitize.cmake)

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
