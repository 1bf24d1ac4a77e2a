# Owned by the tracking work (issue 3). Library: parallax_tracking.
add_library(parallax_tracking INTERFACE)
target_link_libraries(parallax_tracking INTERFACE glm::glm)
