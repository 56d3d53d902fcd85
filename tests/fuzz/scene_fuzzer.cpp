// libFuzzer target: bytes -> mv::parseScene; a scene that parses runs a bounded subdivision volume
// and the metaball graph, and the results are checked for what must hold on any valid scene. A bad file may
// only ever throw InputError; any other exception, a sanitizer report or a broken invariant is a crash.
#include "error.h"
#include "field/field.h"
#include "field/kernel.h"
#include "field/segment_distance.h"
#include "graph/metaball_graph.h"
#include "scene/scene_io.h"
#include "volume/octree_volume.h"

#include <tbb/global_control.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

// Bounds on the work per input, so that the fuzzer explores inputs rather than waits on one large scene.
constexpr size_t kMaxInputBytes = 64 * 1024;
constexpr size_t kMaxFuzzBalls = 256;
constexpr int kFuzzDepth = 5;
constexpr uint64_t kFuzzCellBudget = 200'000;

[[noreturn]] void broken(const char* what)
{
    std::fprintf(stderr, "scene_fuzzer: invariant broken: %s\n", what);
    std::abort();
}

void checkVolume(const mv::Field& field)
{
    mv::SubdivisionOptions options;
    options.depth = kFuzzDepth;
    options.cellBudget = kFuzzCellBudget;
    mv::VolumeResult r;
    try {
        r = mv::subdivisionVolume(field, options);
    } catch (const mv::BudgetRefused&) {
        return; // refusing a job past the budget is the promised behaviour
    } catch (const mv::BudgetExhausted&) {
        return; // and so is stopping one that passes it while running
    }
    if (!std::isfinite(r.volume) || !std::isfinite(r.lower) || !std::isfinite(r.upper))
        broken("volume, lower and upper are finite");
    const double slack = 1e-9 * std::max(1.0, std::fabs(r.upper));
    if (r.lower < 0 || r.lower > r.volume + slack || r.volume > r.upper + slack)
        broken("0 <= lower <= volume <= upper");
    if (r.cells.visited > kFuzzCellBudget + 8 * 1024)
        broken("the cell budget holds");
}

void checkGraph(const std::vector<mv::Ball>& balls)
{
    const mv::MetaballGraph g = mv::buildMetaballGraph(balls);
    for (const auto& [i, j] : g.edges) {
        if (i >= j || j >= balls.size())
            broken("edges are i < j < n");
        const mv::Ball &a = balls[i], &b = balls[j];
        if (a.isNegative() || b.isNegative())
            broken("a negative element joins no set");
        if (a.shape != mv::Shape::Ball || b.shape != mv::Shape::Ball) {
            const double spheres = a.reach() + b.reach();
            if (!((a.center - b.center).squaredNorm() < spheres * spheres))
                broken("every edge of another element type joins overlapping spheres");
            continue;
        }
        const double reach = a.radius + b.radius;
        if (!a.isCapsule() && !b.isCapsule() && !((a.center - b.center).squaredNorm() < reach * reach))
            broken("every edge satisfies Condition I");
        // Capsules: the skeletons are closer than R_i + R_j, so the centres are closer than that and the axes.
        if ((a.isCapsule() || b.isCapsule()) &&
            (!(mv::segmentSegmentSq(a.center.data(), a.axis.data(), b.center.data(), b.axis.data()) < reach * reach) ||
             !((a.center - b.center).norm() < (reach + a.axis.norm() + b.axis.norm()) * (1 + 1e-12))))
            broken("every capsule edge satisfies Condition I");
    }
    const mv::Partition sets = mv::connectedComponents(g);
    std::vector<int> seen(balls.size(), 0);
    for (const auto& set : sets)
        for (uint32_t i : set) {
            if (i >= balls.size() || seen[i]++)
                broken("components partition the balls");
        }
    for (int s : seen)
        if (s != 1)
            broken("components cover every ball");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    static const tbb::global_control oneThread(tbb::global_control::max_allowed_parallelism, 1);
    if (size > kMaxInputBytes)
        return 0;
    const std::string text(reinterpret_cast<const char*>(data), size);
    mv::Scene scene;
    try {
        scene = mv::parseScene(text, "fuzz.json");
    } catch (const mv::InputError&) {
        return 0;
    }
    // What the reader accepts it must write so that it reads back the same.
    const std::string written = mv::sceneToJson(scene);
    try {
        if (mv::sceneToJson(mv::parseScene(written, "written.json")) != written)
            broken("a written scene reads back identical");
    } catch (const mv::InputError&) {
        broken("a written scene reads back");
    }
    if (scene.balls.size() > kMaxFuzzBalls)
        return 0;
    const mv::Kernel& kernel = mv::kernelByName(scene.kernel);
    for (int frame : {0, scene.animation.frames - 1}) {
        const std::vector<mv::Ball> balls = scene.ballsAtFrame(frame);
        checkVolume(mv::Field(balls, kernel, scene.threshold));
        checkGraph(balls);
    }
    return 0;
}
