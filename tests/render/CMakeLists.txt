# Real renders on the real device (lavapipe) with the Khronos validation layer on.
add_library(parallax_render_testing STATIC render_testing.cpp shadow_testing.cpp)
target_link_libraries(parallax_render_testing PUBLIC parallax_render GTest::gtest)

parallax_add_test(render_projection_test projection_test.cpp)
target_link_libraries(render_projection_test PRIVATE parallax_render_testing)

parallax_add_test(render_graph_test render_graph_test.cpp)
target_link_libraries(render_graph_test PRIVATE parallax_render_testing)

parallax_add_test(render_stereo_modes_test stereo_modes_test.cpp)
target_link_libraries(render_stereo_modes_test PRIVATE parallax_render_testing)

parallax_add_test(render_display_from_forward_test display_from_forward_test.cpp glare_testing.cpp)
target_link_libraries(render_display_from_forward_test PRIVATE parallax_render_testing)

# The golden cases, shared by the test (compares only) and the tool that rewrites the
# images (render_golden_update, run by scripts/update-goldens.sh; not a test).
add_library(parallax_golden_cases STATIC golden_cases.cpp)
target_link_libraries(parallax_golden_cases PUBLIC parallax_render parallax_commands)

parallax_add_test(render_golden_test golden_test.cpp)
target_link_libraries(render_golden_test PRIVATE parallax_render_testing parallax_golden_cases)

add_executable(render_golden_update golden_update.cpp)
target_link_libraries(render_golden_update PRIVATE parallax_render_testing parallax_golden_cases)

parallax_add_test(render_cli_test cli_test.cpp)
target_link_libraries(render_cli_test PRIVATE nlohmann_json::nlohmann_json OpenEXR::OpenEXR)  # writes a bad cube map
add_dependencies(render_cli_test parallax)

parallax_add_test(render_depth_range_test depth_range_test.cpp)
target_link_libraries(render_depth_range_test PRIVATE parallax_render_testing)

parallax_add_test(render_ibl_test ibl_test.cpp)
target_link_libraries(render_ibl_test PRIVATE parallax_render_testing)

parallax_add_test(render_shadow_cascades_test shadow_cascades_test.cpp)
target_link_libraries(render_shadow_cascades_test PRIVATE parallax_render_testing)

parallax_add_test(render_shadow_test shadow_test.cpp)
target_link_libraries(render_shadow_test PRIVATE parallax_render_testing)

parallax_add_test(render_shading_models_test shading_models_test.cpp)
target_link_libraries(render_shading_models_test PRIVATE parallax_render_testing)

parallax_add_test(render_spot_shadow_fit_test spot_shadow_fit_test.cpp)
target_link_libraries(render_spot_shadow_fit_test PRIVATE parallax_render_testing)

parallax_add_test(render_spot_shadow_test spot_shadow_test.cpp)
target_link_libraries(render_spot_shadow_test PRIVATE parallax_render_testing)

parallax_add_test(render_punctual_light_test punctual_light_test.cpp)
target_link_libraries(render_punctual_light_test PRIVATE parallax_render_testing)

parallax_add_test(render_ibl_cube_layout_test ibl_cube_layout_test.cpp)
# OpenEXR's own CubeMap functions are the reference the cube lookup is checked against.
target_link_libraries(render_ibl_cube_layout_test PRIVATE parallax_render_testing OpenEXR::OpenEXR)

parallax_add_test(render_texture_mip_test texture_mip_test.cpp)
target_link_libraries(render_texture_mip_test PRIVATE parallax_render_testing)

