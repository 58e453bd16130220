#include "accel/bvh_builder.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>

#include "scene/object_transform.h"

namespace hart {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr float kPi = 3.14159265358979f;

// Bounds are rounded outwards wherever they are computed in double, so the float bound still holds.
float roundUp(double x) {
    const float f = static_cast<float>(x);
    return static_cast<double>(f) < x ? std::nextafter(f, kInfinity) : f;
}
float roundDown(double x) {
    const float f = static_cast<float>(x);
    return static_cast<double>(f) > x ? std::nextafter(f, -kInfinity) : f;
}

double distance(const glm::vec3& a, const glm::vec3& b) {
    const glm::dvec3 d = glm::dvec3(a) - glm::dvec3(b);
    return std::sqrt(glm::dot(d, d));
}

Aabb emptyBox() { return {glm::vec3(kInfinity), glm::vec3(-kInfinity)}; }

inline void grow(Aabb& box, const Aabb& other) {
    for (int a = 0; a < 3; ++a) {
        box.min[a] = std::min(box.min[a], other.min[a]);
        box.max[a] = std::max(box.max[a], other.max[a]);
    }
}

inline float boxArea(const Aabb& box) {
    const float x = std::max(box.max.x - box.min.x, 0.0f), y = std::max(box.max.y - box.min.y, 0.0f),
                z = std::max(box.max.z - box.min.z, 0.0f);
    return 2.0f * (x * y + y * z + z * x);
}

struct Sphere {
    glm::vec3 centre;
    float radius;
};

// The smallest sphere holding both.
Sphere enclosing(const Sphere& a, const Sphere& b) {
    const double d = distance(a.centre, b.centre);
    if (d + b.radius <= a.radius) return a;
    if (d + a.radius <= b.radius) return b;
    const double radius = 0.5 * (d + a.radius + b.radius);
    const glm::dvec3 centre = glm::dvec3(a.centre) + (glm::dvec3(b.centre) - glm::dvec3(a.centre)) * ((radius - a.radius) / d);
    const glm::vec3 rounded(centre);
    return {rounded, roundUp(std::max(distance(a.centre, rounded) + a.radius, distance(b.centre, rounded) + b.radius))};
}

glm::vec4 sphereBound(const Sphere& s) { return {s.centre, s.radius}; }
Sphere nodeSphere(const gpu::GpuBvhNode& node) { return {glm::vec3(node.boundA), node.boundA.w}; }

bool isLeaf(const gpu::GpuBvhNode& node) { return node.link.y != 0; }

// Levels needed below a node of n objects if every split halves it.
std::uint32_t halvings(std::uint32_t n, std::uint32_t maxLeafSize) {
    std::uint32_t levels = 0;
    for (; n > maxLeafSize; n -= n / 2) ++levels;
    return levels;
}

// Can both sides of the split still reach leaves by halving in the levels left below the node?
bool fitsDepth(std::uint32_t begin, std::uint32_t mid, std::uint32_t end, std::uint32_t levelsLeft, std::uint32_t maxLeafSize) {
    return 1 + halvings(std::max(mid - begin, end - mid), maxLeafSize) <= levelsLeft;
}

bool isFinite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void validate(std::span<const BvhInput> inputs, const BvhBuildOptions& options) {
    if (options.nodeBound == BvhKind::None) throw std::invalid_argument("BVH node bound must be sphere or box");
    if (options.maxLeafSize == 0) throw std::invalid_argument("BVH maxLeafSize must be at least 1");
    if (options.bins < 2) throw std::invalid_argument("BVH bins must be at least 2, got " + std::to_string(options.bins));
    if (!(options.traversalCost >= 0.0f && options.objectCost > 0.0f) || !std::isfinite(options.traversalCost) ||
        !std::isfinite(options.objectCost)) {
        throw std::invalid_argument("BVH costs must be finite, the traversal cost >= 0 and the object cost > 0");
    }
    if (inputs.size() > std::numeric_limits<std::uint32_t>::max() / 2) {
        throw std::invalid_argument("BVH of " + std::to_string(inputs.size()) + " objects: node indices would not fit 32 bits");
    }
    const auto count = static_cast<std::uint32_t>(inputs.size());
    if (count > 0 && 1 + halvings(count, options.maxLeafSize) > options.maxDepth) {
        throw std::invalid_argument("BVH maxDepth " + std::to_string(options.maxDepth) + " is too small for " + std::to_string(count) +
                                    " objects in leaves of " + std::to_string(options.maxLeafSize));
    }
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const BvhInput& in = inputs[i];
        const bool finite = isFinite(in.box.min) && isFinite(in.box.max) && isFinite(in.sphereCentre) &&
                            std::isfinite(in.sphereRadius) && isFinite(in.origin);
        if (!finite || !glm::all(glm::lessThanEqual(in.box.min, in.box.max)) || !(in.sphereRadius >= 0.0f)) {
            throw std::invalid_argument("BVH input " + std::to_string(i) + " is not a finite, non-empty bound");
        }
    }
}

