file(GLOB SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(parallax_image STATIC ${SOURCES})
target_link_libraries(parallax_image PUBLIC parallax_base glm::glm PRIVATE OpenEXR::OpenEXR PkgConfig::STB)
