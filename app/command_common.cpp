#include "command_common.h"

#include "error.h"
#include "field/kernel.h"
#include "scene/scene_io.h"

#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

namespace mv::app {

namespace {

CLI::Validator numberAtLeast(bool allowZero)
{
    return CLI::Validator(
        [allowZero](std::string& input) -> std::string {
            double v = 0;
            if (!CLI::detail::lexical_cast(input, v) || std::isnan(v))
                return "must be a number, got " + input;
            if (allowZero ? !(v >= 0) : !(v > 0))
                return std::string(allowZero ? "must be >= 0" : "must be > 0") + ", got " + input;
            return {};
        },
        allowZero ? "NONNEGATIVE" : "POSITIVE");
}

} // namespace

const CLI::Validator& positiveNumber()
{
    static const CLI::Validator v = numberAtLeast(false);
    return v;
}

const CLI::Validator& nonNegativeNumber()
{
    static const CLI::Validator v = numberAtLeast(true);
    return v;
}

void addSceneArgument(CLI::App& cmd, CommonOptions& o)
{
    cmd.add_option("scene", o.scenePath, "scene file (metavol-scene JSON)")->required();
}

void addFrameOption(CLI::App& cmd, CommonOptions& o)
{
    cmd.add_option("--frame", o.frame, "frame of the scene's animation (keyframed centres, the file's R and q)")
        ->check(nonNegativeNumber());
}

void addThreadsOption(CLI::App& cmd, CommonOptions& o)
{
    cmd.add_option("--threads", o.threads, "worker threads (0: all cores); results do not depend on it")
        ->check(CLI::Range(0, 1024));
}

ThreadLimit::ThreadLimit(int threads)
{
    if (threads > 0)
        control_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(threads));
}

ThreadLimit::~ThreadLimit() = default;

Scene loadScene(const CommonOptions& o)
{
    Scene scene = readScene(o.scenePath);
    if (o.frame >= scene.animation.frames)
        throw InputError("--frame " + std::to_string(o.frame) + ": " + o.scenePath + " has " +
                         std::to_string(scene.animation.frames) + " frame(s), 0 to " +
                         std::to_string(scene.animation.frames - 1));
    return scene;
}

Field fieldAtFrame(const Scene& scene, int frame)
{
    return Field(scene.ballsAtFrame(frame), kernelByName(scene.kernel), scene.threshold);
}

std::string dataDirectory()
{
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        // Installed (PREFIX/bin/metavol beside PREFIX/share/metavol/data), then the build tree (build/bin).
        for (const fs::path& candidate :
             {exe.parent_path() / "../share/metavol/data", exe.parent_path() / "../../data"})
            if (fs::exists(candidate / "default.json", ec))
                return fs::weakly_canonical(candidate, ec).string();
    }
    return METAVOL_DATA_DIR;
}

std::string defaultScenePath()
{
    return dataDirectory() + "/default.json";
}

} // namespace mv::app