// Nodes of a subtree, indexed from its root (0); leaves name objects by their place in objectOrder.
struct Subtree {
    std::vector<gpu::GpuBvhNode> nodes;
    std::uint32_t depth = 0; // deepest level, counted from the whole tree's root (1)
    std::uint32_t leafCount = 0;
};

// split(begin, end, levelsLeft, node) reorders objects [begin, end), fills the node's bound and returns the
// split point, or end for a leaf. Nodes come out depth-first: a node's left child is built right after
// it, its right child after that subtree.
template <typename SplitFn>
Subtree buildDepthFirst(std::uint32_t begin, std::uint32_t end, std::uint32_t firstDepth, std::uint32_t maxDepth, SplitFn split) {
    constexpr std::uint32_t kNoParent = std::numeric_limits<std::uint32_t>::max();
    struct Task {
        std::uint32_t begin, end, depth, parent; // parent: the node whose right child this is
    };
    Subtree tree;
    std::vector<Task> stack{{begin, end, firstDepth, kNoParent}};
    tree.nodes.reserve(2 * std::size_t{end - begin} - 1);
    while (!stack.empty()) {
        const Task task = stack.back();
        stack.pop_back();
        const auto index = static_cast<std::uint32_t>(tree.nodes.size());
        if (task.parent != kNoParent) tree.nodes[task.parent].link.x = index;
        tree.nodes.push_back({});
        tree.depth = std::max(tree.depth, task.depth);
        const std::uint32_t mid = split(task.begin, task.end, maxDepth - task.depth, tree.nodes.back());
        if (mid == task.end) {
            tree.nodes[index].link = {task.begin, task.end - task.begin, 0u, 0u};
            ++tree.leafCount;
        } else {
            stack.push_back({mid, task.end, task.depth + 1, index});
            stack.push_back({task.begin, mid, task.depth + 1, kNoParent});
        }
    }
    return tree;
}

// A node, then its left subtree, then its right: the depth-first order buildDepthFirst makes.
Subtree joinSubtrees(const gpu::GpuBvhNode& parent, Subtree left, Subtree right) {
    Subtree tree;
    tree.nodes.reserve(1 + left.nodes.size() + right.nodes.size());
    tree.nodes.push_back(parent);
    tree.nodes.back().link.x = static_cast<std::uint32_t>(1 + left.nodes.size());
    for (const Subtree* side : {&left, &right}) {
        const auto offset = static_cast<std::uint32_t>(tree.nodes.size());
        for (gpu::GpuBvhNode node : side->nodes) {
            if (!isLeaf(node)) node.link.x += offset; // a leaf's link.x is its first object, not a node
            tree.nodes.push_back(node);
        }
    }
    tree.depth = std::max(left.depth, right.depth);
    tree.leafCount = left.leafCount + right.leafCount;
    return tree;
}

// link.z, where each subtree ends: children follow their parent, so one backward pass sees them first.
void linkSkips(std::vector<gpu::GpuBvhNode>& nodes) {
    for (std::size_t i = nodes.size(); i-- > 0;) {
        gpu::GpuBvhNode& node = nodes[i];
        node.link.z = isLeaf(node) ? static_cast<std::uint32_t>(i + 1) : nodes[node.link.x].link.z;
    }
}

