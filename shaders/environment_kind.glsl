// The scene's environment kind (0 background colour, 1 constant, 2 map, 3 analytic sky:
// render/scene/scene.hpp Environment::Kind) and the map's layout (0 lat-long, 1 cube), or
// kEnvironmentFromTable: frame.background.w and frame.environment.y. Every forward
// pipeline, the sky's and the materials', knows both (render/passes/forward_pass.cpp
// specialization): lavapipe runs every side of a uniform branch, so read from the table a
// sky pixel paid the lat-long's atan and asin, the cube's divides, the map's fetch and the
// analytic sky's powers, and a shaded pixel without an environment still paid image-based
// lighting's three fetches and its split sum before the result was dropped.
#ifndef ENVIRONMENT_KIND_GLSL
#define ENVIRONMENT_KIND_GLSL
const uint kEnvironmentFromTable = 0xFFFFFFFFu;
layout(constant_id = 16) const uint ENVIRONMENT_KIND = kEnvironmentFromTable;
layout(constant_id = 17) const uint ENVIRONMENT_LAYOUT = kEnvironmentFromTable;

uint environment_kind() {
    return ENVIRONMENT_KIND == kEnvironmentFromTable ? uint(frame.background.w + 0.5) : ENVIRONMENT_KIND;
}
#endif
