# Frame timing core: fake clock and scripted costs only, nothing sleeps in real time.
parallax_add_test(frame_timing_tests
  display_clock_test.cpp
  frame_pacer_test.cpp
  budget_governor_test.cpp
  frame_loop_test.cpp
  replay_report_test.cpp)
target_link_libraries(frame_timing_tests PRIVATE parallax_frame PkgConfig::STB)
