// Scene files: JSON to Scene and back. The format is documented in docs/scene-format.md.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace hart {

// A scene file that cannot be used. what() is one line: "FILE: JSON.PATH: what was expected".
class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Parses and validates a scene. sourceName names the file in error messages. Throws SceneError.
Scene parseScene(std::string_view jsonText, const std::string& sourceName);

// Reads, parses and validates a scene file; the scene's name defaults to the file stem. Throws SceneError.
Scene loadScene(const std::filesystem::path& path);

// Serializes a scene so that parseScene(sceneToJson(s)) == s (floats printed round-trip exact).
std::string sceneToJson(const Scene& scene);

// One camera as sceneToJson writes it: a JSON object on one line, every field given.
std::string cameraToJson(const Camera& camera);

// Writes sceneToJson(scene) to path atomically (temporary file, then rename). Throws std::runtime_error.
void saveScene(const Scene& scene, const std::filesystem::path& path);

} // namespace hart
