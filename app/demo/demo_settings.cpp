#include "demo/demo_settings.h"

#include <cstring>
#include <stdexcept>

namespace hart {
namespace {

constexpr std::uint32_t kEnumProbeLimit = 64;

// Values 0, 1, 2... of an enum until its name helper answers "?" (the helpers' fallback).
template <class Enum, class Name>
std::vector<Enum> namedValues(Name name, std::uint32_t first = 0) {
    std::vector<Enum> values;
    for (std::uint32_t v = first; v < kEnumProbeLimit; ++v) {
        const Enum e = static_cast<Enum>(v);
        if (std::strcmp(name(e), "?") == 0) break;
        values.push_back(e);
    }
    return values;
}

} // namespace

bool needsPrepare(const AccelerationOptions& a, const AccelerationOptions& b) {
    return a.bounds != b.bounds || a.estimator != b.estimator || a.bvh != b.bvh || a.bvhBuild != b.bvhBuild ||
           a.bvhLeafSize != b.bvhLeafSize || (a.traversal == Traversal::Ray) != (b.traversal == Traversal::Ray);
}

DemoShading parseDemoShading(const std::string& name, const std::string& flag) {
    for (DemoShading s : allDemoShadings()) {
        if (name == demoShadingName(s)) return s;
    }
    throw std::runtime_error(flag + " " + name + ": expected paper, lit, steps or evaluations");
}

const char* demoShadingName(DemoShading shading) {
    switch (shading) {
    case DemoShading::Paper: return "paper";
    case DemoShading::Lit: return "lit";
    case DemoShading::Steps: return "steps";
    case DemoShading::Evaluations: return "evaluations";
    }
    return "?";
}

std::vector<DemoShading> allDemoShadings() {
    return {DemoShading::Paper, DemoShading::Lit, DemoShading::Steps, DemoShading::Evaluations};
}

std::vector<BoundKind> allBoundKinds() { return namedValues<BoundKind>(boundKindName); }
std::vector<BvhKind> allBvhKinds() { return namedValues<BvhKind>(bvhKindName); }
std::vector<Traversal> allBvhTraversals() {
    std::vector<Traversal> all = namedValues<Traversal>(traversalName);
    std::erase(all, Traversal::Linear);
    return all;
}

std::vector<BoundEstimator> allBoundEstimators() {
    return {BoundEstimator::Auto, BoundEstimator::Analytic, BoundEstimator::Numerical};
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
