# Asset side (CPU only): headset profiles, images, scenes.
add_subdirectory(hmd)
add_subdirectory(image)
add_subdirectory(scene)

# Vulkan side: device, render graph, passes, the stereo renderer.
file(GLOB PARALLAX_RENDER_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/vk/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/graph/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/passes/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/ibl/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(parallax_render STATIC ${PARALLAX_RENDER_SOURCES})
add_dependencies(parallax_render parallax_shaders)
target_include_directories(parallax_render PUBLIC ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(parallax_render PUBLIC parallax_scene parallax_hmd parallax_image Vulkan::Vulkan glm::glm)
