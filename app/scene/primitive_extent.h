// Closed-form object-space extents of every primitive, from its scene-file parameters.
// These are the analytic bounds early-out volumes are built from; the distance formulas
// themselves live only in shaders/sdf_primitives.glsl.
#pragma once

#include <optional>
#include <span>

#include <glm/glm.hpp>

#include "scene/primitive_table.h"
#include "scene/scene.h"

namespace hart {

struct Aabb {
    glm::vec3 min;
    glm::vec3 max;
};

// The tightest axis-aligned box around the surface in object space (conservative, not tight,
// for the Mandelbulb). Throws std::invalid_argument when params has the wrong count.
Aabb primitiveObjectAabb(PrimitiveType type, std::span<const float> params);

// Radius of the tightest sphere centred at the object-space origin that holds the surface
// (conservative for the Mandelbulb). Throws std::invalid_argument when params has the wrong count.
float primitiveBoundingRadius(PrimitiveType type, std::span<const float> params);

// Radius of a ball centred at the object-space origin that lies inside the solid, for the
// primitives whose solid holds it for every choice of parameters: the sphere (its radius), and
// the box, bevel box and a round box whose radius is at most that (their smallest half extent:
// roundings cut only edges and corners, which the ball does not reach). nullopt for the rest.
std::optional<float> primitiveInnerRadius(PrimitiveType type, std::span<const float> params);

// The object's box in its own frame: its primitive's, or a group's conservative box (scene/csg.h).
Aabb objectLocalAabb(const SceneObject& object);

// The radius of a sphere around the object's own origin that holds its surface: its primitive's
// bounding radius, or for a group the farthest corner of its box.
float objectBoundingRadius(const SceneObject& object);

// The radius of the origin-centred sphere through the box's farthest corner.
float farthestCornerRadius(const Aabb& box);

// A box in the object's frame taken to its parent's (the world, or the group around it): rotated
// (objectRotation), scaled and translated, then re-boxed.
Aabb transformedAabb(const Aabb& local, const SceneObject& object);

// The object's box in world space: transformedAabb of objectLocalAabb. Contains the surface;
// looser than the surface's own tight box.
Aabb worldAabb(const SceneObject& object);

} // namespace hart