parallax_add_test(render_ibl_reference_test ibl_reference_test.cpp)
target_link_libraries(render_ibl_reference_test PRIVATE parallax_render_testing)
parallax_add_test(render_lens_mesh_test lens_mesh_test.cpp)
target_link_libraries(render_lens_mesh_test PRIVATE parallax_render_testing)
parallax_add_test(render_foveation_test foveation_test.cpp)
target_link_libraries(render_foveation_test PRIVATE parallax_render_testing parallax_commands)
parallax_add_test(render_foveation_effects_test foveation_effects_test.cpp)
target_link_libraries(render_foveation_effects_test PRIVATE parallax_render_testing)
parallax_add_test(render_foveation_antialiasing_test foveation_antialiasing_test.cpp glare_testing.cpp)
target_link_libraries(render_foveation_antialiasing_test PRIVATE parallax_render_testing)
# Test-only kernels (the graph's compute passes and history images), not in the binary.
file(GLOB PARALLAX_TEST_SHADERS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} shaders/*.comp shaders/*.frag)
parallax_add_shaders(parallax_test_shaders ${PARALLAX_TEST_SHADERS})
add_dependencies(render_graph_test parallax_test_shaders)

parallax_add_test(render_tonemap_test tonemap_test.cpp)
target_link_libraries(render_tonemap_test PRIVATE parallax_render_testing)
add_dependencies(render_tonemap_test parallax_test_shaders)

parallax_add_test(render_adaptation_test adaptation_test.cpp)
target_link_libraries(render_adaptation_test PRIVATE parallax_render_testing)

parallax_add_test(render_roofline_test roofline_test.cpp)
target_link_libraries(render_roofline_test PRIVATE parallax_render_testing nlohmann_json::nlohmann_json)
add_dependencies(render_roofline_test parallax)

# Bloom and lens flare (section 4.2): the real passes against CPU references.
parallax_add_test(render_bloom_test bloom_test.cpp flare_test.cpp glare_testing.cpp)
target_link_libraries(render_bloom_test PRIVATE parallax_render_testing)
add_dependencies(render_bloom_test parallax_test_shaders)  # hdr_source_pass.hpp includes a test shader
parallax_add_test(render_bloom_tradeoff_test bloom_tradeoff_test.cpp)
target_link_libraries(render_bloom_tradeoff_test PRIVATE parallax_render_testing parallax_commands)

# Depth of field and motion blur (sections 4.3, 4.4): the real passes against CPU references.
parallax_add_test(render_camera_effects_test dof_test.cpp motion_blur_test.cpp glare_testing.cpp)
target_link_libraries(render_camera_effects_test PRIVATE parallax_render_testing)
parallax_add_test(render_camera_effects_tradeoff_test camera_effects_tradeoff_test.cpp glare_testing.cpp)
target_link_libraries(render_camera_effects_tradeoff_test PRIVATE parallax_render_testing parallax_commands)

# Anti-aliasing: MSAA coverage and depth resolve, alpha to coverage (docs/rendering.md).
parallax_add_test(render_antialiasing_test antialiasing_test.cpp)
target_link_libraries(render_antialiasing_test PRIVATE parallax_render_testing)

# The governor's effect-sample knobs: each level as a scene asking for its count.
parallax_add_test(render_effect_knobs_test effect_knobs_test.cpp)
target_link_libraries(render_effect_knobs_test PRIVATE parallax_render_testing)
parallax_add_test(render_shadow_knob_test shadow_knob_test.cpp)
target_link_libraries(render_shadow_knob_test PRIVATE parallax_render_testing)
parallax_add_test(render_ibl_knob_test ibl_knob_test.cpp)
target_link_libraries(render_ibl_knob_test PRIVATE parallax_render_testing)

# Light shafts and the interleaved block sum (docs/rendering.md, "Light shafts").
parallax_add_test(render_shafts_test shafts_test.cpp glare_testing.cpp)
target_link_libraries(render_shafts_test PRIVATE parallax_render_testing)

# Ambient obscurance and its indirect light (docs/rendering.md, "Ambient obscurance").
parallax_add_test(render_ao_test ao_test.cpp glare_testing.cpp)
target_link_libraries(render_ao_test PRIVATE parallax_render_testing)
