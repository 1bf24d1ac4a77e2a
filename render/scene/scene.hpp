#pragma once
// The scene as the renderer consumes it: plain data, already flattened (node hierarchy
// baked into instance matrices), one shared vertex/index pool, decoded textures.
// Loaders (gltf_loader, scene_file, default_scene) produce it; the renderer uploads it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <nlohmann/json.hpp>

#include "render/scene/antialiasing.hpp"
#include "render/scene/effects.hpp"
#include "render/scene/foveation.hpp"
#include "render/scene/medium.hpp"

namespace parallax {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // xyz tangent, w = bitangent sign
    glm::vec2 uv{0.0f};
};

enum class AlphaMode { Opaque, Mask, Blend };
enum class WrapMode { Repeat, ClampToEdge, MirroredRepeat };
enum class FilterMode { Linear, Nearest };

// Decoded 8-bit RGBA pixels, rows top to bottom. `srgb` says how the shader reads it
// (base colour and emissive are sRGB; metallic-roughness, normal, occlusion are linear).
struct TextureImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba8;
};

struct Texture {
    int image = -1;  // index into Scene::images
    bool srgb = false;
    WrapMode wrap_s = WrapMode::Repeat;
    WrapMode wrap_t = WrapMode::Repeat;
    FilterMode mag_filter = FilterMode::Linear;
    FilterMode min_filter = FilterMode::Linear;
};

// How a material reflects light (docs/rendering.md, "Shading models"). glTF gives
// MetallicRoughness; the others come from a scene file's material overrides.
enum class ShadingModel {
    MetallicRoughness,  // glTF: GGX specular + Lambert diffuse weighted by 1 − F
    Pbs,                // the digest's PBS: lerp(diffuse, specular, reflectivity)
    LambertPhong,       // classic: Lambert diffuse + normalised Phong lobe, summed
    Mirror,             // environment lookup along the reflected view direction
    Refraction,         // environment lookup along the refracted direction (+ Fresnel reflection)
};
// Where the lighting is evaluated: per pixel (Phong shading) or per vertex, interpolated
// (Gouraud: cheap, misses highlight shapes).
enum class ShadingRate { PerPixel, PerVertex };

// glTF metallic-roughness plus the override fields of the other models. Texture fields
// index Scene::textures, -1 = none.
struct Material {
    std::string name;
    glm::vec4 base_color_factor{1.0f};
    float metallic_factor = 1.0f;
    float roughness_factor = 1.0f;
    glm::vec3 emissive_factor{0.0f};
    float normal_scale = 1.0f;
    float occlusion_strength = 1.0f;
    float alpha_cutoff = 0.5f;
    AlphaMode alpha_mode = AlphaMode::Opaque;
    bool double_sided = false;
    int base_color_texture = -1;
    int metallic_roughness_texture = -1;
    int normal_texture = -1;
    int occlusion_texture = -1;
    int emissive_texture = -1;
    ShadingModel model = ShadingModel::MetallicRoughness;
    ShadingRate rate = ShadingRate::PerPixel;
    // Specular anti-aliasing (docs/rendering.md, "Anti-aliasing"): GGX roughness widened by
    // the screen-space variance of the normal, so that highlights do not sparkle; per
    // material, on unless the scene file's materials.NAME.specular_aa says false.
    bool specular_aa = true;
    glm::vec3 reflectivity{0.04f};  // Pbs: fraction reflected at the surface, per channel
    float smoothness = 0.5f;        // Pbs: 1 = mirror; roughness = 1 − smoothness
    glm::vec3 specular{0.04f};      // LambertPhong: specular colour k_s (diffuse k_d = base colour)
    float shininess = 32.0f;        // LambertPhong: Phong exponent
    float ior = 1.5f;               // Refraction: index of refraction of the object
    bool two_interfaces = false;    // Refraction: refract in and out of a closed object
};

