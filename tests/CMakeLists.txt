include(GoogleTest)
# Tests that need ../shared/data find it here; when it is absent they skip through
# GTEST_SKIP, which CTest reports as skipped (SKIP_REGULAR_EXPRESSION), never as passed.
set(PARALLAX_SHARED_DATA ${CMAKE_SOURCE_DIR}/../shared/data)
add_compile_definitions(PARALLAX_SHARED_DATA="${PARALLAX_SHARED_DATA}"
                        PARALLAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                        PARALLAX_BINARY="$<TARGET_FILE:parallax>")

# PARALLAX_CACHE_DIR keeps every test's IBL cache inside the build tree, never the user's
# ~/.cache; render fixtures (VulkanTest) and CLI runs (run_parallax) go further and give
# each test its own fresh, empty folder under it or the temp folder.
function(parallax_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
                                  ENVIRONMENT "PARALLAX_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache/${name}")
endfunction()

set(PARALLAX_TEST_DIRS tracking assets render runtime CACHE STRING "Test folders to build")
foreach(dir ${PARALLAX_TEST_DIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
