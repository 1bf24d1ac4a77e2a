# libFuzzer targets, one per parser of user input (docs/testing.md). Built only with
# -DPARALLAX_FUZZ=ON (clang); scripts/fuzz.sh runs them with their seed corpora.
add_custom_target(parallax_fuzzers)

function(parallax_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_definitions(${name} PRIVATE PARALLAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
  add_dependencies(parallax_fuzzers ${name})
endfunction()

parallax_add_fuzzer(fuzz_gltf parallax_scene)
parallax_add_fuzzer(fuzz_scene_file parallax_scene)
parallax_add_fuzzer(fuzz_hmd_profile parallax_hmd)
parallax_add_fuzzer(fuzz_trace parallax_tracking)
parallax_add_fuzzer(fuzz_hdr_image parallax_image)
parallax_add_fuzzer(fuzz_texture parallax_image)
parallax_add_fuzzer(fuzz_rift_report parallax_tracking)
