#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Ambient obscurance (render/passes/ao_pass.hpp): ao.glsl without colour bleeding.
#include "ao.glsl"
