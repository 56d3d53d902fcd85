// Soak: runs a scene's animation for many frames headless, the tracks played forward and back
// (ping-pong) as often as needed, and reports resident memory at the start and the end and the volume drift.
// Not a ctest test: it runs for minutes. Usage: metavol_soak [SCENE] [FRAMES] [THREADS]
// (defaults: data/drops-38.json, 10000, all cores).
#include "preserve/animation.h"
#include "scene/scene_io.h"
#include "wall_clock.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

namespace {

// Resident memory in KiB, from /proc/self/status.
long residentKiB()
{
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmRSS:", 0) == 0)
            return std::stol(line.substr(6));
    return -1;
}

// The scene's tracks mirrored about their last frame and repeated, so that frame t shows the original frame
// u(t) = t mod P, or P - u for the way back, with P = 2 (F - 1). Keys at the mirrored frames reproduce the
// linear interpolation and the holds before the first key and after the last.
mv::Scene pingPong(const mv::Scene& scene, int frames)
{
    mv::Scene out = scene;
    out.animation.frames = frames;
    const int last = scene.animation.frames - 1;
    if (last < 1)
        return out;
    const int period = 2 * last;
    for (mv::Track& track : out.animation.tracks) {
        const std::vector<mv::TrackKey> original = track.keys;
        std::vector<mv::TrackKey> keys;
        for (int start = 0; start - period < frames; start += period) {
            for (const mv::TrackKey& k : original)
                keys.push_back({start + k.frame, k.center});
            for (auto it = original.rbegin(); it != original.rend(); ++it)
                keys.push_back({start + period - it->frame, it->center});
        }
        std::stable_sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.frame < b.frame; });
        track.keys.clear();
        for (const mv::TrackKey& k : keys)
            if (k.frame >= 0 && (track.keys.empty() || k.frame > track.keys.back().frame))
                track.keys.push_back(k);
    }
    return out;
}

} // namespace

int main(int argc, char** argv)
{
    const std::string path = argc > 1 ? argv[1] : std::string(METAVOL_DATA_DIR) + "/drops-38.json";
    const int frames = argc > 2 ? std::stoi(argv[2]) : 10000;
    const int threads = argc > 3 ? std::stoi(argv[3]) : 0;
    std::unique_ptr<tbb::global_control> limit;
    if (threads > 0)
        limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(threads));

    const mv::Scene original = mv::readScene(path);
    const mv::Scene scene = pingPong(original, frames);
    mv::PreserveOptions options = mv::preserveOptionsOf(scene);
    options.frames = frames;
    const auto start = mv::Clock::now();
    mv::PreservingAnimation animation(scene, options);

    double volume0 = 0, target0 = 0, worstDrift = 0, lastVolume = 0;
    long rssStart = 0, rssPeak = 0;
    int missed = 0;
    for (int f = 0; !animation.finished(); ++f) {
        const mv::FrameResult r = animation.next();
        if (f == 0) {
            volume0 = r.totalVolume;
            target0 = r.totalTarget;
        }
        for (const mv::SetResult& s : r.sets)
            missed += s.reached ? 0 : 1;
        lastVolume = r.totalVolume;
        worstDrift = std::max(worstDrift, std::fabs(r.totalVolume - volume0) / volume0);
        // Start is measured once the first period has run, when every cache and pool has its working size.
        if (f == std::min(frames - 1, 2 * (original.animation.frames - 1)))
            rssStart = residentKiB();
        rssPeak = std::max(rssPeak, residentKiB());
        if ((f + 1) % 1000 == 0)
            std::printf("frame %d: volume %.9g, drift %.3g, resident %ld KiB\n", f + 1, r.totalVolume,
                        (r.totalVolume - volume0) / volume0, residentKiB());
    }
    const long rssEnd = residentKiB();
    const double seconds = mv::secondsSince(start);
    std::printf("soak %s: %d frames (ping-pong of %d), %.1f s, %.2f ms per frame\n", path.c_str(), frames,
                original.animation.frames, seconds, 1e3 * seconds / frames);
    std::printf("resident memory: start %ld KiB (after frame %d), end %ld KiB, peak %ld KiB, change %+ld KiB\n",
                rssStart, std::min(frames - 1, 2 * (original.animation.frames - 1)), rssEnd, rssPeak,
                rssEnd - rssStart);
    std::printf("volume: frame 0 %.12g (target %.12g), last frame %.12g; drift %.3g, largest %.3g; %d set-frame(s) "
                "missed the tolerance\n",
                volume0, target0, lastVolume, (lastVolume - volume0) / volume0, worstDrift, missed);
    return 0;
}
