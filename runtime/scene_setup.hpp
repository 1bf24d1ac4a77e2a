#pragma once
// What the commands share between "a user named a scene/headset/pose" and "a renderer
// can draw it": the embedded defaults, pose parsing, and the framing of plain glTF models.
#include <optional>
#include <string>

#include "render/hmd/hmd_profile.hpp"
#include "render/scene/scene.hpp"
#include "tracking/pose.hpp"

namespace parallax {

// The head pose the embedded default scene is laid out for: eyes 1.6 m above the
// origin, looking down −Z.
Pose default_head_pose();

// "X,Y,Z,QX,QY,QZ,QW"; the quaternion is normalised (rejected if far from unit).
Pose parse_pose(const std::string& text);

// An empty path loads the embedded default scene.
Scene load_scene_or_default(const std::string& path);

// A glTF model with no lights gets a key light and a dim constant environment, so a
// bare model is visible; scene files and the default scene are left as they are.
void light_if_unlit(Scene& scene, const std::string& path);

// Without --pose: the default pose for the default scene, else a head placed on +Z of
// the scene's bounds looking at their centre from far enough to see all of it.
Pose initial_pose(const Scene& scene, const HmdProfile& hmd, const std::string& scene_path,
                  const std::optional<std::string>& pose_text);

}  // namespace parallax
