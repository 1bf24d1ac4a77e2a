file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(parallax_hmd STATIC ${SOURCES})
target_link_libraries(parallax_hmd PUBLIC parallax_base nlohmann_json::nlohmann_json)
