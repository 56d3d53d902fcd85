#pragma once
#include "preserve/animation.h"
#include "preserve/volume_drift.h"
#include "scene/scene.h"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>

namespace mv::app {

// What metavol animate reports over the whole run: the total volume's drift, the solver's work, and the sets
// that missed their targets.
struct AnimateTotals {
    double firstTotal = 0, lastTotal = 0, maxDrift = 0, solveSeconds = 0, worstSetError = 0;
    long evaluations = 0, setCount = 0, solvedSets = 0, solvedEvaluations = 0, unreached = 0;

    // Adds a frame, and warns on stderr of each of its sets that cannot reach the target (control: the
    // --control spelling, which the warning names).
    void add(const FrameResult& frame, PreserveMode mode, const std::string& control);
    double driftLast() const { return relativeDrift(firstTotal, lastTotal); }
    double evaluationsPerSolvedSet() const
    {
        return solvedSets > 0 ? double(solvedEvaluations) / double(solvedSets) : 0.0;
    }
};

// What --export wrote, for the report (absent without --export).
struct ExportReport {
    std::string folder;
    size_t frames = 0;
    std::string series;
    long misses = 0; // frames whose mesh volume fell outside the expected error
};

struct AnimateRun {
    const Scene& scene;
    const std::string& scenePath;
    const PreserveOptions& options;
    const PreservingAnimation& animation;
    const AnimateTotals& totals;
    const ExportReport* exported; // nullptr without --export
    double seconds;
};

// The run's JSON object (docs/cli.md, "animate --json").
nlohmann::json animateJson(const AnimateRun& run);
// The run's summary as text.
void printAnimateSummary(const AnimateRun& run, std::ostream& out);

} // namespace mv::app
