// `parallax scene export-default --out FILE.glb` writes the embedded scene as glTF (so it
// can be checked by glTF-Validator or opened elsewhere); `parallax scene info FILE`
// loads any scene source and prints what the renderer would get.
#include <cstdio>
#include <memory>
#include <string>

#include "render/scene/scene_loader.hpp"
#include "runtime/commands/command.hpp"

namespace parallax {
namespace {

void print_info(const Scene& s) {
    size_t triangles = 0;
    for (const Instance& i : s.instances) triangles += s.primitives[size_t(i.primitive)].index_count / 3;
    static const char* kEnv[] = {"none", "constant", "map", "analytic sky"};
    std::printf("name: %s\nvertices: %zu\nprimitives: %zu\ninstances: %zu\ntriangles: %zu\nmaterials: %zu\n"
                "textures: %zu\nimages: %zu\nlights: %zu\nenvironment: %s\n",
                s.name.c_str(), s.vertices.size(), s.primitives.size(), s.instances.size(), triangles,
                s.materials.size(), s.textures.size(), s.images.size(), s.lights.size(), kEnv[int(s.environment.kind)]);
}

}  // namespace

void register_scene_command(CLI::App& app, CommandResult& result) {
    CLI::App* scene = app.add_subcommand("scene", "Scenes: export the built-in scene, inspect a scene file");
    scene->require_subcommand(1);

    auto out = std::make_shared<std::string>();
    CLI::App* exp = scene->add_subcommand("export-default", "Write the embedded default scene as .glb or .gltf");
    exp->add_option("--out", *out, "Output file (.glb or .gltf)")->required();
    exp->callback([out, &result] {
        write_gltf(make_default_scene(), *out);
        std::printf("%s\n", out->c_str());
        result.exit_code = 0;
    });

    auto file = std::make_shared<std::string>();
    CLI::App* info = scene->add_subcommand("info", "Load a .gltf, .glb or scene .json and print a summary");
    info->add_option("file", *file, "Scene source")->required();
    info->callback([file, &result] {
        print_info(load_scene(*file));
        result.exit_code = 0;
    });
}

}  // namespace parallax
