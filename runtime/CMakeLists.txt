add_subdirectory(frame)
add_subdirectory(window)
# Command implementations: one file per subcommand (runtime/commands/*.cpp).
# Shared command helpers: runtime/*.cpp except main.cpp.
file(GLOB PARALLAX_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM PARALLAX_COMMAND_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(parallax_commands STATIC ${PARALLAX_COMMAND_SOURCES})
target_link_libraries(parallax_commands PUBLIC parallax_render parallax_tracking parallax_frame parallax_window CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(parallax main.cpp)
target_link_libraries(parallax PRIVATE parallax_commands)
