// What one `hart render` writes: one image per shot. A plain render is one shot; --camera all is
// one per named camera, --orbit N is N views around the scene (render/camera_orbit.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace hart {

// "--camera all": every named camera of the scene, one image each.
inline constexpr const char* kEveryCamera = "all";

struct RenderShot {
    Camera camera;
    std::filesystem::path image;
};

struct ShotRequest {
    std::string camera;   // --camera: a name, "all", or empty (the first)
    unsigned orbit = 0;   // --orbit: frames around the scene from the chosen camera; 0: none
    std::string out;      // --out: the image, or for a sequence the name each image's is made from
    std::string scenePath;
};

// The shots a request asks for, in order, with their file names:
// - one camera: --out, or <scene>_<camera>.png;
// - --camera all: <stem>_<camera>.png for each, the stem --out's (its folder kept) or <scene>;
// - --orbit N: <stem>_<i>.png, i zero-padded to at least 4 digits, the stem --out's or
//   <scene>_<camera>_orbit.
// Throws UsageError for a camera the scene lacks, --camera all with --orbit, and two shots that
// would write one file.
std::vector<RenderShot> planShots(const ShotRequest& request, const Scene& scene);

} // namespace hart
