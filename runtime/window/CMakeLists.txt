# `parallax view`'s display side: GLFW window, FIFO swapchain, the present display clock.
file(GLOB PARALLAX_WINDOW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(parallax_window STATIC ${PARALLAX_WINDOW_SOURCES})
target_link_libraries(parallax_window PUBLIC parallax_render parallax_frame glfw)