// The paper's builder (section 6.3.2). Its radius is about the origin, so an object's sphere centred
// elsewhere counts with radius |centre - origin| + r (the same r where they coincide, as in the paper).
class PaperBuilder {
public:
    PaperBuilder(std::span<const BvhInput> inputs, const BvhBuildOptions& options, std::vector<std::uint32_t>& order)
        : inputs_(inputs), options_(options), order_(order), originRadius_(inputs.size()) {
        for (std::size_t i = 0; i < inputs.size(); ++i) {
            originRadius_[i] = roundUp(distance(inputs[i].sphereCentre, inputs[i].origin) + inputs[i].sphereRadius);
        }
    }

    std::uint32_t split(std::uint32_t begin, std::uint32_t end, std::uint32_t levelsLeft, gpu::GpuBvhNode& node) {
        const std::span<std::uint32_t> objects(order_.data() + begin, end - begin);
        writeBound(objects, node);
        if (objects.size() <= options_.maxLeafSize) return end;
        float bestCost = kInfinity;
        std::size_t bestSplit = 0;
        for (int axis = 0; axis < 3; ++axis) {
            sortAlong(objects, axis);
            const auto [cost, at] = cheapestSplit(objects);
            if (cost < bestCost) {
                bestCost = cost;
                bestSplit = at;
                best_.assign(objects.begin(), objects.end());
            }
        }
        if (bestSplit == 0) { // every cost overflowed: keep the last axis order, split in the middle
            bestSplit = objects.size() / 2;
            best_.assign(objects.begin(), objects.end());
        }
        std::copy(best_.begin(), best_.end(), objects.begin());
        std::uint32_t mid = begin + static_cast<std::uint32_t>(bestSplit);
        // Not the paper's: where its tree would outgrow maxDepth (e.g. many coincident origins), halve instead.
        if (!fitsDepth(begin, mid, end, levelsLeft, options_.maxLeafSize)) mid = begin + (end - begin) / 2;
        return mid;
    }

private:
    // Centre = mean of the origins; radius (or per-axis box extent) = max |o_i - c| + r_i.
    void writeBound(std::span<const std::uint32_t> objects, gpu::GpuBvhNode& node) const {
        glm::dvec3 sum(0.0);
        for (std::uint32_t i : objects) sum += glm::dvec3(inputs_[i].origin);
        const glm::vec3 centre(sum / static_cast<double>(objects.size()));
        if (options_.nodeBound == BvhKind::Sphere) {
            double radius = 0.0;
            for (std::uint32_t i : objects) radius = std::max(radius, distance(inputs_[i].origin, centre) + originRadius_[i]);
            node.boundA = {centre, roundUp(radius)};
        } else {
            glm::dvec3 extent(0.0);
            for (std::uint32_t i : objects) {
                extent = glm::max(extent, glm::abs(glm::dvec3(inputs_[i].origin) - glm::dvec3(centre)) + double{originRadius_[i]});
            }
            for (int a = 0; a < 3; ++a) {
                node.boundA[a] = roundDown(centre[a] - extent[a]);
                node.boundB[a] = roundUp(centre[a] + extent[a]);
            }
        }
    }

    void sortAlong(std::span<std::uint32_t> objects, int axis) const {
        std::sort(objects.begin(), objects.end(), [&](std::uint32_t a, std::uint32_t b) {
            const float oa = inputs_[a].origin[axis], ob = inputs_[b].origin[axis];
            return oa < ob || (oa == ob && a < b);
        });
    }

    // Every split index of the sorted objects; cost = area(left) * nLeft + area(right) * nRight.
    std::pair<float, std::size_t> cheapestSplit(std::span<const std::uint32_t> objects) {
        const std::size_t n = objects.size();
        for (auto& column : columns_) column.resize(n);
        prefix_.assign(n + 1, glm::dvec3(0.0));
        for (std::size_t k = 0; k < n; ++k) {
            const glm::vec3 o = inputs_[objects[k]].origin;
            for (int a = 0; a < 3; ++a) columns_[static_cast<std::size_t>(a)][k] = o[a];
            columns_[3][k] = originRadius_[objects[k]];
            prefix_[k + 1] = prefix_[k] + glm::dvec3(o);
        }
        float bestCost = kInfinity;
        std::size_t bestSplit = 0;
        for (std::size_t k = 1; k < n; ++k) {
            const glm::vec3 leftCentre(prefix_[k] / static_cast<double>(k));
            const float leftCost = area(0, k, leftCentre) * static_cast<float>(k);
            if (!(leftCost < bestCost)) continue; // the right side can only add
            const glm::vec3 rightCentre((prefix_[n] - prefix_[k]) / static_cast<double>(n - k));
            const float cost = leftCost + area(k, n, rightCentre) * static_cast<float>(n - k);
            if (cost < bestCost) {
                bestCost = cost;
                bestSplit = k;
            }
        }
        return {bestCost, bestSplit};
    }

