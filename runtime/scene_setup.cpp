#include "runtime/scene_setup.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

#include "render/scene/scene_bounds.hpp"
#include "render/scene/scene_loader.hpp"
#include "render/stereo_views.hpp"
#include "base/input_error.hpp"

namespace parallax {

Pose default_head_pose() {
    Pose pose;
    pose.position = glm::dvec3(0.0, 1.6, 0.0);
    return pose;
}

Pose parse_pose(const std::string& text) {
    std::vector<double> values;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ',')) {
        size_t used = 0;
        double v = 0.0;
        try {
            v = std::stod(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != item.size() || !std::isfinite(v))
            throw InputError("--pose: not a finite number: '" + item + "'");
        values.push_back(v);
    }
    if (values.size() != 7) throw InputError("--pose: expected X,Y,Z,QX,QY,QZ,QW (7 numbers), got " +
                                             std::to_string(values.size()));
    glm::dquat q(values[6], values[3], values[4], values[5]);
    double norm = glm::length(q);
    if (std::abs(norm - 1.0) > 1e-3) throw InputError("--pose: quaternion is not unit length (|q| = " +
                                                      std::to_string(norm) + ")");
    Pose pose;
    pose.position = glm::dvec3(values[0], values[1], values[2]);
    pose.orientation = q / norm;
    return pose;
}

Scene load_scene_or_default(const std::string& path) {
    if (path.empty()) return make_default_scene();
    return load_scene(path);
}

void light_if_unlit(Scene& scene, const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    if (path.empty() || ext == ".json" || !scene.lights.empty()) return;
    Light key;
    key.type = Light::Type::Directional;
    key.direction = glm::normalize(glm::vec3(-0.4f, -1.0f, -0.6f));
    key.intensity = 2.5f;
    scene.lights.push_back(key);
    if (scene.environment.kind == Environment::Kind::None) {
        scene.environment.kind = Environment::Kind::Constant;
        scene.environment.constant = glm::vec3(0.25f);
    }
}

Pose initial_pose(const Scene& scene, const HmdProfile& hmd, const std::string& scene_path,
                  const std::optional<std::string>& pose_text) {
    if (pose_text) return parse_pose(*pose_text);
    glm::vec3 lo, hi;
    if (scene_path.empty() || !scene_bounds(scene, lo, hi)) return default_head_pose();
    const glm::vec3 centre = 0.5f * (lo + hi);
    const float radius = std::max(0.5f * glm::length(hi - lo), 0.01f);
    float half_angle = 10.0f;
    for (const EyeFov& f : hmd.fov)
        half_angle = std::min({half_angle, -f.angle_left, f.angle_right, f.angle_up, -f.angle_down});
    Pose pose;
    // Never closer than a few near planes, or a millimetre-sized model vanishes behind it.
    const double distance = std::max(1.15 * radius / std::sin(half_angle), 3.0 * kNearPlane + radius);
    pose.position = glm::dvec3(centre) + glm::dvec3(0.0, 0.0, distance);
    return pose;
}

}  // namespace parallax
