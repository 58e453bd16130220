// Orbit, pan, zoom, look and fly. The start camera comes back bit for bit until the first move;
// the field of view, focal length, mirroring and forward's length never change.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace hart {

class CameraController {
public:
    // pivotDistance: how far ahead of the camera orbits turn and zooms aim (clamped to > 0).
    CameraController(const Camera& start, float pivotDistance);

    // Turns in radians: x > 0 turns the view towards the image's right, y > 0 towards its top.
    void orbit(glm::vec2 radians); // around the pivot, which stays put
    void look(glm::vec2 radians);  // about the camera's own position; the pivot moves with the view
    // Drags the image by pixels (x right, y down) in a view viewportHeight pixels tall: the point
    // under the cursor at the pivot's distance stays under it.
    void pan(glm::vec2 pixels, float viewportHeight);
    void zoom(float steps);        // steps > 0 move towards the pivot, 15% of the distance each
    // move: x right, y up (the camera's world up), z forward; in pivot distances per second.
    void fly(glm::vec3 move, float seconds);

    const Camera& camera() const { return current; }
    float pivotDistance() const { return distance; }
    bool moved() const { return hasMoved; }

private:
    void turn(glm::vec2 radians);
    glm::vec3 pivot() const;

    Camera current;
    float distance;
    bool hasMoved = false;
};

// The controller's camera as a line of a scene file's "cameras" (sceneToJson's form: one JSON
// object, every field). Moved, it is named after the camera it came from plus "_free", so that it
// can join that file beside it.
std::string sceneCameraLine(const CameraController& controller);

// How far ahead the scene's objects are: the centroid of their positions along the view (or its
// distance when behind the camera), at least a small positive value.
float defaultPivotDistance(const Scene& scene, const Camera& camera);

} // namespace hart