    // Surface area of the paper's bound around sorted objects [first, last) centred at centre. The
    // inner loops dominate the build (O(N^2) per node): columns and independent lanes let them pipeline.
    float area(std::size_t first, std::size_t last, const glm::vec3& centre) const {
        constexpr std::size_t kLanes = 4;
        const float* x = columns_[0].data();
        const float* y = columns_[1].data();
        const float* z = columns_[2].data();
        const float* r = columns_[3].data();
        if (options_.nodeBound == BvhKind::Sphere) {
            std::array<float, kLanes> radius{};
            std::size_t k = first;
            for (; k + kLanes <= last; k += kLanes) {
                for (std::size_t l = 0; l < kLanes; ++l) {
                    const float dx = x[k + l] - centre.x, dy = y[k + l] - centre.y, dz = z[k + l] - centre.z;
                    radius[l] = std::max(radius[l], std::sqrt(dx * dx + dy * dy + dz * dz) + r[k + l]);
                }
            }
            for (; k < last; ++k) {
                const float dx = x[k] - centre.x, dy = y[k] - centre.y, dz = z[k] - centre.z;
                radius[0] = std::max(radius[0], std::sqrt(dx * dx + dy * dy + dz * dz) + r[k]);
            }
            const float rMax = std::max(std::max(radius[0], radius[1]), std::max(radius[2], radius[3]));
            return 4.0f * kPi * rMax * rMax;
        }
        std::array<glm::vec3, kLanes> h{};
        std::size_t k = first;
        const auto extend = [&](glm::vec3& lane, std::size_t i) {
            lane.x = std::max(lane.x, std::abs(x[i] - centre.x) + r[i]);
            lane.y = std::max(lane.y, std::abs(y[i] - centre.y) + r[i]);
            lane.z = std::max(lane.z, std::abs(z[i] - centre.z) + r[i]);
        };
        for (; k + kLanes <= last; k += kLanes) {
            for (std::size_t l = 0; l < kLanes; ++l) extend(h[l], k + l);
        }
        for (; k < last; ++k) extend(h[0], k);
        const glm::vec3 e = glm::max(glm::max(h[0], h[1]), glm::max(h[2], h[3]));
        return 8.0f * (e.x * e.y + e.y * e.z + e.z * e.x); // the box is 2h wide
    }

    std::span<const BvhInput> inputs_;
    const BvhBuildOptions& options_;
    std::vector<std::uint32_t>& order_;
    std::vector<float> originRadius_;
    std::vector<std::uint32_t> best_;
    std::array<std::vector<float>, 4> columns_; // sorted origins x, y, z and radii about them
    std::vector<glm::dvec3> prefix_;
};

// Centroid-binned SAH over the objects' boxes, for either node bound: sphere nodes split where box nodes would.
class BinnedBuilder {
public:
    BinnedBuilder(std::span<const BvhInput> inputs, const BvhBuildOptions& options, std::vector<std::uint32_t>& order)
        : inputs_(inputs), options_(options), order_(order), items_(std::make_shared<std::vector<Item>>()), bins_(3 * std::size_t{options.bins}),
          rightArea_(options.bins) {
        items_->reserve(inputs.size());
        for (std::size_t i = 0; i < inputs.size(); ++i) items_->push_back({inputs[i].box, static_cast<std::uint32_t>(i)});
    }

