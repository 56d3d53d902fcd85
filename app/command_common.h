#pragma once
#include "error.h"
#include "field/field.h"
#include "number_text.h"
#include "scene/scene.h"

#include <CLI/CLI.hpp>

#include <tbb/global_control.h>

#include <memory>
#include <string>

namespace mv::app {

// What every computing subcommand takes.
struct CommonOptions {
    std::string scenePath;
    int frame = 0;
    int threads = 0; // 0: all cores
    bool json = false;
};

// CLI::PositiveNumber and CLI::NonNegativeNumber print their bounds in full ("not in range 0.000000 to
// 179769313486231570814527423731704356798070567525844996598917476803157260780028538760589558632766878171540458
// 953514382464234321326889464182768467546703537516986049910576551282076245490090389328944075868508455133942304
// 583236903222948165808559332123348274797826204144723168738177180919299881250404026184124858368.000000"); these
// say the rule.
const CLI::Validator& positiveNumber();
const CLI::Validator& nonNegativeNumber();

void addSceneArgument(CLI::App& cmd, CommonOptions& o);
void addFrameOption(CLI::App& cmd, CommonOptions& o);
void addThreadsOption(CLI::App& cmd, CommonOptions& o);

// Caps TBB at --threads while alive.
class ThreadLimit {
public:
    explicit ThreadLimit(int threads);
    ~ThreadLimit();

private:
    std::unique_ptr<tbb::global_control> control_;
};

// Reads the scene (InputError on a bad file) and checks --frame against it.
Scene loadScene(const CommonOptions& o);

// The field of a frame, with the keyframed centres and the file's R and q.
Field fieldAtFrame(const Scene& scene, int frame);

// Runs fn; an input or budget error from the engine, which names no file, is rethrown naming the scene.
template <typename Fn>
auto namingScene(const std::string& scenePath, Fn&& fn)
{
    try {
        return fn();
    } catch (const BudgetRefused& e) {
        throw BudgetRefused(scenePath + ": " + e.what());
    } catch (const BudgetExhausted& e) {
        throw BudgetExhausted(scenePath + ": " + e.what());
    } catch (const InputError& e) {
        throw InputError(scenePath + ": " + e.what());
    }
}

// The bundled scenes: share/metavol/data beside an installed executable, else the source tree's data/.
std::string dataDirectory();
// The bundled default scene, default.json in dataDirectory().
std::string defaultScenePath();

} // namespace mv::app
