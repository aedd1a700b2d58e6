# One QtTest executable per area, registered with CTest (visnav_qtest in cmake/VisNavModule.cmake).
# Each area's folder has its own CMakeLists.txt.
file(GLOB _areas LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area IN LISTS _areas)
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