    std::uint32_t split(std::uint32_t begin, std::uint32_t end, std::uint32_t levelsLeft, gpu::GpuBvhNode& node) {
        const std::uint32_t mid = chooseSplit(begin, end, levelsLeft, node);
        if (mid == end) {
            for (std::uint32_t k = begin; k < end; ++k) order_[k] = (*items_)[k].index;
            if (options_.nodeBound == BvhKind::Sphere) node.boundA = sphereBound(leafSphere(begin, end));
        }
        return mid;
    }

    std::uint32_t maxDepth() const { return options_.maxDepth; }

private:
    struct Item {
        Aabb box;
        std::uint32_t index;
    };
    struct Bin {
        Aabb box;
        std::uint32_t count;
    };

    // Twice the box centre: only its order along an axis matters.
    static glm::vec3 centroid(const Item& item) { return item.box.min + item.box.max; }

    std::uint32_t binOf(float c, int axis) const {
        const float t = (c - binMin_[axis]) * binScale_[axis];
        return static_cast<std::uint32_t>(std::min(t, static_cast<float>(options_.bins - 1)));
    }

    std::uint32_t chooseSplit(std::uint32_t begin, std::uint32_t end, std::uint32_t levelsLeft, gpu::GpuBvhNode& node) {
        Aabb box = emptyBox(), centroids = emptyBox();
        for (std::uint32_t k = begin; k < end; ++k) {
            grow(box, (*items_)[k].box);
            const glm::vec3 c = centroid((*items_)[k]);
            grow(centroids, {c, c});
        }
        if (options_.nodeBound == BvhKind::Box) {
            node.boundA = {box.min, 0.0f};
            node.boundB = {box.max, 0.0f};
        }
        const std::uint32_t n = end - begin;
        if (n == 1) return end;

        const std::uint32_t binCount = options_.bins;
        std::array<bool, 3> usable{};
        for (int axis = 0; axis < 3; ++axis) {
            const float extent = centroids.max[axis] - centroids.min[axis];
            binMin_[axis] = centroids.min[axis];
            binScale_[axis] = static_cast<float>(binCount) / extent;
            usable[static_cast<std::size_t>(axis)] = extent > 0.0f && std::isfinite(binScale_[axis]);
        }
        std::fill(bins_.begin(), bins_.end(), Bin{emptyBox(), 0});
        for (std::uint32_t k = begin; k < end; ++k) {
            const glm::vec3 c = centroid((*items_)[k]);
            for (int axis = 0; axis < 3; ++axis) {
                if (!usable[static_cast<std::size_t>(axis)]) continue;
                Bin& bin = bins_[static_cast<std::size_t>(axis) * binCount + binOf(c[axis], axis)];
                grow(bin.box, (*items_)[k].box);
                ++bin.count;
            }
        }

        // Costs are scaled by the node's area: cost * A = traversal * A + object * (A_L n_L + A_R n_R).
        const float nodeArea = boxArea(box);
        float bestCost = kInfinity;
        int bestAxis = -1;
        std::uint32_t bestBin = 0;
        for (int axis = 0; axis < 3; ++axis) {
            if (!usable[static_cast<std::size_t>(axis)]) continue;
            const Bin* bins = bins_.data() + static_cast<std::size_t>(axis) * binCount;
            // Empty bins change nothing: skipping them keeps small nodes cheap.
            Aabb right = emptyBox();
            for (std::uint32_t b = binCount - 1; b > 0; --b) {
                if (bins[b].count != 0) grow(right, bins[b].box);
                rightArea_[b] = bins[b].count != 0 || b == binCount - 1 ? boxArea(right) : rightArea_[b + 1];
            }
            Aabb left = emptyBox();
            std::uint32_t leftCount = 0;
            for (std::uint32_t b = 0; b + 1 < binCount; ++b) { // split between bin b and b + 1
                if (bins[b].count == 0) continue; // the same split as after the last non-empty bin
                grow(left, bins[b].box);
                leftCount += bins[b].count;
                if (leftCount == n) break;
                const float cost = options_.traversalCost * nodeArea +
                                   options_.objectCost * (boxArea(left) * static_cast<float>(leftCount) +
                                                          rightArea_[b + 1] * static_cast<float>(n - leftCount));
                if (cost < bestCost) {
                    bestCost = cost;
                    bestAxis = axis;
                    bestBin = b;
                }
            }
        }

        const float leafCost = options_.objectCost * static_cast<float>(n) * nodeArea;
        if (n <= options_.maxLeafSize && (bestAxis < 0 || leafCost <= bestCost)) return end;
        if (bestAxis < 0) return begin + n / 2; // all centroids coincide: any split is as good
        const auto first = items_->begin() + begin, last = items_->begin() + end;
        // The binning's own binOf, so the sides get exactly the counts the cost was computed for (both non-empty).
        const auto middle = std::partition(first, last, [&](const Item& item) { return binOf(centroid(item)[bestAxis], bestAxis) <= bestBin; });
        const std::uint32_t mid = begin + static_cast<std::uint32_t>(middle - first);
        if (fitsDepth(begin, mid, end, levelsLeft, options_.maxLeafSize)) return mid;
        return n <= options_.maxLeafSize ? end : medianSplit(begin, end, centroids);
    }

