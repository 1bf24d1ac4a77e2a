#pragma once
// Accessor data out of a parsed glTF model, bounds-checked on every read (the JSON
// pre-check already proved the ranges; this is the second line of defence), with sparse
// substitution and normalisation applied.
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace parallax {

// Component values as stored (integers not normalised), count * components entries.
std::vector<double> read_accessor_raw(const tinygltf::Model& model, int accessor, const std::string& source);

// Floats as the shader sees them (normalised integers mapped to [0, 1] / [-1, 1]).
std::vector<float> read_accessor_floats(const tinygltf::Model& model, int accessor, const std::string& source);

// Every accessor's data against its declared min/max and its sparse indices, as
// glTF-Validator does: a file that lies about its bounds is rejected even if unused.
void check_accessor_data(const tinygltf::Model& model, const std::string& source);

}  // namespace parallax
