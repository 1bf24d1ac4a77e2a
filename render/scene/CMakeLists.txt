file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(parallax_scene STATIC ${SOURCES})
target_link_libraries(parallax_scene PUBLIC parallax_base parallax_image glm::glm nlohmann_json::nlohmann_json PRIVATE TinyGLTF::TinyGLTF PkgConfig::STB)
