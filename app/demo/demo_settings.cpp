#include "demo/demo_settings.h"

namespace hart {
bool needsPrepare(const AccelerationOptions& a, const AccelerationOptions& b) {
    return a.bounds != b.bounds || a.estimator != b.estimator || a.bvh != b.bvh || a.bvhByPreset != b.bvhByPreset || a.bvhBuild != b.bvhBuild ||
           a.bvhLeafSize != b.bvhLeafSize || (a.traversal == Traversal::Ray) != (b.traversal == Traversal::Ray);
}

TraceVariant traceVariant(DemoShading shading, Traversal traversal, bool hasBvh, TracePath path) {
    TraceVariant variant;
    variant.traversal = hasBvh || traversal == Traversal::Ray ? traversal : Traversal::Linear;
    variant.path = path;
    switch (shading) {
    case DemoShading::Paper: variant.shading = Shading::Paper; break;
    case DemoShading::Lit: variant.shading = Shading::Lit; break;
    case DemoShading::Steps: variant.shading = Shading::Steps; break;
    case DemoShading::Evaluations:
        variant.shading = Shading::Paper; // the colour is unused: the heatmap comes from the counts
        variant.recordCost = true;
        break;
    }
    return variant;
}

} // namespace hart
