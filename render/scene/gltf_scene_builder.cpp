#include "render/scene/gltf_scene_builder.hpp"

#include <map>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "render/scene/gltf_mesh.hpp"
#include "base/input_error.hpp"

namespace parallax {
namespace {

WrapMode wrap_mode(int gl) {
    switch (gl) {
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return WrapMode::ClampToEdge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return WrapMode::MirroredRepeat;
        default: return WrapMode::Repeat;
    }
}

FilterMode filter_mode(int gl) {
    // Mipmapped minification filters keep their base (texel) filter; the renderer decides mipmapping.
    switch (gl) {
        case TINYGLTF_TEXTURE_FILTER_NEAREST:
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: return FilterMode::Nearest;
        default: return FilterMode::Linear;
    }
}

glm::vec3 vec3_or(const std::vector<double>& v, glm::vec3 fallback) {
    return v.size() == 3 ? glm::vec3(float(v[0]), float(v[1]), float(v[2])) : fallback;
}

glm::mat4 local_matrix(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = float(node.matrix[size_t(i)]);  // both column-major
        return m;
    }
    const glm::vec3 t = vec3_or(node.translation, glm::vec3(0));
    const glm::vec3 s = vec3_or(node.scale, glm::vec3(1));
    glm::quat r(1, 0, 0, 0);
    if (node.rotation.size() == 4) {
        // glTF stores x, y, z, w; glm's constructor takes w first.
        r = glm::normalize(glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2])));
    }
    return glm::translate(glm::mat4(1), t) * glm::mat4_cast(r) * glm::scale(glm::mat4(1), s);
}

class Builder {
public:
    Builder(tinygltf::Model& model, const nlohmann::json& root, std::string source)
        : model_(model), root_(root), source_(std::move(source)) {}

    Scene run() {
        scene_.name = source_;
        for (auto& image : model_.images) {
            // Decoded to RGBA8 by the loader's image callback.
            scene_.images.push_back({uint32_t(image.width), uint32_t(image.height), std::move(image.image)});
        }
        for (const auto& m : model_.materials) scene_.materials.push_back(material(m));
        for (size_t i = 0; i < model_.meshes.size(); ++i) {
            std::vector<int> prims;
            for (size_t j = 0; j < model_.meshes[i].primitives.size(); ++j) {
                const std::string pointer = "/meshes/" + std::to_string(i) + "/primitives/" + std::to_string(j);
                const int p = append_gltf_primitive(model_, model_.meshes[i].primitives[j], scene_, source_, pointer);
                if (p >= 0) prims.push_back(p);
            }
            mesh_primitives_.push_back(std::move(prims));
        }
        for (int root : scene_roots()) visit(root, glm::mat4(1));
        return std::move(scene_);
    }

private:
    std::vector<int> scene_roots() const {
        if (!model_.scenes.empty()) {
            const size_t s = model_.defaultScene >= 0 ? size_t(model_.defaultScene) : 0;
            return model_.scenes[s].nodes;
        }
        // No scenes: the glTF spec leaves rendering to the application; draw every root node.
        std::vector<bool> is_child(model_.nodes.size(), false);
        for (const auto& n : model_.nodes) for (int c : n.children) is_child[size_t(c)] = true;
        std::vector<int> roots;
        for (size_t i = 0; i < model_.nodes.size(); ++i) if (!is_child[i]) roots.push_back(int(i));
        return roots;
    }

    // The hierarchy is a forest (checked before parsing), so recursion depth is bounded by
    // the node count and nothing is visited twice.
    void visit(int index, const glm::mat4& parent) {
        const tinygltf::Node& node = model_.nodes[size_t(index)];
        const glm::mat4 world = parent * local_matrix(node);
        if (node.mesh >= 0) {
            for (int p : mesh_primitives_[size_t(node.mesh)]) scene_.instances.push_back({p, world});
        }
        add_node_light(index, world);
        for (int child : node.children) visit(child, world);
    }