    // Halves the objects along their centroids' widest axis, ties broken by input index.
    std::uint32_t medianSplit(std::uint32_t begin, std::uint32_t end, const Aabb& centroids) {
        const glm::vec3 extent = centroids.max - centroids.min;
        const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
        const auto first = items_->begin() + begin, nth = first + (end - begin) / 2;
        std::nth_element(first, nth, items_->begin() + end, [axis](const Item& a, const Item& b) {
            const float ca = centroid(a)[axis], cb = centroid(b)[axis];
            return ca < cb || (ca == cb && a.index < b.index);
        });
        return begin + (end - begin) / 2;
    }

    // One object: its own sphere. More: centred on the box around their spheres, just holding them all.
    Sphere leafSphere(std::uint32_t begin, std::uint32_t end) const {
        const auto sphereOf = [&](std::uint32_t k) { return Sphere{inputs_[order_[k]].sphereCentre, inputs_[order_[k]].sphereRadius}; };
        if (end - begin == 1) return sphereOf(begin);
        Aabb box = emptyBox();
        for (std::uint32_t k = begin; k < end; ++k) {
            const Sphere s = sphereOf(k);
            grow(box, {s.centre - s.radius, s.centre + s.radius});
        }
        const glm::vec3 centre = 0.5f * (box.min + box.max);
        double radius = 0.0;
        for (std::uint32_t k = begin; k < end; ++k) {
            const Sphere s = sphereOf(k);
            radius = std::max(radius, distance(s.centre, centre) + s.radius);
        }
        return {centre, roundUp(radius)};
    }

    std::span<const BvhInput> inputs_;
    const BvhBuildOptions& options_;
    std::vector<std::uint32_t>& order_;
    // Partitioned in place alongside the tree; order_ is written at the leaves. Shared by copies of
    // the builder, which build disjoint ranges of it on other threads with scratch of their own.
    std::shared_ptr<std::vector<Item>> items_;
    std::vector<Bin> bins_;   // 3 axes x bins
    std::vector<float> rightArea_;
    glm::vec3 binMin_{0.0f};
    glm::vec3 binScale_{0.0f};
};

// Interior spheres enclose their two children, so each node holds its children's bounds.
void encloseChildSpheres(std::vector<gpu::GpuBvhNode>& nodes) {
    for (std::size_t i = nodes.size(); i-- > 0;) {
        if (!isLeaf(nodes[i])) nodes[i].boundA = sphereBound(enclosing(nodeSphere(nodes[i + 1]), nodeSphere(nodes[nodes[i].link.x])));
    }
}

// Subtrees of at least this many objects are built on two threads, one per child: below it a
// thread costs about what it saves.
constexpr std::uint32_t kParallelBuildMinObjects = 1u << 14;

// How many levels of the tree fork a thread each: log2 of the threads to use, at most 8.
std::uint32_t forkLevels(std::uint32_t threads) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    std::uint32_t levels = 0;
    while (levels < 3 && (2u << levels) <= threads) ++levels;
    return levels;
}

