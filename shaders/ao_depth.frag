#version 460
// Depth only (render/passes/ao_depth_pass.hpp): the pipeline needs a fragment stage.
void main() {}
