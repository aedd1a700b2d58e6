# core/vision tests. test_features: primitives without rendering (extractors, matcher,
# orientation statistics, selection, calibration files, camera models, flow purge, ttc grid on
# a projected-feature camera). test_perception: the issue's rendered acceptance cases.
visnav_qtest(test_features SOURCES test_features.cpp test_calibration.cpp test_ttc.cpp
  LIBS visnav::vision opencv_imgcodecs opencv_imgproc LABELS vision TIMEOUT 60)
if(TARGET visnav_osg_render AND TARGET visnav_bench)
  visnav_qtest(test_perception SOURCES test_perception.cpp
    LIBS visnav::vision visnav_bench visnav_osg_render opencv_imgcodecs opencv_imgproc
    LABELS vision render TIMEOUT 120)
endif()
