cmake_minimum_required(VERSION 3.25)
project(parallax VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(PARALLAX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PARALLAX_TESTS "Build the test suite" ON)
option(PARALLAX_BENCHMARKS "Build Google Benchmark targets" ON)
# libFuzzer targets for every parser of user files (tests/fuzz, docs/testing.md). Clang only;
# instruments everything with ASan + UBSan. scripts/build.sh fuzz configures it.
option(PARALLAX_FUZZ "Build the libFuzzer targets in tests/fuzz (clang, ASan + UBSan)" OFF)

add_compile_options(-Wall -Wextra)
add_compile_definitions(GLM_FORCE_RADIANS GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_ENABLE_EXPERIMENTAL)
if(PARALLAX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PARALLAX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PARALLAX_FUZZ needs clang (libFuzzer); configure with CXX=clang++ CC=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Vulkan REQUIRED)
find_package(glfw3 REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(OpenEXR REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

include(cmake/Shaders.cmake)

# Everything includes from the repository root: "render/...", "tracking/...".
include_directories(${CMAKE_SOURCE_DIR})

add_subdirectory(base)
add_subdirectory(tracking)
add_subdirectory(shaders)
add_subdirectory(render)
add_subdirectory(runtime)

if(PARALLAX_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(PARALLAX_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
