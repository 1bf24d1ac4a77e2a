# Frame timing core: fake clock and scripted costs only, nothing sleeps in real time.
parallax_add_test(frame_timing_tests
  display_clock_test.cpp
  frame_pacer_test.cpp
  budget_governor_test.cpp
  frame_loop_test.cpp
  replay_report_test.cpp
  plot_canvas_test.cpp
  cadence_lock_test.cpp
  frame_spool_test.cpp
  mann_whitney_test.cpp
  pareto_ladder_test.cpp)
target_link_libraries(frame_timing_tests PRIVATE parallax_frame PkgConfig::STB)

# Replay with the real renderer (lavapipe, validation on): report, determinism, timewarp.
parallax_add_test(replay_tests replay_test.cpp)
target_link_libraries(replay_tests PRIVATE parallax_commands parallax_render_testing)
target_compile_definitions(replay_tests PRIVATE PARALLAX_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")

# `parallax replay` as a user runs it: exit codes, messages, files.
parallax_add_test(replay_cli_test replay_cli_test.cpp)
target_link_libraries(replay_cli_test PRIVATE parallax_render parallax_tracking nlohmann_json::nlohmann_json)
target_compile_definitions(replay_cli_test PRIVATE PARALLAX_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
add_dependencies(replay_cli_test parallax)

# `parallax view`: the present display clock on a fake clock, and the command in a window
# on a private Xvfb server (skipped, with a message, when Xvfb cannot start).
parallax_add_test(view_tests view_test.cpp)
target_link_libraries(view_tests PRIVATE parallax_window nlohmann_json::nlohmann_json)
target_compile_definitions(view_tests PRIVATE PARALLAX_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
add_dependencies(view_tests parallax)

# `parallax tradeoff`: the image metrics on known images, and the command as a user runs
# it (lavapipe, validation on): tiny runs of each knob, refusals.
parallax_add_test(image_error_test image_error_test.cpp tradeoff_plot_test.cpp contact_sheet_test.cpp lens_density_test.cpp
                  antialiasing_error_test.cpp)
target_link_libraries(image_error_test PRIVATE parallax_commands)

# The inter-eye difference on a real stereo frame (lavapipe, validation on).
parallax_add_test(inter_eye_test inter_eye_test.cpp)
target_link_libraries(inter_eye_test PRIVATE parallax_commands parallax_render_testing)

# The governor's curves file and its measured knobs (no device).
parallax_add_test(governor_curves_test governor_curves_test.cpp)
target_link_libraries(governor_curves_test PRIVATE parallax_commands)
target_compile_definitions(governor_curves_test PRIVATE PARALLAX_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")

# The knee the budgets are stated at (runtime/pareto_knee.hpp), on made-up fronts (no device).
parallax_add_test(pareto_knee_test pareto_knee_test.cpp)
target_link_libraries(pareto_knee_test PRIVATE parallax_commands)

parallax_add_test(tradeoff_cli_test tradeoff_cli_test.cpp)
target_link_libraries(tradeoff_cli_test PRIVATE parallax_render nlohmann_json::nlohmann_json)
target_compile_definitions(tradeoff_cli_test PRIVATE PARALLAX_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
add_dependencies(tradeoff_cli_test parallax)

# `parallax predict`: the error-vs-horizon plot's layout, and the command over several
# traces (tables, JSON, PNG beside it, refusals).
parallax_add_test(predict_cli_test predict_cli_test.cpp)
target_link_libraries(predict_cli_test PRIVATE parallax_commands PkgConfig::STB)
target_compile_definitions(predict_cli_test PRIVATE PARALLAX_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
add_dependencies(predict_cli_test parallax)

# `parallax budget`: its judgement on made-up measurements (no device), and as CI runs it
# (lavapipe, validation on): counters of known draws, a
# counter limit one below the measured value, a shifted baseline, JUnit against
# tests/runtime/junit.xsd (xmllint), refusals.
parallax_add_test(budget_check_test budget_check_test.cpp)
target_link_libraries(budget_check_test PRIVATE parallax_commands)

parallax_add_test(budget_cli_test budget_cli_test.cpp)
target_link_libraries(budget_cli_test PRIVATE parallax_render nlohmann_json::nlohmann_json)
target_compile_definitions(budget_cli_test PRIVATE PARALLAX_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
add_dependencies(budget_cli_test parallax)

# The project's own budget (replays/budgets/default.json) as CI runs it: counters enforced,
# times noted only. Exit 3 here means a change did more work than the file allows.
add_test(NAME budget_default
         COMMAND parallax budget --quiet --budget ${CMAKE_SOURCE_DIR}/replays/budgets/default.json
                 --report ${CMAKE_BINARY_DIR}/test-output/budget_default/report.json
                 --junit ${CMAKE_BINARY_DIR}/test-output/budget_default/junit.xml
                 --markdown ${CMAKE_BINARY_DIR}/test-output/budget_default/table.md)
set_tests_properties(budget_default PROPERTIES TIMEOUT 180
                     ENVIRONMENT "PARALLAX_VALIDATION=1;PARALLAX_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache/budget_default")