// The binned tree of objects [begin, end): the same nodes, bit for bit, as one thread builds,
// since every split depends on its own range only; forks levels split their children apart.
Subtree buildBinned(BinnedBuilder builder, std::uint32_t begin, std::uint32_t end, std::uint32_t depth, std::uint32_t forks) {
    const std::uint32_t maxDepth = builder.maxDepth();
    if (forks == 0 || end - begin < kParallelBuildMinObjects) {
        return buildDepthFirst(begin, end, depth, maxDepth, [&](std::uint32_t b, std::uint32_t e, std::uint32_t levelsLeft, gpu::GpuBvhNode& node) {
            return builder.split(b, e, levelsLeft, node);
        });
    }
    gpu::GpuBvhNode root{};
    const std::uint32_t mid = builder.split(begin, end, maxDepth - depth, root);
    if (mid == end) {
        root.link = {begin, end - begin, 0u, 0u};
        return Subtree{.nodes = {root}, .depth = depth, .leafCount = 1};
    }
    std::future<Subtree> right = std::async(std::launch::async, buildBinned, builder, mid, end, depth + 1, forks - 1);
    Subtree left = buildBinned(builder, begin, mid, depth + 1, forks - 1);
    return joinSubtrees(root, std::move(left), right.get());
}

} // namespace

FlatBvh buildBvh(std::span<const BvhInput> inputs, const BvhBuildOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    validate(inputs, options);
    FlatBvh bvh;
    bvh.nodeBound = options.nodeBound;
    const auto count = static_cast<std::uint32_t>(inputs.size());
    bvh.objectOrder.resize(count);
    std::iota(bvh.objectOrder.begin(), bvh.objectOrder.end(), 0u);
    if (count > 0) {
        Subtree tree;
        if (options.method == BvhBuildMethod::Paper) {
            PaperBuilder builder(inputs, options, bvh.objectOrder);
            tree = buildDepthFirst(0, count, 1, options.maxDepth, [&](std::uint32_t b, std::uint32_t e, std::uint32_t levelsLeft, gpu::GpuBvhNode& node) {
                return builder.split(b, e, levelsLeft, node);
            });
        } else {
            const BinnedBuilder builder(inputs, options, bvh.objectOrder);
            tree = buildBinned(builder, 0, count, 1, forkLevels(options.threads));
        }
        bvh.nodes = std::move(tree.nodes);
        bvh.depth = tree.depth;
        bvh.leafCount = tree.leafCount;
        linkSkips(bvh.nodes);
        if (options.method != BvhBuildMethod::Paper && options.nodeBound == BvhKind::Sphere) encloseChildSpheres(bvh.nodes);
    }
    bvh.buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return bvh;
}

std::vector<BvhInput> bvhInputs(const Scene& scene, std::span<const ObjectBound> objectSpaceBounds) {
    if (objectSpaceBounds.size() != scene.objects.size()) {
        throw std::invalid_argument("BVH needs one bound per object: " + std::to_string(scene.objects.size()) + " objects, " +
                                    std::to_string(objectSpaceBounds.size()) + " bounds");
    }
    std::vector<BvhInput> inputs;
    inputs.reserve(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        const ObjectBound& bound = objectSpaceBounds[i];
        if (bound == ObjectBound{}) {
            throw std::invalid_argument("object " + std::to_string(i) + " has an empty bound: the BVH needs every object's, "
                                        "including those whose early out is \"none\" (computeObjectBounds with allObjects)");
        }
        const glm::mat3 linear = object.scale * objectRotation(object.rotationDegrees);
        Aabb box = emptyBox();
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 p((corner & 1) ? bound.boxMax.x : bound.boxMin.x, (corner & 2) ? bound.boxMax.y : bound.boxMin.y,
                              (corner & 4) ? bound.boxMax.z : bound.boxMin.z);
            const glm::vec3 world = linear * p + object.position;
            grow(box, {world, world});
        }
        const glm::vec3 centre = linear * bound.sphereCentre + object.position;
        const float radius = bound.sphereRadius * object.scale;
        // The surface lies in both the rotated box and the sphere, so in both their world boxes.
        box.min = glm::max(box.min, centre - radius);
        box.max = glm::min(box.max, centre + radius);
        inputs.push_back({.box = box, .sphereCentre = centre, .sphereRadius = radius, .origin = object.position});
    }
    return inputs;
}

} // namespace hart
