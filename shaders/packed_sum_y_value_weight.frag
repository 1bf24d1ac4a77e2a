#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// The packed block sum's second axis, writing (estimate, weight 1) for a full-size reader
// (packed_sum_y.glsl; ambient obscurance at full size, render/passes/block_sum_pass.hpp
// BlockSumTexels::PackedToValueWeight).
#define PACKED_SUM_TO_VALUE_WEIGHT
#include "packed_sum_y.glsl"
