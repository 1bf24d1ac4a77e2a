#pragma once
// The scene file's "antialiasing" block (docs/formats.md, docs/rendering.md
// "Anti-aliasing"): how the frame fights stair-stepped edges. The defaults below are a
// present block's; an absent block is kNoAntialiasing (no anti-aliasing work at all, so
// scenes without the block render as before: goldens, CPU references).
#include <cstdint>

namespace parallax {

// A post-process filter on the display-encoded image, for when MSAA is too dear.
enum class PostFilter { None, Fxaa };

struct Antialiasing {
    // Samples per pixel of the passes that draw geometry (render/graph/render_graph.hpp);
    // `--msaa N` replaces it. Must be a count the device supports (lavapipe: 1 and 4).
    uint32_t msaa = 1;
    // glTF MASK materials turn their alpha into sample coverage when msaa > 1 (the alpha
    // cutoff kept: coverage ½ at the cutoff), instead of discarding below the cutoff.
    bool alpha_to_coverage = true;
    // Specular anti-aliasing for the materials that keep it on (Material::specular_aa):
    // Tokuyoshi–Kaplanyan's roughness widening by the normal's screen-space variance.
    bool specular = true;
    // FXAA-class edge filter per eye (render/passes/fxaa_pass.hpp). No temporal AA: it
    // ghosts under head motion, which never stops in a headset.
    PostFilter post = PostFilter::None;
};

// "none", "fxaa"
inline constexpr Antialiasing kNoAntialiasing{1, true, false, PostFilter::None};

inline const char* to_string(PostFilter filter) { return filter == PostFilter::Fxaa ? "fxaa" : "none"; }

}  // namespace parallax
