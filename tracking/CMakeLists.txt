# Head tracking (issue 3): HID IMU input, fusion, prediction, traces. See docs/tracking.md.
file(GLOB PARALLAX_TRACKING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(parallax_tracking STATIC ${PARALLAX_TRACKING_SOURCES})
find_package(Threads REQUIRED)
target_link_libraries(parallax_tracking
  PUBLIC parallax_base glm::glm nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::HIDAPI Threads::Threads)
