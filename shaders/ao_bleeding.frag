#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Ambient obscurance with colour bleeding (render/passes/ao_pass.hpp, the scene's indirect
// "bleeding"): ao.glsl, which then also gathers the occluders' previous-frame colour.
#define AO_BLEEDING 1
#include "ao.glsl"
