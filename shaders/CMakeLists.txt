file(GLOB PARALLAX_SHADER_SOURCES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     *.vert *.frag *.comp)
parallax_add_shaders(parallax_shaders ${PARALLAX_SHADER_SOURCES})
