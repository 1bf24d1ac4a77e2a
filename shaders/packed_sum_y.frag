#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// The packed block sum's second axis, writing the estimate packed with its depth
// (packed_sum_y.glsl).
#include "packed_sum_y.glsl"
