#include "cli/render_shots.h"

#include <set>

#include "render/camera_orbit.h"
#include "util/usage_error.h"
#include "util/file_name.h"

namespace hart {
namespace {

// --out's folder and stem ("shots/link.png": "shots/link"), or the default stem.
std::filesystem::path sequenceStem(const std::string& out, const std::string& fallback) {
    if (out.empty()) return fallback;
    const std::filesystem::path path(out);
    return path.parent_path() / path.stem();
}

} // namespace

std::vector<RenderShot> planShots(const ShotRequest& request, const Scene& scene) {
    std::vector<RenderShot> shots;
    const std::string sceneStem = fileNamePart(scene.name);
    if (request.camera == kEveryCamera) {
        if (request.orbit > 0) throw UsageError("--orbit: circles one camera; with --camera all, expected a camera name (or leave out --camera)");
        const std::filesystem::path stem = sequenceStem(request.out, sceneStem);
        for (const Camera& camera : scene.cameras) shots.push_back({camera, stem.string() + "_" + fileNamePart(camera.name) + ".png"});
    } else {
        const Camera& start = scene.cameras[scene.cameraIndex(request.camera, request.scenePath)];
        if (request.orbit == 0) {
            shots.push_back({start, request.out.empty() ? std::filesystem::path(sceneStem + "_" + fileNamePart(start.name) + ".png")
                                                        : std::filesystem::path(request.out)});
            return shots;
        }
        const std::filesystem::path stem = sequenceStem(request.out, sceneStem + "_" + fileNamePart(start.name) + "_orbit");
        unsigned i = 0;
        for (const Camera& camera : orbitCameras(start, sceneBoundsCentre(scene), request.orbit)) {
            shots.push_back({camera, sequenceFileName(stem.string(), i++, request.orbit)});
        }
    }
    // Camera names "a b" and "a_b" give one file name: the second image would replace the first.
    std::set<std::filesystem::path> names;
    for (const RenderShot& shot : shots) {
        if (!names.insert(shot.image.lexically_normal()).second) {
            throw UsageError("--camera all: two cameras would both write " + shot.image.string() + " (rename one in " + request.scenePath + ")");
        }
    }
    return shots;
}

} // namespace hart
