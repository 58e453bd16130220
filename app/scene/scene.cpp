#include "scene/scene.h"

namespace hart {

const Camera* Scene::findCamera(const std::string& cameraName) const {
    for (const Camera& camera : cameras) {
        if (camera.name == cameraName) return &camera;
    }
    return nullptr;
}

} // namespace hart
