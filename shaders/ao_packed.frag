#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Ambient obscurance below full size (render/passes/ao_pass.hpp): ao.glsl without colour
// bleeding, writing packed (accessibility, representative view depth) texels.
#define AO_PACKED
#include "ao.glsl"
