# The floor every other library stands on: the input-error type, atomic file output, file
# reading, paths contained in a folder, strict JSON field access, FNV-1a. Header-only; it depends
# on nothing of Parallax, and render/, tracking/ and runtime/ all depend on it.
add_library(parallax_base INTERFACE)
target_link_libraries(parallax_base INTERFACE nlohmann_json::nlohmann_json)
