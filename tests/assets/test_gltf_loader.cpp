// glTF loading: every file of glTF-Validator's malformed set is accepted exactly when the
// validator reports no errors (and a TYPE_MISMATCH is rejected at the validator's JSON
// pointer); minimal documents with one mistyped property each are rejected at that
// property, as glTF-Validator does; the Khronos sample models load with sane contents.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "render/scene/gltf_json_check.hpp"
#include "render/scene/mesh_tangents.hpp"
#include "render/scene/scene_loader.hpp"
#include "base/input_error.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

const fs::path kGltf = fs::path(PARALLAX_SHARED_DATA) / "gltf";

#define REQUIRE_SHARED_DATA() \
    if (!fs::exists(PARALLAX_SHARED_DATA)) GTEST_SKIP() << "skipped: ../shared/data not found"

std::vector<fs::path> malformed_files() {
    std::vector<fs::path> files;
    const fs::path dir = kGltf / "malformed_validator";
    if (!fs::exists(dir)) return files;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        const auto ext = e.path().extension();
        if (ext == ".gltf" || ext == ".glb") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

class Malformed : public ::testing::TestWithParam<fs::path> {};

TEST_P(Malformed, RejectedExactlyWhenTheValidatorFindsErrors) {
    const fs::path file = GetParam();
    std::ifstream report(file.string() + ".report.json");
    ASSERT_TRUE(report) << "no report for " << file;
    const nlohmann::json issues = nlohmann::json::parse(report)["issues"];
    const int errors = issues["numErrors"];
    // Where the validator finds a mistyped property, the rejection names one of the
    // pointers it reports as an error (not merely some other problem of the file).
    std::vector<std::string> type_mismatches, error_pointers;
    for (const auto& m : issues["messages"]) {
        if (m["severity"] != 0) continue;
        error_pointers.push_back(m.value("pointer", ""));
        if (m["code"] == "TYPE_MISMATCH" || m["code"] == "ARRAY_TYPE_MISMATCH") type_mismatches.push_back(m["pointer"]);
    }
    try {
        load_gltf(file);
        EXPECT_EQ(errors, 0) << file << " loaded, but the validator reports errors";
    } catch (const InputError& e) {
        EXPECT_GT(errors, 0) << file << " rejected: " << e.what();
        const std::string message = e.what();
        EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        if (!type_mismatches.empty()) {
            const std::string rest = message.substr(file.string().size() + 2);
            const std::string pointer = rest.substr(0, rest.find(": "));
            EXPECT_NE(std::find(error_pointers.begin(), error_pointers.end(), pointer), error_pointers.end())
                << message << " (validator: TYPE_MISMATCH at " << type_mismatches.front() << ")";
        }
    }
}

std::string test_name(const ::testing::TestParamInfo<fs::path>& info) {
    std::string name = info.param.parent_path().filename().string() + "_" + info.param.filename().string();
    for (char& c : name) if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Validator, Malformed, ::testing::ValuesIn(malformed_files()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Malformed);

// One mistyped property per document; the pointer is where glTF-Validator reports
// TYPE_MISMATCH (or ARRAY_TYPE_MISMATCH for an element) and nothing else as an error
// before it in our check order. ValidatorAgrees below re-checks each verdict.
struct MistypedProperty {
    const char* json;
    const char* pointer;
};
const MistypedProperty kMistyped[] = {
    {R"({"asset":{"version":"2.0","generator":5}})", "/asset/generator"},
    {R"({"asset":{"version":"2.0","copyright":[]}})", "/asset/copyright"},
    {R"({"asset":{"version":"2.0","minVersion":2}})", "/asset/minVersion"},
    {R"({"asset":{"version":"2.0","extensions":{"EXT_a":1}}})", "/asset/extensions/EXT_a"},
    {R"({"asset":{"version":"2.0"},"extensions":5})", "/extensions"},
    {R"({"asset":{"version":"2.0"},"extensionsUsed":"KHR_lights_punctual"})", "/extensionsUsed"},
    {R"({"asset":{"version":"2.0"},"extensionsUsed":[5]})", "/extensionsUsed/0"},
    {R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":4,"name":5}]})", "/buffers/0/name"},
    {R"({"asset":{"version":"2.0"},"nodes":[{"name":[1]}]})", "/nodes/0/name"},
    {R"({"asset":{"version":"2.0"},"scenes":[{"name":{}}]})", "/scenes/0/name"},
    {R"({"asset":{"version":"2.0"},"materials":[{"name":true}]})", "/materials/0/name"},
    {R"({"asset":{"version":"2.0"},"samplers":[{"name":1}]})", "/samplers/0/name"},
    {R"({"asset":{"version":"2.0"},"textures":[{"name":1}]})", "/textures/0/name"},
    {R"({"asset":{"version":"2.0"},"nodes":[{"extensions":{"EXT_a":"x"}}]})", "/nodes/0/extensions/EXT_a"},
    {R"({"asset":{"version":"2.0"},"materials":[{"extensions":[]}]})", "/materials/0/extensions"},
    {R"({"asset":{"version":"2.0"},"materials":[{"pbrMetallicRoughness":{"extensions":{"EXT_a":2}}}]})",
     "/materials/0/pbrMetallicRoughness/extensions/EXT_a"},
    {R"({"asset":{"version":"2.0"},"meshes":[{"primitives":[{"attributes":{"POSITION":0},"extensions":5}]}]})",
     "/meshes/0/primitives/0/extensions"},
    {R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_lights_punctual"],)"
     R"("extensions":{"KHR_lights_punctual":{"lights":[{"type":"point","name":1}]}}})",
     "/extensions/KHR_lights_punctual/lights/0/name"},
    {R"({"asset":{"version":"2.0"},"nodes":[{"weights":3}]})", "/nodes/0/weights"},
    {R"({"asset":{"version":"2.0"},"meshes":[{"weights":{},"primitives":[{"attributes":{"POSITION":0}}]}]})",
     "/meshes/0/weights"},
    {R"({"asset":{"version":"2.0"},"cameras":[{"type":5}]})", "/cameras/0/type"},
    {R"({"asset":{"version":"2.0"},"cameras":[{"type":"perspective","perspective":5}]})", "/cameras/0/perspective"},
    {R"({"asset":{"version":"2.0"},"cameras":[{"type":"perspective","perspective":{"yfov":"a","znear":0.1}}]})",
     "/cameras/0/perspective/yfov"},
    {R"({"asset":{"version":"2.0"},"cameras":[{"type":"orthographic","orthographic":{"xmag":1,"ymag":1,"zfar":2,"znear":"b"}}]})",
     "/cameras/0/orthographic/znear"},
    {R"({"asset":{"version":"2.0"},"nodes":[{}],"skins":[{"joints":"a"}]})", "/skins/0/joints"},
    {R"({"asset":{"version":"2.0"},"nodes":[{}],"skins":[{"joints":[0],"skeleton":"a"}]})", "/skins/0/skeleton"},
    {R"({"asset":{"version":"2.0"},"nodes":[{}],"skins":[{"joints":[0],"name":3}]})", "/skins/0/name"},
    {R"({"asset":{"version":"2.0"},"animations":[{"channels":5,"samplers":[]}]})", "/animations/0/channels"},
    {R"({"asset":{"version":"2.0"},"nodes":[{}],"animations":[{"channels":[{"sampler":0,"target":{"node":0,"path":5}}],)"
     R"("samplers":[{"input":0,"output":0}]}]})",
     "/animations/0/channels/0/target/path"},
};

TEST(GltfTypeChecks, EachMistypedPropertyIsRejectedAtItsPointer) {
    for (const MistypedProperty& c : kMistyped) {
        SCOPED_TRACE(c.json);
        try {
            check_gltf_json(nlohmann::json::parse(c.json), "case.gltf");
            ADD_FAILURE() << "accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("case.gltf: " + std::string(c.pointer) + ": ", 0), 0u) << e.what();
        }
    }
}

// The same documents with the property well typed (or absent) pass the JSON check, so
// the rejections above are about the types and nothing else in the documents.
TEST(GltfTypeChecks, WellTypedPropertiesAreAccepted) {
    const char* ok[] = {
        R"({"asset":{"version":"2.0","generator":"g","copyright":"c","minVersion":"2.0","extensions":{"EXT_a":{}}},)"
        R"("extensionsUsed":["EXT_a"],"extras":5,"nodes":[{"name":"n","weights":[0.5],"extras":"x","extensions":{"EXT_a":{}}}],)"
        R"("scenes":[{"name":"s","nodes":[0]}],"skins":[{"joints":[0],"skeleton":0,"name":"k"}],)"
        R"("cameras":[{"type":"perspective","perspective":{"yfov":1,"znear":0.1}},)"
        R"({"type":"orthographic","orthographic":{"xmag":1,"ymag":1,"zfar":2,"znear":0}}]})",
    };
    for (const char* json : ok) {
        SCOPED_TRACE(json);
        EXPECT_NO_THROW(check_gltf_json(nlohmann::json::parse(json), "case.gltf"));
    }
}

// glTF-Validator itself reports TYPE_MISMATCH (or ARRAY_TYPE_MISMATCH) at each case's
// pointer: the table above is its verdict, not ours.
TEST(GltfTypeChecks, ValidatorAgrees) {
    const fs::path tools = fs::path(PARALLAX_SOURCE_DIR) / "tools";
    if (!fs::exists(tools / "node_modules/gltf-validator"))
        GTEST_SKIP() << "skipped: glTF-Validator not installed (run: cd tools && npm install)";
    const fs::path file = fs::temp_directory_path() / "parallax_type_case.gltf";
    const fs::path report = fs::temp_directory_path() / "parallax_type_case.report.json";
    for (const MistypedProperty& c : kMistyped) {
        SCOPED_TRACE(c.json);
        std::ofstream(file) << c.json;
        const std::string cmd = "node '" + (tools / "validate-gltf.js").string() + "' '" + file.string() + "' > '" +
                                report.string() + "'";
        EXPECT_NE(std::system(cmd.c_str()), 0) << "the validator accepts it";
        std::ifstream in(report);
        const nlohmann::json verdict = nlohmann::json::parse(in);  // kept: the loop refers into it
        bool found = false;
        for (const auto& m : verdict["issues"]["messages"])
            found |= (m["code"] == "TYPE_MISMATCH" || m["code"] == "ARRAY_TYPE_MISMATCH") && m["pointer"] == c.pointer;
        EXPECT_TRUE(found) << "no TYPE_MISMATCH at " << c.pointer;
    }
    fs::remove(file);
    fs::remove(report);
}

TEST(GltfLoader, MalformedFolderPresent) {
    REQUIRE_SHARED_DATA();
    EXPECT_GE(malformed_files().size(), 40u);
}

void expect_sane(const Scene& s) {
    ASSERT_FALSE(s.primitives.empty());
    ASSERT_FALSE(s.instances.empty());
    for (const Primitive& p : s.primitives) {
        ASSERT_EQ(p.index_count % 3, 0u);
        ASSERT_LE(size_t(p.first_index) + p.index_count, s.indices.size());
        for (uint32_t i = 0; i < p.index_count; ++i) {
            ASSERT_LT(size_t(p.vertex_offset) + s.indices[p.first_index + i], s.vertices.size());
        }
        ASSERT_LT(p.material, int(s.materials.size()));
    }
    for (const Vertex& v : s.vertices) {
        ASSERT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-3f);
        ASSERT_NEAR(glm::length(v.normal), 1.0f, 2e-2f);
        ASSERT_NEAR(glm::dot(glm::normalize(v.normal), glm::vec3(v.tangent)), 0.0f, 2e-2f);
        ASSERT_EQ(std::abs(v.tangent.w), 1.0f);
    }
    for (const Texture& t : s.textures) {
        ASSERT_GE(t.image, 0);
        ASSERT_LT(t.image, int(s.images.size()));
        const TextureImage& img = s.images[size_t(t.image)];
        ASSERT_EQ(img.rgba8.size(), size_t(img.width) * img.height * 4);
    }
}

uint32_t triangles(const Scene& s) {
    uint32_t n = 0;
    for (const Instance& i : s.instances) n += s.primitives[size_t(i.primitive)].index_count / 3;
    return n;
}

TEST(GltfLoader, EveryKhronosModelLoads) {
    REQUIRE_SHARED_DATA();
    int models = 0;
    for (const auto& e : fs::recursive_directory_iterator(kGltf / "khronos")) {
        const auto ext = e.path().extension();
        if (ext != ".gltf" && ext != ".glb") continue;
        SCOPED_TRACE(e.path().string());
        expect_sane(load_gltf(e.path()));
        ++models;
    }
    EXPECT_GE(models, 11);
}

TEST(GltfLoader, BoxHasTwelveTriangles) {
    REQUIRE_SHARED_DATA();
    const Scene s = load_gltf(kGltf / "khronos/Box/glTF-Binary/Box.glb");
    EXPECT_EQ(triangles(s), 12u);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.name, "Box.glb");
}

