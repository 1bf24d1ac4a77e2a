# CPU-only asset tests: headset profiles, images, glTF, scene files, the default scene.
parallax_add_test(test_hmd_profile test_hmd_profile.cpp)
target_link_libraries(test_hmd_profile PRIVATE parallax_hmd)

parallax_add_test(test_image_io test_image_io.cpp)
target_link_libraries(test_image_io PRIVATE parallax_image OpenEXR::OpenEXR)  # writes envmap test files

parallax_add_test(test_gltf_loader test_gltf_loader.cpp)
target_link_libraries(test_gltf_loader PRIVATE parallax_scene)

parallax_add_test(test_scene_file test_scene_file.cpp)
target_link_libraries(test_scene_file PRIVATE parallax_scene)

parallax_add_test(test_default_scene test_default_scene.cpp)
target_link_libraries(test_default_scene PRIVATE parallax_scene)

parallax_add_test(test_fuzz_regressions test_fuzz_regressions.cpp)
target_link_libraries(test_fuzz_regressions PRIVATE parallax_scene parallax_image parallax_hmd)
