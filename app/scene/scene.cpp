#include "scene/scene.h"

#include <algorithm>

#include "util/usage_error.h"
#include "util/message_text.h"
#include "util/suggest.h"

namespace hart {

bool Scene::hasGroups() const {
    return std::any_of(objects.begin(), objects.end(), [](const SceneObject& o) { return o.isGroup(); });
}

const Camera* Scene::findCamera(const std::string& cameraName) const {
    for (const Camera& camera : cameras) {
        if (camera.name == cameraName) return &camera;
    }
    return nullptr;
}

std::size_t Scene::cameraIndex(const std::string& cameraName, const std::string& sceneFile) const {
    if (cameraName.empty()) return 0;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < cameras.size(); ++i) {
        if (cameras[i].name == cameraName) return i;
        names.push_back(cameras[i].name);
    }
    const std::string list = wordList(names, ", ");
    const std::string closest = closestName(cameraName, names);
    throw UsageError("--camera " + cameraName + ": " + sceneFile + " has no such camera (" + (closest.empty() ? "" : "did you mean " + closest + "? ") +
                     "it has: " + list + ")");
}

} // namespace hart
