# The Debian package (docs/packaging.md): `cmake --build build --target package` writes
# build/visnav_<version>_<arch>.deb with bin/visnav, bin/visnav-cli, the plugins under
# lib/visnav/plugins and the resources under share/visnav; packaging/check-package.sh checks it.
# The AppStream ID names the desktop entry and the metainfo (org.example.visnav).
install(FILES org.example.visnav.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES org.example.visnav.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${CMAKE_SOURCE_DIR}/resources/icons/visnav.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME visnav)
set(CPACK_PACKAGE_VENDOR "VisNav")
set(CPACK_PACKAGE_CONTACT "VisNav developers <visnav@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Teach-by-demonstration visual navigation and visual servoing")
set(CPACK_PACKAGE_INSTALL_DIRECTORY /usr)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Shared-library dependencies are read off the binaries (dpkg-shlibdeps). What is loaded at run
# time and so invisible to it is listed by hand: the Qt SVG image plugin (icons), Mesa's EGL
# and GL drivers (the software renderer of the simulator) and the X/xcb platform plugin.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6svg6, qt6-qpa-plugins, libegl-mesa0, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "VisNav is an operator application with which a mobile robot is taught by demonstration\n\
 (waypoints of omnidirectional and pan-tilt views in a topological map) and then runs\n\
 missions on vision alone: topological localization, reactive visual behaviours, visual\n\
 homing and image-moment visual servoing. It runs against a simulated world or against\n\
 real hardware through plugins (USB cameras, ROS robots via rosbridge).")
include(CPack)
