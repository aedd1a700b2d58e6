# sim-osg: the simulated robot (core/sim kinematics) with cameras rendered by OpenSceneGraph
# offscreen through EGL (src/render, one render thread owns the scene graph).
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osg osgDB osgGA osgUtil osgViewer)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

# --- render service (static, also linked by the render tests) ---
file(GLOB _render_src CONFIGURE_DEPENDS src/render/*.cpp)
add_library(visnav_osg_render STATIC ${_render_src})
target_include_directories(visnav_osg_render PUBLIC src/render
                           SYSTEM PRIVATE ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(visnav_osg_render PUBLIC visnav::sim
  PRIVATE ${OPENSCENEGRAPH_LIBRARIES} OpenGL::OpenGL OpenGL::EGL opencv_imgproc opencv_imgcodecs
          Threads::Threads)
target_compile_options(visnav_osg_render PRIVATE -Wall -Wextra)

# --- the plugin: devices over core/sim + the render service ---
file(GLOB _plugin_src CONFIGURE_DEPENDS src/*.cpp)
visnav_plugin(sim-osg SOURCES ${_plugin_src}
  LIBS visnav::sim visnav_osg_render nlohmann_json::nlohmann_json)
install(TARGETS visnav-plugin-sim-osg LIBRARY DESTINATION ${VISNAV_PLUGIN_SUBDIR})