TEST(GltfLoader, BoxTexturedSeparateFilesMatchBinary) {
    REQUIRE_SHARED_DATA();
    const Scene a = load_gltf(kGltf / "khronos/BoxTextured/glTF/BoxTextured.gltf");
    const Scene b = load_gltf(kGltf / "khronos/BoxTextured/glTF-Binary/BoxTextured.glb");
    EXPECT_EQ(triangles(a), 12u);
    ASSERT_EQ(a.images.size(), 1u);
    EXPECT_EQ(a.images[0].rgba8, b.images[0].rgba8);
    ASSERT_GE(a.materials[0].base_color_texture, 0);
    EXPECT_TRUE(a.textures[size_t(a.materials[0].base_color_texture)].srgb);
}

TEST(GltfLoader, AlphaModesAndSparse) {
    REQUIRE_SHARED_DATA();
    const Scene alpha = load_gltf(kGltf / "khronos/AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb");
    bool mask = false, blend = false;
    for (const Material& m : alpha.materials) {
        mask |= m.alpha_mode == AlphaMode::Mask;
        blend |= m.alpha_mode == AlphaMode::Blend;
    }
    EXPECT_TRUE(mask && blend);
    const Scene sparse = load_gltf(kGltf / "khronos/SimpleSparseAccessor/glTF/SimpleSparseAccessor.gltf");
    float max_y = -1e9f;
    for (const Vertex& v : sparse.vertices) max_y = std::max(max_y, v.position.y);
    EXPECT_GT(max_y, 4.0f - 1e-3f);  // the sparse substitution lifts some vertices to y = 4
}

