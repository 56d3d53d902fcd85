// The solver's benchmark: per-frame solve time and volume evaluations at tolerance 1e-4, the paper's bisection
// against the faster Illinois search, on drops-38 (Sect. 5), on the 1000-ball blob with ten balls moving and on
// cloud-10k with a hundred moving; each row's true drift (the ray oracle) where the oracle can check it.
//
// Run: build/bin/metavol_preserve_bench [--threads N] [--frames-blob N] [--frames-cloud N]
#include "field/kernel.h"
#include "fixtures/scene_family.h"
#include "oracle/reference_cache.h"
#include "oracle/scene_oracle.h"
#include "preserve/animation.h"
#include "test_support.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace mv;

// Long animations for the target rule: Fig. 3's V4 swings to and fro 20 times (S1's volume goes up and down),
// and a drop of drops-38 bobs, leaving the sheet and joining it again 5 times (sets split and merge).
Scene swingingV4(int swings)
{
    Scene scene = test::loadData("fig3-animation.json");
    Track track{3, {}};
    for (int k = 0; k <= 2 * swings; ++k)
        track.keys.push_back(TrackKey{12 * k, Vec3(2.4, k % 2 ? -0.9 : 0.9, 0)});
    track.keys.front().center = Vec3(3.0, 0, 0);
    scene.animation.tracks = {track};
    scene.animation.frames = 24 * swings + 1;
    return scene;
}

Scene bobbingDrop(int bobs)
{
    Scene scene = test::loadData("drops-38.json");
    const Vec3 c = scene.balls[16].center;
    Track track{16, {}};
    for (int k = 0; k <= 2 * bobs; ++k)
        track.keys.push_back(TrackKey{20 * k, k % 2 ? Vec3(c.x(), c.y(), -2.5) : c});
    scene.animation.tracks = {track};
    scene.animation.frames = 40 * bobs + 1;
    return scene;
}

struct Drift {
    double last = 0, largest = 0;
    int frames = 0;
};

Drift drift(const Scene& scene, TargetRule rule)
{
    PreserveOptions o = preserveOptionsOf(scene);
    o.mode = PreserveMode::Global;
    o.target = rule;
    Drift d;
    double first = 0;
    runAnimation(scene, o, [&](const FrameResult& f) {
        if (f.frame == 0)
            first = f.totalVolume;
        d.last = (f.totalVolume - first) / first;
        d.largest = std::max(d.largest, std::abs(d.last));
        ++d.frames;
    });
    return d;
}

// The true volume of a frame's balls: the independent ray oracle's (tests/oracle), to 1e-8.
double referenceVolume(const Scene& scene, const std::vector<BallResult>& balls)
{
    std::vector<Ball> b;
    for (const BallResult& r : balls)
        b.push_back(r.ball);
    return oracle::referenceVolume(oracle::oracleScene(scene.kernel, scene.threshold, b));
}

// The true volume's drift from the first frame's balls to the last's.
double referenceDrift(const Scene& scene, const std::vector<BallResult>& first, const std::vector<BallResult>& last)
{
    const double v0 = referenceVolume(scene, first);
    return (referenceVolume(scene, last) - v0) / v0;
}

struct TrueDrift {
    double leafEdge = 0, latticeDrift = 0, referenceDrift = 0, msPerFrame = 0;
};

// The drift from frame 0 to the last frame in the lattice's measure and against the reference.
TrueDrift trueDrift(const Scene& scene, double latticeRelError, PreserveMode mode)
{
    PreserveOptions o = preserveOptionsOf(scene);
    o.latticeRelError = latticeRelError;
    o.mode = mode;
    o.coefficients = {4, 4, 2, 0.2};
    PreservingAnimation animation(scene, o);
    FrameResult first, last;
    double seconds = 0;
    while (!animation.finished()) {
        last = animation.next();
        if (last.frame == 0)
            first = last;
        else
            seconds += last.seconds;
    }
    TrueDrift d;
    d.leafEdge = animation.leafEdge();
    d.latticeDrift = (last.totalVolume - first.totalVolume) / first.totalVolume;
    d.referenceDrift = referenceDrift(scene, first.balls, last.balls);
    d.msPerFrame = 1000 * seconds / std::max(1, animation.frames() - 1);
    return d;
}

// Scenes up to this many balls get the true drift of their rows: the ray oracle takes seconds on them.
constexpr size_t kOracleBalls = 100;

struct Row {
    std::string scene;
    std::string method;
    int frames = 0;
    long setFrames = 0, solved = 0, evaluations = 0, solvedEvaluations = 0;
    double meanMs = 0, maxMs = 0, cpuMs = 0, drift = 0, leafEdge = 0;
    double trueDrift = NAN; // the last frame's true volume against frame 0's (the ray oracle), when checked
    int unreached = 0;
};

