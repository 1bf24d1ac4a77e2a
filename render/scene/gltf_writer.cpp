// Scene -> glTF 2.0 through tinygltf's writer: one buffer, one mesh per primitive, one
// node per instance (its world matrix), materials with factors and textures, lights as
// KHR_lights_punctual. Written so that glTF-Validator reports no errors.
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cstring>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include "base/atomic_file.hpp"
#include "render/scene/scene_loader.hpp"

namespace parallax {
namespace {

class GltfWriter {
public:
    explicit GltfWriter(const Scene& scene) : scene_(scene) {}

    tinygltf::Model build() {
        model_.asset.version = "2.0";
        model_.asset.generator = "parallax";
        model_.buffers.emplace_back();
        for (const Material& m : scene_.materials) model_.materials.push_back(material(m));
        for (const TextureImage& img : scene_.images) image(img);
        for (const Texture& t : scene_.textures) texture(t);
        for (const Primitive& p : scene_.primitives) mesh(p);
        tinygltf::Scene s;
        for (const Instance& inst : scene_.instances) {
            tinygltf::Node node;
            node.mesh = mesh_of_primitive_[size_t(inst.primitive)];
            if (node.mesh < 0) continue;
            if (inst.world != glm::mat4(1)) {
                for (int i = 0; i < 16; ++i) node.matrix.push_back(double(inst.world[i / 4][i % 4]));
            }
            s.nodes.push_back(add_node(std::move(node)));
        }
        for (const Light& l : scene_.lights) s.nodes.push_back(light(l));
        if (!scene_.lights.empty()) model_.extensionsUsed.push_back("KHR_lights_punctual");
        model_.scenes.push_back(s);
        model_.defaultScene = 0;
        model_.buffers[0].data = std::move(bytes_);
        return std::move(model_);
    }

private:
    int add_node(tinygltf::Node node) {
        model_.nodes.push_back(std::move(node));
        return int(model_.nodes.size() - 1);
    }

    // Appends raw bytes as a new buffer view (4-byte aligned, as float accessors need).
    int view(const void* data, size_t size, int target) {
        while (bytes_.size() % 4) bytes_.push_back(0);
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = bytes_.size();
        v.byteLength = size;
        v.target = target;
        const auto* p = static_cast<const uint8_t*>(data);
        bytes_.insert(bytes_.end(), p, p + size);
        model_.bufferViews.push_back(v);
        return int(model_.bufferViews.size() - 1);
    }

    template <typename T>
    int accessor(const std::vector<T>& data, int type, int component, int target, bool bounds) {
        tinygltf::Accessor a;
        a.bufferView = view(data.data(), data.size() * sizeof(T), target);
        a.componentType = component;
        a.type = type;
        const size_t n = size_t(tinygltf::GetNumComponentsInType(uint32_t(type)));
        a.count = data.size() * sizeof(T) / (n * size_t(tinygltf::GetComponentSizeInBytes(uint32_t(component))));
        if (bounds) {
            // glTF requires min/max on POSITION; values must equal the data exactly.
            const auto* f = reinterpret_cast<const float*>(data.data());
            a.minValues.assign(n, 1e38);
            a.maxValues.assign(n, -1e38);
            for (size_t i = 0; i < a.count * n; ++i) {
                a.minValues[i % n] = std::min(a.minValues[i % n], double(f[i]));
                a.maxValues[i % n] = std::max(a.maxValues[i % n], double(f[i]));
            }
        }
        model_.accessors.push_back(a);
        return int(model_.accessors.size() - 1);
    }

    void mesh(const Primitive& p) {
        if (p.index_count == 0) {
            mesh_of_primitive_.push_back(-1);
            return;
        }
        const uint32_t* idx = scene_.indices.data() + p.first_index;
        const uint32_t used = *std::max_element(idx, idx + p.index_count) + 1;
        std::vector<glm::vec3> pos(used), nrm(used);
        std::vector<glm::vec4> tan(used);
        std::vector<glm::vec2> uv(used);
        for (uint32_t i = 0; i < used; ++i) {
            const Vertex& v = scene_.vertices[size_t(p.vertex_offset) + i];
            pos[i] = v.position;
            nrm[i] = glm::normalize(v.normal);
            tan[i] = glm::vec4(glm::normalize(glm::vec3(v.tangent)), v.tangent.w < 0 ? -1.0f : 1.0f);
            uv[i] = v.uv;
        }
        tinygltf::Primitive prim;
        prim.mode = TINYGLTF_MODE_TRIANGLES;
        prim.material = p.material;
        prim.attributes["POSITION"] = accessor(pos, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER, true);
        prim.attributes["NORMAL"] = accessor(nrm, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER, false);
        prim.attributes["TANGENT"] = accessor(tan, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER, false);
        prim.attributes["TEXCOORD_0"] = accessor(uv, TINYGLTF_TYPE_VEC2, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER, false);
        const std::vector<uint32_t> indices(idx, idx + p.index_count);
        prim.indices = accessor(indices, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false);
        tinygltf::Mesh m;
        m.primitives.push_back(prim);
        model_.meshes.push_back(m);
        mesh_of_primitive_.push_back(int(model_.meshes.size() - 1));
    }

