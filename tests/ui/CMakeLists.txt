# The operator window on QT_QPA_PLATFORM=offscreen against the real simulator (sim-osg plugin,
# wall clock): driving keys, e-stop, joystick, saved layout, images, and a frozen UI thread.
visnav_qtest(test_ui SOURCES test_ui.cpp LIBS visnav_ui Qt6::Widgets LABELS ui TIMEOUT 120)
add_dependencies(test_ui visnav-plugin-sim-osg)
set_tests_properties(test_ui PROPERTIES RUN_SERIAL TRUE)  # measures the engine's wall-clock rate
# The map view and its editor on a temporary database (no engine): edits, undo/redo, rows.
visnav_qtest(test_map_view SOURCES test_map_view.cpp map_test_fixtures.h
             LIBS visnav_ui Qt6::Widgets SQLite::SQLite3 LABELS ui)
# The perception panel, overlays and settings page against an engine with fake cameras.
visnav_qtest(test_perception_ui SOURCES test_perception_ui.cpp
  LIBS visnav_ui Qt6::Widgets opencv_imgproc LABELS ui perception TIMEOUT 120)
# The Teach panel: three waypoints taught by pressing C, rows checked in the database.
visnav_qtest(test_teach_ui SOURCES test_teach_ui.cpp LIBS visnav_ui Qt6::Widgets LABELS ui teach
             TIMEOUT 120)
add_dependencies(test_teach_ui visnav-plugin-sim-osg)

# The visual-servoing panel: a moments run to convergence, Stop mid-run, teaching an object
# reference view into a temporary map database and servoing to it (rendered poster).
visnav_qtest(test_servo_panel SOURCES test_servo_panel.cpp
  LIBS visnav_ui visnav_osg_render Qt6::Widgets LABELS ui servo TIMEOUT 180)
# The global-servoing panel on the globe: training, an ORVS run equal to bench::runGlobalServo,
# the switching timeline, Stop mid-run (issue 8).
visnav_qtest(test_viewgraph_panel SOURCES test_viewgraph_panel.cpp
  LIBS visnav_ui Qt6::Widgets LABELS ui viewgraph TIMEOUT 60)

# Gamepad teleoperation on an SDL virtual game controller (no hardware): dead-man, e-stop,
# no restart after a resume while held, unplugged mid-drive.
find_package(SDL2 REQUIRED)
visnav_qtest(test_gamepad SOURCES test_gamepad.cpp LIBS visnav_ui SDL2::SDL2 LABELS ui hardware
             TIMEOUT 60)

# The connection dialog, a profile session's status bar and the Record action (issue 9).
visnav_qtest(test_hardware_ui SOURCES test_hardware_ui.cpp LIBS visnav_ui Qt6::Widgets
             LABELS ui hardware recording TIMEOUT 120)
add_dependencies(test_hardware_ui visnav-plugin-sim-osg)
# The replay panel: two corridor-centering controllers on a recorded run (issue 9).
if(TARGET visnav_gui_sessions)
  visnav_qtest(test_replay_panel SOURCES test_replay_panel.cpp
    LIBS visnav_gui_sessions visnav_bench Qt6::Widgets LABELS ui recording render TIMEOUT 180)
  add_dependencies(test_replay_panel visnav-plugin-sim-osg)
  # File > Connect to hardware… end to end: the window's action, the dialog, a refused profile,
  # the switch to a fake rosbridge robot and away from it (its last command zero) (issue 9).
  visnav_qtest(test_session_switch SOURCES test_session_switch.cpp
    LIBS visnav_gui_sessions visnav_rosbridge_fake Qt6::Widgets LABELS ui hardware TIMEOUT 120)
  add_dependencies(test_session_switch visnav-plugin-sim-osg visnav-plugin-rosbridge)
endif()
