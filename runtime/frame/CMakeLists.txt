# Frame timing core (issue 4): display clock, pacer, budget governor, frame loop, reports.
# Pure logic on an injectable clock: no Vulkan, no window; the renderer plugs in through
# FrameWork (frame_work.hpp).
file(GLOB PARALLAX_FRAME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(parallax_frame STATIC ${PARALLAX_FRAME_SOURCES})
target_link_libraries(parallax_frame PUBLIC parallax_base nlohmann_json::nlohmann_json PRIVATE PkgConfig::STB)
