# core/viewgraph tests (issue 8). test_viewgraph: criteria, graph planning, the cost model's
# storage and bad input (no scene). test_global_servo: the globe of sec. 6.4.1 on the
# projected-feature camera: the cost model learned from recorded runs against its negative
# control (no criteria), and ORVS against FCRVS and DBRVS with and without hysteresis.
visnav_qtest(test_viewgraph SOURCES test_viewgraph.cpp LIBS visnav::viewgraph
  LABELS viewgraph TIMEOUT 60)
visnav_qtest(test_global_servo SOURCES test_global_servo.cpp LIBS visnav_viewgraph_episode
  LABELS viewgraph TIMEOUT 300 COST 94 SANITIZER_COST 34)

# `visnav-cli viewgraph train`: the JSON, the stored model, bad options.
visnav_qtest(test_viewgraph_cli SOURCES test_viewgraph_cli.cpp ../support/cli_run.h LIBS visnav::viewgraph
  visnav_viewgraph_episode visnav_appcommon
  LABELS viewgraph TIMEOUT 120)
add_dependencies(test_viewgraph_cli visnav-cli)

# Look-then-move's estimator without a scene (sec. 6.5): the M-estimator, interior angles,
# interpolation on synthetic angles, the standard errors, the radius from scale, bad input.
visnav_qtest(test_view_interpolation SOURCES test_view_interpolation.cpp LIBS visnav::viewgraph
  visnav::sim
  LABELS viewgraph TIMEOUT 120)
# Look-then-move on the projected-feature box: the image rotation check, a reduced
# SNN/WANN/FSI/SII experiment with its controls, look-then-move runs, the bench's JSON.
visnav_qtest(test_look_then_move SOURCES test_look_then_move.cpp LIBS visnav_viewgraph_episode
  LABELS viewgraph TIMEOUT 300 COST 8 SANITIZER_COST 210)  # 8 s; 210 s under ASan + UBSan

# Mobile manipulation's align step (item 7) on the projected-feature camera: the katana5 on the
# docked robot, recognition of the stored objects, ORVS to the pre-grasp view from docking
# errors, against joint replay (the negative control) and the wrong or no object on the table.
visnav_qtest(test_object_alignment SOURCES test_object_alignment.cpp LIBS visnav_viewgraph_episode
  LABELS viewgraph TIMEOUT 300 COST 12 SANITIZER_COST 62)

# Look-then-move on rendered images (bench/pose_rendered.h): 576 rendered reference views of a
# textured can, ORB matched by descriptor, 24 test views; FSI against SNN (about 20 s).
if(TARGET visnav_osg_render AND TARGET visnav_bench)
  visnav_qtest(test_pose_rendered SOURCES test_pose_rendered.cpp LIBS visnav_bench
    LABELS viewgraph render TIMEOUT 300)
endif()
# The rendered globe (bench/viewgraph_rendered.h): 199 rendered views of the Blue Marble sphere;
# verified descriptor matches keep the start's neighbour and refuse the far side, where the
# ratio test alone matches; the goal view converges with the pair-distance depth and stalls with
# the mean scale, and the last step to the pole servoes without the tilts while they are
# unobservable (about 15 s).
if(TARGET visnav_osg_render AND TARGET visnav_bench)
  visnav_qtest(test_globe_rendered SOURCES test_globe_rendered.cpp LIBS visnav_bench
    LABELS viewgraph render TIMEOUT 120)
endif()
# The rendered semi-cylinder and product box (bench/viewgraph_rendered.h): 90 rendered views of
# the panorama, 49 of the box; neighbours share verified matches, views 140 deg apart and the box's
# side and top none (about 5 s).
if(TARGET visnav_osg_render AND TARGET visnav_bench)
  visnav_qtest(test_scenes_rendered SOURCES test_scenes_rendered.cpp LIBS visnav_bench
    LABELS viewgraph render TIMEOUT 120)
endif()
