#include "ui/frame/compute_snapshot.h"

#include "error.h"
#include "field/field.h"
#include "field/kernel.h"
#include "number_text.h"
#include "volume/error_control.h"
#include "wall_clock.h"

#include "mesh/cgal_mesh_check.h"
#include "mesh/extraction_cost.h"
#include "mesh/extraction_error.h"
#include "mesh/isosurface.h"
#include "ui/frame/frame_budget.h"
#include "ui/frame/view_parameters.h"

#include <algorithm>
#include <chrono>

namespace mv::ui {

namespace {

void addNotice(FrameSnapshot& s, const std::string& line)
{
    s.notice += (s.notice.empty() ? "" : "\n") + line;
}

// Why a part of the frame stopped, in the window's words: Cancel, or the frame's budget and what goes further.
std::string stopText(const Error& e, const WorkMeter& meter, const char* further)
{
    if (dynamic_cast<const Interrupted*>(&e))
        return "stopped by Cancel";
    if (dynamic_cast<const BudgetRefused*>(&e) || meter.terms() <= meter.budget())
        return e.what(); // refused before any work, or a cell budget: its message has the figure
    return "past the window's frame budget of " + human(double(meter.budget())) + " kernel terms for it (" +
           human(double(meter.terms())) + " summed); " + further + " goes further";
}

void computeGraph(FrameSnapshot& s)
{
    try {
        s.graph = buildMetaballGraph(s.balls);
        s.sets = connectedComponents(s.graph);
    } catch (const BudgetRefused& e) {
        // Too many overlaps to draw (thousands of coincident balls): the frame goes on without edges, with
        // its sets found without storing any, and says why.
        s.graph.balls = s.balls.size();
        s.graph.neighbours.assign(s.balls.size(), {});
        s.sets = connectedComponents(s.balls);
        addNotice(s, std::string("graph edges not drawn: ") + e.what());
    }
    s.setOf = setIndex(s.sets, s.balls.size());
}

void computePicture(FrameSnapshot& s, const Field& field, const ViewParameters& parameters, WorkMeter* meter)
{
    SubdivisionOptions recorded =
        pictureOptions(parameters.subdivision, parameters.recordOctree, parameters.maxRecordedDepth);
    s.leaf = recorded.leaf;
    recorded.meter = meter;
    OctreePicture picture;
    // Past the budget or on Cancel: the root cube alone, which the outline and the camera need.
    const auto rootOnly = [&](const Error& e) {
        picture = recordPicture(field, pictureOptions(parameters.subdivision, false, 0), parameters.maxRecordedCells);
        addNotice(s, "octree cells not drawn: " + stopText(e, *meter, "a smaller octree depth limit"));
    };
    try {
        picture = recordPicture(field, recorded, parameters.maxRecordedCells);
    } catch (const BudgetExhausted& e) {
        rootOnly(e);
    } catch (const Interrupted& e) {
        rootOnly(e);
    }
    s.octree = std::move(picture.octree);
    s.octreeRoot = picture.root;
    s.levels = std::move(picture.levels);
}

void computeVolume(FrameSnapshot& s, const Field& field, const ViewParameters& parameters, WorkMeter* meter)
{
    SubdivisionOptions options = parameters.subdivision;
    options.meter = meter;
    const auto unknown = [&](const Error& e) {
        s.volumeKnown = false;
        addNotice(s, "volume not computed: " + stopText(e, *meter, "metavol volume with --term-budget"));
    };
    try {
        const ReportedVolume reported = reportedVolume(field, options, parameters.relError);
        s.volume = reported.result;
        s.estimatedError = reported.estimatedError;
        if (!reported.converged)
            addNotice(s, "volume not converged: " + reported.stopReason);
    } catch (const BudgetExhausted& e) {
        unknown(e);
    } catch (const BudgetRefused& e) {
        unknown(e);
    } catch (const Interrupted& e) {
        unknown(e);
    }
}

void computeSurface(FrameSnapshot& s, const Field& field, const ViewParameters& parameters, WorkMeter* meter)
{
    const auto start = Clock::now();
    IsosurfaceOptions options;
    options.grid.resolution = std::max(8, parameters.meshResolution);
    options.normals = true;
    if (meter) {
        const SampleGrid grid = sampleGrid(field.bounds(), options.grid);
        const double terms = predictExtractionTerms(field, grid);
        if (meter->stopRequested()) {
            addNotice(s, "isosurface not drawn: stopped by Cancel");
            return;
        }
        if (terms > double(meter->budget())) {
            addNotice(s, "isosurface not drawn: it would sum about " + human(terms) +
                             " kernel terms, past the window's frame budget of " + human(double(meter->budget())) +
                             "; a coarser mesh resolution, or metavol mesh with --term-budget, goes further");
            return;
        }
    }
    Isosurface iso = extractIsosurface(field, options);
    if (parameters.checkMesh) {
        s.cgalVolume = cgalMeshCheck(iso.mesh).volume;
        if (s.cgalVolume)
            s.meshError = extractionError(field, iso, *s.cgalVolume).expected;
    }
    s.surface = std::move(iso.mesh);
    s.hasSurface = true;
    s.surfaceSeconds = secondsSince(start);
}

} // namespace

FrameSnapshot computeSnapshot(const Scene& scene, int frame, const ViewParameters& parameters,
                              const std::vector<Ball>* balls, FrameBudget* budget)
{
    const auto start = Clock::now();
    const auto stage = [&](FrameBudget::Stage st) {
        if (budget)
            budget->stage = st;
    };
    FrameSnapshot s;
    s.frame = std::clamp(frame, 0, std::max(0, scene.animation.frames - 1));
    s.balls = balls ? *balls : scene.ballsAtFrame(s.frame);
    computeGraph(s);
    const Field field(s.balls, kernelByName(scene.kernel), scene.threshold);
    stage(FrameBudget::Stage::Picture);
    computePicture(s, field, parameters, budget ? &budget->picture : nullptr);
    stage(FrameBudget::Stage::Volume);
    if (parameters.measureVolume)
        computeVolume(s, field, parameters, budget ? &budget->volume : nullptr);
    else
        s.volumeKnown = false;
    stage(FrameBudget::Stage::Surface);
    if (parameters.surface && !s.balls.empty())
        computeSurface(s, field, parameters, budget ? &budget->surface : nullptr);
    s.seconds = secondsSince(start);
    return s;
}

} // namespace mv::ui
