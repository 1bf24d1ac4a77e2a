# Compiles GLSL to SPIR-V with glslangValidator at build time and embeds the words in
# a generated header (shaders/<name>_<stage>.spv.h, array `<name>_<stage>_spv`), so
# the binary carries its shaders and runs from any folder.
function(parallax_add_shaders target)
  set(headers)
  # Every shader depends on every shared include: glslang has no depfile output here.
  file(GLOB includes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
  foreach(src ${ARGN})
    get_filename_component(name ${src} NAME)
    string(REPLACE "." "_" var ${name})
    set(out ${CMAKE_BINARY_DIR}/generated/shaders/${name}.spv.h)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.3 --vn ${var}_spv
              -I${CMAKE_SOURCE_DIR}/shaders -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src} ${includes}
      COMMENT "glslang ${src}")
    list(APPEND headers ${out})
  endforeach()
  add_custom_target(${target} DEPENDS ${headers})
endfunction()
