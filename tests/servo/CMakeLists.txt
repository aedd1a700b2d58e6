# core/servo tests on the projected-feature camera (core/sim): the moments and their sensitivity
# structure (eq. 5.21 / B.14) with negative controls, and closed-loop runs of the controllers
# under the issue's iteration protocol (moments, IBVS, virtual camera plane).
visnav_qtest(test_servo SOURCES test_moments.cpp test_sensitivity.cpp test_closed_loop.cpp
  test_virtual_plane.cpp test_arms.cpp servo_test_main.cpp
  LIBS visnav::servo visnav::sim LABELS servo TIMEOUT 120 SANITIZER_COST 11)

# `visnav-cli servo` on the shipped scenarios, JSON numbers checked.
visnav_qtest(test_servo_cli SOURCES test_servo_cli.cpp LABELS servo TIMEOUT 120)
add_dependencies(test_servo_cli visnav-cli)

# `visnav-cli servo` with the camera on a simulated arm (camera.mount arm6 | katana5).
visnav_qtest(test_servo_arm_cli SOURCES test_servo_arm_cli.cpp LABELS servo TIMEOUT 120)
add_dependencies(test_servo_arm_cli visnav-cli)

# The gain-tuning optimiser (core/tuning): CMA-ES and its model-assisted pre-selection.
visnav_qtest(test_tuning SOURCES test_cma_es.cpp LIBS visnav::tuning LABELS servo TIMEOUT 300 COST 13
  SANITIZER_COST 114)

# A short seeded tuning run on tune-6dof.json must cut the eq. 5.24 cost.
visnav_qtest(test_gain_tuning SOURCES test_gain_tuning.cpp LIBS visnav_bench LABELS servo
  TIMEOUT 120)
