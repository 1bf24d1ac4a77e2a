# Compiles GLSL to SPIR-V with glslangValidator at build time and embeds the words in
# a generated header (shaders/<name>_<stage>.spv.h, array `<name>_<stage>_spv`), so
# the binary carries its shaders and runs from any folder.
function(parallax_add_shaders target)
  set(headers)
  # Every shader depends on every shared include: glslang has no depfile output here.
  file(GLOB includes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
  # glslang does not create the output folder, and exits 0 when it cannot write its
  # output (glslang 11), so a missing folder would only show later as a missing header.
  # Ninja creates an output's folder itself; for every other generator it is made here,
  # and each command checks that its header was written.
  set(out_dir ${CMAKE_BINARY_DIR}/generated/shaders)
  file(MAKE_DIRECTORY ${out_dir})
  foreach(src ${ARGN})
    get_filename_component(name ${src} NAME)
    string(REPLACE "." "_" var ${name})
    set(out ${out_dir}/${name}.spv.h)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}  # in case it was deleted since configure
      COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.3 --vn ${var}_spv
              -I${CMAKE_SOURCE_DIR}/shaders -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      COMMAND ${CMAKE_COMMAND} -E compare_files ${out} ${out}  # fails if glslang wrote nothing
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src} ${includes}
      COMMENT "glslang ${src}")
    list(APPEND headers ${out})
  endforeach()
  add_custom_target(${target} DEPENDS ${headers})
endfunction()