// NormalTangentMirrorTest ships its own (MikkTSpace) tangents: regenerating them from
// positions, normals and UVs must give the same directions and handedness.
TEST(GltfLoader, GeneratedTangentsMatchShippedOnes) {
    REQUIRE_SHARED_DATA();
    const Scene s = load_gltf(kGltf / "khronos/NormalTangentMirrorTest/glTF-Binary/NormalTangentMirrorTest.glb");
    std::vector<Vertex> regenerated = s.vertices;
    size_t agree = 0, total = 0;
    bool mirrored = false;
    for (const Primitive& p : s.primitives) {
        std::vector<Vertex> verts(s.vertices.begin() + p.vertex_offset, s.vertices.end());
        std::vector<uint32_t> idx(s.indices.begin() + p.first_index, s.indices.begin() + p.first_index + p.index_count);
        std::vector<Vertex> gen = verts;
        generate_tangents(gen, idx);
        for (uint32_t i : idx) {
            ++total;
            mirrored |= verts[i].tangent.w < 0;
            agree += gen[i].tangent.w == verts[i].tangent.w && glm::dot(glm::vec3(gen[i].tangent), glm::vec3(verts[i].tangent)) > 0.9f;
        }
    }
    EXPECT_TRUE(mirrored);
    EXPECT_GT(double(agree) / double(total), 0.95);
}