Row measure(const std::string& name, const Scene& scene, SolverMethod method)
{
    PreserveOptions o = preserveOptionsOf(scene);
    o.solver.method = method;
    o.solver.tolerance = 1e-4;
    Row row;
    row.scene = name;
    row.method = toString(method);
    PreservingAnimation animation(scene, o);
    double first = 0, seconds = 0;
    double cpuSeconds = 0;
    std::vector<BallResult> firstBalls, lastBalls;
    while (!animation.finished()) {
        const std::clock_t cpuStart = std::clock(); // all threads' CPU time: what the frame costs on an idle machine
        const FrameResult f = animation.next();
        const double cpu = double(std::clock() - cpuStart) / CLOCKS_PER_SEC;
        lastBalls = f.balls;
        if (f.frame == 0) {
            first = f.totalVolume;
            firstBalls = f.balls;
            continue;
        }
        cpuSeconds += cpu;
        ++row.frames;
        seconds += f.seconds;
        row.maxMs = std::max(row.maxMs, 1000 * f.seconds);
        row.drift = std::max(row.drift, std::abs(f.totalVolume - first) / first);
        for (const SetResult& s : f.sets) {
            ++row.setFrames;
            row.evaluations += s.evaluations;
            if (s.solved) {
                ++row.solved;
                row.solvedEvaluations += s.evaluations;
            }
            row.unreached += s.reached ? 0 : 1;
        }
    }
    row.meanMs = row.frames ? 1000 * seconds / row.frames : 0;
    row.cpuMs = row.frames ? 1000 * cpuSeconds / row.frames : 0;
    row.leafEdge = animation.leafEdge();
    if (scene.balls.size() <= kOracleBalls)
        row.trueDrift = referenceDrift(scene, firstBalls, lastBalls);
    return row;
}

} // namespace

int main(int argc, char** argv)
{
    int threads = 2, blobFrames = 6, cloudFrames = 3;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--threads"))
            threads = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--frames-blob"))
            blobFrames = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--frames-cloud"))
            cloudFrames = std::atoi(argv[i + 1]);
    }
    std::unique_ptr<tbb::global_control> limit;
    if (threads > 0)
        limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(threads));

    const Scene drops = test::loadData("drops-38.json");
    const Scene blob = test::movingBlob(blobFrames);
    const Scene cloud = test::movingCloud(cloudFrames);
    std::printf("tolerance 1e-4, %d thread(s); global mode (the scenes' preserve block), R and q controlled\n",
                threads);
    std::printf(
        "| scene | solver | frames | leaf edge | ms/frame (mean) | ms/frame (max) | CPU ms/frame | solved set-frames | "
        "evaluations per solved set | evaluations per set-frame | largest drift | true drift | missed |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    struct Case {
        std::string name;
        const Scene* scene;
        std::vector<SolverMethod> methods;
    };
    const std::vector<SolverMethod> both{SolverMethod::Bisection, SolverMethod::Illinois};
    // cloud-10k runs the default solver only: bisection's extra volume evaluations are too slow there.
    for (const auto& [name, scene, methods] :
         {Case{"drops-38", &drops, both}, Case{"blob-1000, 10 moving", &blob, both},
          Case{"cloud-10k, 100 moving", &cloud, {SolverMethod::Illinois}}})
        for (SolverMethod m : methods) {
            const Row r = measure(name, *scene, m);
            char truth[32] = "—";
            if (!std::isnan(r.trueDrift))
                std::snprintf(truth, sizeof truth, "%.2g", r.trueDrift);
            std::printf("| %s | %s | %d | %.4g | %.1f | %.1f | %.1f | %ld | %.2f | %.2f | %.2g | %s | %d |\n",
                        r.scene.c_str(), r.method.c_str(), r.frames, r.leafEdge, r.meanMs, r.maxMs, r.cpuMs, r.solved,
                        r.solved ? double(r.solvedEvaluations) / double(r.solved) : 0.0,
                        r.setFrames ? double(r.evaluations) / double(r.setFrames) : 0.0, r.drift, truth, r.unreached);
            std::fflush(stdout);
        }

    std::printf("\ntotal volume drift against frame 0 (global mode, tolerance 1e-4), by target rule\n");
    std::printf("| animation | frames | carried: last | carried: largest | measured: last | measured: largest |\n");
    std::printf("|---|---|---|---|---|---|\n");
    for (const auto& [name, scene] : {std::pair<std::string, Scene>{"drops-38", drops},
                                      std::pair<std::string, Scene>{"ten-merge", test::loadData("ten-merge.json")},
                                      std::pair<std::string, Scene>{"Fig. 3, V4 swings 20 times", swingingV4(20)},
                                      std::pair<std::string, Scene>{"drops-38, a drop bobs 5 times", bobbingDrop(5)}}) {
        const Drift c = drift(scene, TargetRule::Carried), m = drift(scene, TargetRule::Measured);
        std::printf("| %s | %d | %.2g | %.2g | %.2g | %.2g |\n", name.c_str(), c.frames, c.last, c.largest, m.last,
                    m.largest);
        std::fflush(stdout);
    }

    std::printf(
        "\ndrift from frame 0 to the last frame: in the lattice's measure and the true one, against the ray "
        "oracle (tolerance 1e-4, Illinois; lattice rel. error: frame 0's estimate the lattice is chosen at, "
        "by default a sixth of the tolerance; the 2e-3 rows show a lattice twenty times coarser than the tolerance)\n");
    std::printf("| animation | mode | lattice rel. error | leaf edge | ms/frame | drift (lattice) | drift (true) |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    Scene pinch = test::fallingSheet(10, 4, test::sheetColumn(4, 0, 3));
    pinch.preserve.tolerance = 1e-4;
    for (const auto& [name, scene] : {std::pair<std::string, Scene>{"drops-38", drops},
                                      std::pair<std::string, Scene>{"ten-merge", test::loadData("ten-merge.json")},
                                      std::pair<std::string, Scene>{"10 x 4 sheet, pinch-off", pinch}})
        for (PreserveMode mode : {PreserveMode::Global, PreserveMode::Local})
            for (double e : {0.0, 2e-3}) {
                const TrueDrift d = trueDrift(scene, e, mode);
                std::printf("| %s | %s | %s | %.4g | %.1f | %.2g | %.2g |\n", name.c_str(), toString(mode),
                            e > 0 ? "2e-3" : "default (1.7e-5)", d.leafEdge, d.msPerFrame, d.latticeDrift,
                            d.referenceDrift);
                std::fflush(stdout);
            }
    return 0;
}
