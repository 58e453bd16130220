// One pixel of the sphere tracer, the same for the fragment and the compute path: march the
// camera ray, shade, and in the counting variant write the pixel's cost.
#ifndef HART_TRACE_PIXEL_GLSL
#define HART_TRACE_PIXEL_GLSL

layout(constant_id = kSpecShading) const uint kShading = kShadingPaper;
layout(constant_id = kSpecRecordCost) const bool kRecordCost = false; // separate variant so timed frames never pay for it
layout(constant_id = kSpecTrivialPass) const uint kTrivialPass = kTrivialNone;

#include "frame_push.glsl"

layout(std430, set = 0, binding = kBindingPixelCosts) writeonly buffer PixelCostBuffer { PixelCost pixelCosts[]; };

#include "camera_ray.glsl"
#include "march.glsl"
#include "ray_cull.glsl"
#include "shading.glsl"

// The tiled path's march from its patch's object list (list_march.glsl, defined by trace.comp);
// false where the pixel has no list, and the other paths define it so.
bool marchFromTileList(vec3 origin, vec3 direction, float hitEpsilon, float maxDistance, uint maxSteps, out MarchResult result);

// pixel: integer coordinates, y = 0 at the top.
vec4 tracePixel(uvec2 pixel) {
    if (kTrivialPass == kTrivialConstant) return vec4(frame.background.rgb, 1.0);
    vec3 origin = frame.cameraOrigin.xyz;
    vec3 direction = cameraRayDirection(frame, vec2(pixel) + 0.5);
    if (kTrivialPass == kTrivialRays) return vec4(0.5 + 0.5 * direction, 1.0);
    uint objectCount = frame.sizes.z;
    float boundThreshold = frame.march.z;
    MarchResult result;
    bool listed = kTraversal == kTraversalRay && marchFromTileList(origin, direction, frame.march.x, frame.march.y, frame.sizes.w, result);
    if (!listed) {
        result = kTraversal == kTraversalRay
            ? marchCulled(origin, direction, frame.march.x, frame.march.y, frame.sizes.w, objectCount, boundThreshold, kBvhKind != kBvhNone)
            : march(origin, direction, frame.march.x, frame.march.y, frame.sizes.w, objectCount, boundThreshold, frame.march.w);
    }
    uint marchSdfEvals = g_sdfEvals;
    uint marchSdfWork = g_sdfWork;
    uint marchBoundEvals = g_boundEvals;
    uint marchNodesVisited = g_nodesVisited;

    bool hit = (result.flags & kCostHit) != 0u;
    uint object = !hit ? kNoObject
                : result.object != kNoObject ? sceneObjectIndex(result.object)
                : sceneObjectIndex(sceneClosestObject(origin + result.t * direction, objectCount));
    vec3 color = frame.background.rgb;
    if (kShading == kShadingSteps) {
        color = shadeSteps(result.steps);
    } else if (hit) {
        vec3 p = origin + result.t * direction;
        vec3 hitColor = objectColor(object, p);
        if (kShading == kShadingPaper) {
            color = shadePaper(hitColor, result.steps);
        } else {
            // The pixel's footprint at focal length 1: a focal length L makes it L times the
            // pixel (the paper's 1.078, which the lit goldens keep); it only sets the normal's offset.
            color = shadeLit(hitColor, objectNormal(object, p, result.t, 2.0 * frame.cameraOrigin.w / float(frame.sizes.y)), direction);
        }
    }

    if (kRecordCost) {
        uint index = pixel.y * frame.sizes.x + pixel.x;
        pixelCosts[index] = PixelCost(result.steps, marchSdfEvals, marchBoundEvals, marchNodesVisited, result.flags, object, marchSdfWork, 0u);
    }
    return vec4(color, 1.0);
}

#endif