fs::path scratch() {
    const fs::path dir = fs::temp_directory_path() / "parallax_gltf_test";
    fs::create_directories(dir / "inner");
    return dir;
}

std::string error_of(const fs::path& file) {
    try {
        load_gltf(file);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(GltfLoader, UrisMayNotLeaveTheFolder) {
    const fs::path dir = scratch();
    std::ofstream(dir / "outside.bin") << std::string(16, '\0');
    const auto write = [&](const std::string& uri) {
        std::ofstream(dir / "inner/model.gltf")
            << R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":16,"uri":")" + uri + R"("}]})";
        return error_of(dir / "inner/model.gltf");
    };
    EXPECT_NE(write("../outside.bin").find("leaves the glTF file's folder"), std::string::npos);
    EXPECT_NE(write("%2E%2E/outside.bin").find("leaves the glTF file's folder"), std::string::npos);
    fs::remove(dir / "inner/link.bin");
    fs::create_symlink(dir / "outside.bin", dir / "inner/link.bin");
    EXPECT_NE(write("link.bin").find("leaves the glTF file's folder"), std::string::npos);
    EXPECT_NE(write("missing.bin").find("file not found: missing.bin"), std::string::npos);
    fs::copy_file(dir / "outside.bin", dir / "inner/inside.bin", fs::copy_options::overwrite_existing);
    EXPECT_EQ(write("inside.bin"), "");
}

TEST(GltfLoader, IndexOutOfRangeIsRejected) {
    const fs::path dir = scratch();
    // One triangle whose third index (7) points past the 3 vertices.
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const uint16_t indices[4] = {0, 1, 7, 0};  // padded to 8 bytes
    std::string bin(reinterpret_cast<const char*>(positions), sizeof positions);
    bin.append(reinterpret_cast<const char*>(indices), sizeof indices);
    std::ofstream(dir / "bad_index.bin", std::ios::binary) << bin;
    std::ofstream(dir / "bad_index.gltf") << R"({"asset":{"version":"2.0"},
      "buffers":[{"byteLength":44,"uri":"bad_index.bin"}],
      "bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
                   {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
      "nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})";
    EXPECT_NE(error_of(dir / "bad_index.gltf").find("index 7 exceeds the vertex count 3"), std::string::npos)
        << error_of(dir / "bad_index.gltf");
}

}  // namespace
}  // namespace parallax