    void add_node_light(int index, const glm::mat4& world) {
        const auto& node = root_["nodes"][size_t(index)];
        if (!node.contains("extensions") || !node["extensions"].contains("KHR_lights_punctual")) return;
        const tinygltf::Light& l = model_.lights.at(node["extensions"]["KHR_lights_punctual"]["light"].get<size_t>());
        Light light;
        light.type = l.type == "directional" ? Light::Type::Directional : l.type == "point" ? Light::Type::Point : Light::Type::Spot;
        light.position = glm::vec3(world[3]);
        const glm::vec3 dir = glm::mat3(world) * glm::vec3(0, 0, -1);  // lights shine along their node's -Z
        light.direction = glm::length(dir) > 0 ? glm::normalize(dir) : glm::vec3(0, 0, -1);
        light.color = vec3_or(l.color, glm::vec3(1));
        light.intensity = float(l.intensity);
        light.range = float(l.range);
        light.inner_cone = float(l.spot.innerConeAngle);
        light.outer_cone = float(l.spot.outerConeAngle);
        scene_.lights.push_back(light);
    }

    // A glTF texture used both as colour (sRGB) and as data (linear) becomes two textures.
    int texture(int gltf_texture, bool srgb) {
        if (gltf_texture < 0) return -1;
        const auto key = std::make_pair(gltf_texture, srgb);
        if (const auto it = textures_.find(key); it != textures_.end()) return it->second;
        const tinygltf::Texture& t = model_.textures[size_t(gltf_texture)];
        if (t.source < 0) return textures_[key] = -1;
        Texture tex;
        tex.image = t.source;
        tex.srgb = srgb;
        if (t.sampler >= 0) {
            const tinygltf::Sampler& s = model_.samplers[size_t(t.sampler)];
            tex.wrap_s = wrap_mode(s.wrapS);
            tex.wrap_t = wrap_mode(s.wrapT);
            tex.mag_filter = filter_mode(s.magFilter);
            tex.min_filter = filter_mode(s.minFilter);
        }
        scene_.textures.push_back(tex);
        return textures_[key] = int(scene_.textures.size() - 1);
    }

    Material material(const tinygltf::Material& m) {
        Material out;
        out.name = m.name;
        const auto& pbr = m.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() == 4) {
            out.base_color_factor = glm::vec4(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                                              float(pbr.baseColorFactor[2]), float(pbr.baseColorFactor[3]));
        }
        out.metallic_factor = float(pbr.metallicFactor);
        out.roughness_factor = float(pbr.roughnessFactor);
        out.emissive_factor = vec3_or(m.emissiveFactor, glm::vec3(0));
        out.normal_scale = float(m.normalTexture.scale);
        out.occlusion_strength = float(m.occlusionTexture.strength);
        out.alpha_cutoff = float(m.alphaCutoff);
        out.alpha_mode = m.alphaMode == "MASK" ? AlphaMode::Mask : m.alphaMode == "BLEND" ? AlphaMode::Blend : AlphaMode::Opaque;
        out.double_sided = m.doubleSided;
        out.base_color_texture = texture(pbr.baseColorTexture.index, true);
        out.metallic_roughness_texture = texture(pbr.metallicRoughnessTexture.index, false);
        out.normal_texture = texture(m.normalTexture.index, false);
        out.occlusion_texture = texture(m.occlusionTexture.index, false);
        out.emissive_texture = texture(m.emissiveTexture.index, true);
        return out;
    }

    tinygltf::Model& model_;
    const nlohmann::json& root_;
    std::string source_;
    Scene scene_;
    std::vector<std::vector<int>> mesh_primitives_;
    std::map<std::pair<int, bool>, int> textures_;
};

}  // namespace

Scene build_scene_from_gltf(tinygltf::Model& model, const nlohmann::json& root, const std::string& source) {
    return Builder(model, root, source).run();
}

}  // namespace parallax