// A contiguous run of triangles in the shared index pool with one material.
// Indices are relative to vertex_offset. Bounds are in the primitive's local space.
struct Primitive {
    uint32_t first_index = 0;
    uint32_t index_count = 0;
    int32_t vertex_offset = 0;
    int material = -1;  // -1 = the glTF default material
    glm::vec3 bounds_min{0.0f};
    glm::vec3 bounds_max{0.0f};
};

struct Instance {
    int primitive = 0;
    glm::mat4 world{1.0f};
};

struct LightShadow {
    bool enabled = false;
    int cascades = 1;
    int resolution = 2048;
    float strength = 1.0f;  // 1: the light is removed in shadow; below 1 it only darkens
    // Filtering and fitting (docs/rendering.md, "Shadows"); bias and offset in texels.
    int pcf_radius = 1;           // (2r + 1)² taps
    float depth_bias = 1.0f;
    float normal_offset = 1.5f;
    float split_lambda = 0.75f;   // practical splits: 0 uniform, 1 logarithmic
    float blend_band = 0.1f;      // fraction of a cascade blended into the next
    float distance = 40.0f;       // view depth beyond which nothing is shadowed (m)
};

struct Light {
    enum class Type { Directional, Point, Spot };
    Type type = Type::Directional;
    glm::vec3 position{0.0f};                 // world, point/spot
    glm::vec3 direction{0.0f, -1.0f, 0.0f};   // world, unit, the way the light travels
    glm::vec3 color{1.0f};
    float intensity = 1.0f;  // lux (directional), candela (point/spot), as KHR_lights_punctual
    float range = 0.0f;      // 0 = infinite
    float inner_cone = 0.0f;
    float outer_cone = 0.785398f;
    LightShadow shadow;
};

// How an environment map's pixels cover the sphere (OpenEXR's `envmap` attribute,
// docs/formats.md): one lat-long image, or six square cube faces stacked vertically.
enum class MapLayout { LatLong, Cube };

// Linear float RGBA, rows top to bottom. As a lat-long environment it is OpenEXR's lat-long
// map (docs/formats.md): longitude atan2(d.x, d.z) runs from +pi at column 0 to -pi at the
// last column (both edges look down -Z, the centre column looks down +Z, a quarter of
// the way across is +X); row 0 is the zenith (+Y), the last row the nadir. As a cube it is
// OpenEXR's cube map: faces +X -X +Y -Y +Z -Z top to bottom, each as ImfEnvmap.h draws it.
struct HdrImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> rgba;  // width*height*4, finite, >= 0 after sanitising
    MapLayout layout = MapLayout::LatLong;  // Cube: height == 6 * width
};

struct Environment {
    enum class Kind { None, Constant, Map, AnalyticSky };
    Kind kind = Kind::None;
    glm::vec3 constant{0.0f};
    float intensity = 1.0f;
    HdrImage map;                                       // Kind::Map
    std::string map_path;                               // for reports / cache keys
    glm::vec3 sun_direction{0.3f, 0.8f, 0.2f};          // Kind::AnalyticSky, toward the sun
    // A map in OpenEXR's cube layout (the shaders' frame.environment.y and the sky's
    // ENVIRONMENT_LAYOUT say the same).
    bool is_cube_map() const { return kind == Kind::Map && map.layout == MapLayout::Cube; }
};

struct Scene {
    std::string name;  // file name or "default"
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
    std::vector<Primitive> primitives;
    std::vector<Instance> instances;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<TextureImage> images;
    std::vector<Light> lights;
    Environment environment;
    glm::vec3 background{0.0f};
    Effects effects;  // post-processing the scene asks for (scene files only)
    std::optional<Medium> medium;  // scene files only; absent: no light shafts
    // Scene files only (absent: none, not even specular AA); --msaa replaces its sample count.
    Antialiasing antialiasing = kNoAntialiasing;
    // Scene files only (absent: every pixel at the eye resolution); --foveation off|fixed overrides.
    std::optional<Foveation> foveation;
};

}  // namespace parallax
