// Camera sequences for videos and turntables: N views around the scene, for hart render --orbit
// and the demo's recording.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace hart {

// The centre of the box around every object's world box: what an orbit circles.
glm::vec3 sceneBoundsCentre(const Scene& scene);

// `frames` cameras on the circle the start camera's position sweeps around the vertical axis
// (start.up) through centre: the same height and distance, at 360 / frames degree steps
// counter-clockwise seen from above, the first at the start position, each looking at centre
// with the start camera's field of view, focal length, up and handedness. Named
// "<start>_orbit_<i>". A start camera straight above or below centre has no circle: each frame
// then turns the view about the vertical instead. frames >= 1.
std::vector<Camera> orbitCameras(const Camera& start, glm::vec3 centre, unsigned frames);

} // namespace hart
