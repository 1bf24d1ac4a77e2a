# Real renders on the real device (lavapipe) with the Khronos validation layer on.
add_library(parallax_render_testing STATIC render_testing.cpp)
target_link_libraries(parallax_render_testing PUBLIC parallax_render GTest::gtest)

parallax_add_test(render_projection_test projection_test.cpp)
target_link_libraries(render_projection_test PRIVATE parallax_render_testing)

parallax_add_test(render_graph_test render_graph_test.cpp)
target_link_libraries(render_graph_test PRIVATE parallax_render_testing)
