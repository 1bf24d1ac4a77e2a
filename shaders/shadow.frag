#version 460
// Depth only: the pipeline needs a fragment stage, the shadow map needs no colour.
void main() {}