    static tinygltf::TextureInfo info(int texture) {
        tinygltf::TextureInfo t;
        t.index = texture;
        return t;
    }

    tinygltf::Material material(const Material& m) {
        tinygltf::Material out;
        out.name = m.name;
        auto& pbr = out.pbrMetallicRoughness;
        pbr.baseColorFactor = {m.base_color_factor.r, m.base_color_factor.g, m.base_color_factor.b, m.base_color_factor.a};
        pbr.metallicFactor = m.metallic_factor;
        pbr.roughnessFactor = m.roughness_factor;
        pbr.baseColorTexture = info(m.base_color_texture);
        pbr.metallicRoughnessTexture = info(m.metallic_roughness_texture);
        out.normalTexture.index = m.normal_texture;
        out.normalTexture.scale = m.normal_scale;
        out.occlusionTexture.index = m.occlusion_texture;
        out.occlusionTexture.strength = m.occlusion_strength;
        out.emissiveTexture = info(m.emissive_texture);
        out.emissiveFactor = {m.emissive_factor.r, m.emissive_factor.g, m.emissive_factor.b};
        out.alphaMode = m.alpha_mode == AlphaMode::Mask ? "MASK" : m.alpha_mode == AlphaMode::Blend ? "BLEND" : "OPAQUE";
        out.alphaCutoff = m.alpha_cutoff;
        out.doubleSided = m.double_sided;
        return out;
    }

    void image(const TextureImage& img) {
        tinygltf::Image out;
        out.width = int(img.width);
        out.height = int(img.height);
        out.component = 4;
        out.bits = 8;
        out.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
        out.image = img.rgba8;
        out.mimeType = "image/png";
        model_.images.push_back(out);
    }

    void texture(const Texture& t) {
        static constexpr int kWrap[] = {TINYGLTF_TEXTURE_WRAP_REPEAT, TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE,
                                        TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT};
        tinygltf::Sampler s;
        s.wrapS = kWrap[int(t.wrap_s)];
        s.wrapT = kWrap[int(t.wrap_t)];
        s.magFilter = t.mag_filter == FilterMode::Nearest ? TINYGLTF_TEXTURE_FILTER_NEAREST : TINYGLTF_TEXTURE_FILTER_LINEAR;
        s.minFilter = t.min_filter == FilterMode::Nearest ? TINYGLTF_TEXTURE_FILTER_NEAREST : TINYGLTF_TEXTURE_FILTER_LINEAR;
        model_.samplers.push_back(s);
        tinygltf::Texture out;
        out.sampler = int(model_.samplers.size() - 1);
        out.source = t.image;
        model_.textures.push_back(out);
    }

    int light(const Light& l) {
        tinygltf::Light out;
        out.type = l.type == Light::Type::Directional ? "directional" : l.type == Light::Type::Point ? "point" : "spot";
        out.color = {l.color.r, l.color.g, l.color.b};
        out.intensity = l.intensity;
        out.range = l.range;
        if (l.type == Light::Type::Spot) {
            out.spot.innerConeAngle = l.inner_cone;
            out.spot.outerConeAngle = l.outer_cone;
        }
        model_.lights.push_back(out);
        tinygltf::Node node;
        if (l.type != Light::Type::Directional) node.translation = {l.position.x, l.position.y, l.position.z};
        if (l.type != Light::Type::Point) {
            // glTF lights shine along their node's -Z: rotate -Z onto the light's direction.
            const glm::quat q = glm::rotation(glm::vec3(0, 0, -1), glm::normalize(l.direction));
            node.rotation = {q.x, q.y, q.z, q.w};
        }
        tinygltf::Value::Object ext;
        ext["light"] = tinygltf::Value(int(model_.lights.size() - 1));
        node.extensions["KHR_lights_punctual"] = tinygltf::Value(ext);
        return add_node(std::move(node));
    }

    const Scene& scene_;
    tinygltf::Model model_;
    std::vector<unsigned char> bytes_;
    std::vector<int> mesh_of_primitive_;
};

}  // namespace

void write_gltf(const Scene& scene, const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext != ".glb" && ext != ".gltf") throw InputError(file.string() + ": expected a .glb or .gltf file name");
    tinygltf::Model model = GltfWriter(scene).build();
    write_atomically(file, [&](const std::filesystem::path& tmp) {
        tinygltf::TinyGLTF writer;
        return writer.WriteGltfSceneToFile(&model, tmp.string(), true, true, ext == ".gltf", ext == ".glb");
    });
}

}  // namespace parallax
