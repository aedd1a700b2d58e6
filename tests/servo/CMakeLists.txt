# core/servo tests on the projected-feature camera (core/sim): the moments and their sensitivity
# structure (eq. 5.21 / B.14) with negative controls, and closed-loop runs of the controllers
# under the issue's iteration protocol.
visnav_qtest(test_servo SOURCES test_moments.cpp test_sensitivity.cpp test_closed_loop.cpp
  servo_test_main.cpp
  LIBS visnav::servo visnav::sim LABELS servo TIMEOUT 120)
