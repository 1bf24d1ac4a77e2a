# Tracking tests (issue 3). Shared-data tests skip with "skipped: ../shared/data not found".
parallax_add_test(tracking_trace_test trace_reader_test.cpp trace_synth_test.cpp)
target_link_libraries(tracking_trace_test PRIVATE parallax_tracking)

parallax_add_test(tracking_hid_test rift_tracker_report_test.cpp device_clock_test.cpp imu_reader_test.cpp)
target_link_libraries(tracking_hid_test PRIVATE parallax_tracking)

parallax_add_test(tracking_fusion_test orientation_fusion_test.cpp)
target_link_libraries(tracking_fusion_test PRIVATE parallax_tracking)

parallax_add_test(tracking_prediction_test pose_predictor_test.cpp prediction_evaluator_test.cpp kalman_predictor_test.cpp)
target_link_libraries(tracking_prediction_test PRIVATE parallax_tracking)
