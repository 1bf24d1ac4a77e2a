#pragma once
// One glTF mesh primitive -> triangles appended to the scene's shared vertex/index pool.
#include <string>

#include <tiny_gltf.h>

#include "render/scene/scene.hpp"

namespace parallax {

// Returns the new Scene::primitives index, or -1 for primitives that draw no triangles
// (points, lines, no POSITION). Throws InputError for bad indices or counts.
int append_gltf_primitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive, Scene& scene,
                          const std::string& source, const std::string& pointer);

}  // namespace parallax
