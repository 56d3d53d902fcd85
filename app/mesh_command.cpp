// metavol mesh: the isosurface of one frame, written for other programs, with the cross-check of its volume
// against the subdivision's. Built only with the mesh module (VTK, CGAL).
#ifdef METAVOL_WITH_MESH
#include "command_common.h"
#include "commands.h"
#include "metered_job.h"

#include "error.h"
#include "mesh/extraction_cost.h"
#include "mesh/frame_cross_check.h"
#include "mesh/frame_series_exporter.h"
#include "mesh/mesh_io.h"
#include "scene/scene_io.h"
#include "volume/error_control.h"
#include "wall_clock.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>

namespace mv::app {

namespace {

struct MeshOptions {
    CommonOptions common;
    int resolution = 128; // cells along the grid's longest axis
    double cellEdge = 0;  // > 0: instead of --resolution
    std::string outPath;
    std::string scenePath;  // the frame's scene JSON, when given
    double relError = 1e-4; // the subdivision's target
    bool normals = true;
    bool narrowBand = false;
    double memoryBudgetMb = double(kDefaultMeshMemoryBudget) / 1e6;
    double termBudget = double(kDefaultTermBudget);
    bool quiet = false;
};

nlohmann::json optionalNumber(const std::optional<double>& v)
{
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

std::string indexList(const std::vector<uint32_t>& ids)
{
    std::string s;
    for (size_t k = 0; k < ids.size(); ++k)
        s += (k ? ", " : "") + std::to_string(ids[k]);
    return s;
}

nlohmann::json resultJson(const FrameCrossCheck& c, const Isosurface& surface, const MeshOptions& o,
                          double subdivisionSeconds)
{
    nlohmann::json j;
    j["subdivision"] = {{"volume", c.subdivision.volume},
                        {"lower", c.subdivision.lower},
                        {"upper", c.subdivision.upper},
                        {"error", c.subdivision.error},
                        {"seconds", subdivisionSeconds}};
    j["mesh"] = {{"triangles", c.triangles},
                 {"points", c.points},
                 {"closed", c.closed},
                 {"components", c.components.surfaces},
                 {"volume_vtk", c.volumeVtk},
                 {"volume_cgal", optionalNumber(c.volumeCgal)},
                 {"area", c.area},
                 {"border_edges", c.borderEdges},
                 {"rejected_triangles", c.rejectedTriangles},
                 {"cell_edge", c.cellEdge},
                 {"cells", {surface.grid.cells[0], surface.grid.cells[1], surface.grid.cells[2]}},
                 {"evaluations", surface.evaluations},
                 {"file", o.outPath},
                 {"extraction_seconds", c.extractionSeconds},
                 {"check_seconds", c.checkSeconds}};
    j["relative_difference"] = optionalNumber(c.relativeDifference);
    j["library_difference"] = optionalNumber(c.libraryDifference);
    j["extraction_error"] = {{"signed_estimate", c.extraction.signedEstimate},
                             {"chord", c.extraction.chord},
                             {"corner", c.extraction.corner},
                             {"residual", c.extraction.residual},
                             {"expected", c.extraction.expected},
                             {"corrected_volume", c.extraction.correctedVolume}};
    j["allowed_difference"] = c.allowedDifference;
    j["within_expected_error"] = c.withinExpectedError;
    j["graph"] = {{"components", c.components.sets},
                  {"surfaces_per_component", c.components.surfacesPerSet},
                  {"several_surfaces", c.components.severalSurfaces},
                  {"no_surface", c.components.noSurface}};
    return j;
}

void printSummary(const Scene& scene, const FrameCrossCheck& c, const Isosurface& surface, const MeshOptions& o)
{
    std::cout << "scene " << o.common.scenePath << ": " << scene.balls.size() << " balls, frame " << o.common.frame
              << "\n";
    std::cout << "mesh " << o.outPath << ": " << c.triangles << " triangles, " << c.points << " points, grid "
              << surface.grid.cells[0] << " x " << surface.grid.cells[1] << " x " << surface.grid.cells[2]
              << " cells of " << human(c.cellEdge) << "; " << (c.closed ? "closed" : "NOT closed") << ", "
              << c.components.surfaces << " surface(s)\n";
    std::cout << "subdivision volume " << human(c.subdivision.volume) << " (+- " << human(c.subdivision.error)
              << "; encloses " << human(c.subdivision.lower) << " <= V <= " << human(c.subdivision.upper) << ")\n";
    if (c.volumeCgal)
        std::cout << "mesh volume: CGAL " << human(*c.volumeCgal) << ", vtkMassProperties " << human(c.volumeVtk)
                  << " (libraries differ by " << human(*c.libraryDifference) << " relative)\n";
    else
        std::cout << "mesh volume: not measured, the mesh is not closed (" << c.borderEdges << " border edges, "
                  << c.rejectedTriangles << " non-manifold triangles)\n";
    if (c.relativeDifference)
        std::cout << "relative difference " << human(*c.relativeDifference) << "; expected extraction error "
                  << human(c.extraction.expected) << " ("
                  << human(c.extraction.expected / std::max(1e-300, c.volumeVtk))
                  << " relative), corrected mesh volume " << human(c.extraction.correctedVolume) << ": "
                  << (c.withinExpectedError ? "within" : "NOT within") << " the expected error\n";
    std::cout << c.components.sets << " graph component(s) (Sect. 4.1), " << c.components.surfaces << " surface(s)";
    if (!c.components.severalSurfaces.empty())
        std::cout << "; component(s) " << indexList(c.components.severalSurfaces)
                  << " hold several isolated surfaces (Fig. 4)";
    if (!c.components.noSurface.empty())
        std::cout << "; component(s) " << indexList(c.components.noSurface) << " hold no surface (F <= 0 there)";
    std::cout << "\n";
    std::cout << "times: extraction " << human(c.extractionSeconds) << " s, cross-check " << human(c.checkSeconds)
              << " s\n";
}

int run(MeshOptions& o)
{
    const MeshFormat format = meshFormatOf(o.outPath); // a bad ending is refused before any work
    ThreadLimit limit(o.common.threads);
    const Scene scene = loadScene(o.common); // before the job: its progress counts kernel terms, not parsing
    MeteredJob job(o.termBudget, "mesh", o.quiet);
    const Field field = fieldAtFrame(scene, o.common.frame);

    IsosurfaceOptions iso;
    iso.grid.resolution = o.resolution;
    iso.grid.cellEdge = o.cellEdge;
    iso.grid.memoryBudget = uint64_t(o.memoryBudgetMb * 1e6);
    iso.normals = o.normals;
    iso.narrowBand = o.narrowBand;
    // The grid is refused before the subdivision runs: past the memory budget, outside what a mesh file's
    // floats hold, or past the work budget (the extraction's terms are known up front, the subdivision's not).
    const SampleGrid grid = sampleGrid(field.bounds(), iso.grid);
    checkFloatRange(grid, o.common.scenePath);
    const double extractionTerms = predictExtractionTerms(field, grid);
    job.meter.refuseIfPredictedOver(extractionTerms, "the extraction on a grid of " + std::to_string(grid.cells[0]) +
                                                         " x " + std::to_string(grid.cells[1]) + " x " +
                                                         std::to_string(grid.cells[2]) + " cells");

    const auto start = Clock::now();
    ErrorControlOptions control;
    control.relError = o.relError;
    SubdivisionOptions subdivision;
    subdivision.meter = &job.meter;
    const ControlledVolume v =
        namingScene(o.common.scenePath, [&] { return refineToRelativeError(field, subdivision, control); });
    job.meter.refuseIfPredictedOver(extractionTerms, "the extraction after the subdivision");
    job.meter.setExpected(double(job.meter.terms()) + extractionTerms);
    if (!v.converged && !o.quiet)
        std::cerr << "metavol mesh: warning: " << o.common.scenePath
                  << ": the subdivision stopped short of --rel-error " << human(o.relError) << ": " << v.stopReason
                  << "\n";
    const SubdivisionVolume sub{v.estimate.volume, v.estimate.lower, v.estimate.upper, v.estimate.estimatedError};
    const double subdivisionSeconds = secondsSince(start);

    const Isosurface surface = extractIsosurface(field, iso);
    job.meter.add(uint64_t(extractionTerms));
    job.meter.throwIfStopped(); // Ctrl+C during the extraction: nothing is written
    const FrameCrossCheck c = crossCheckSurface(field, surface, sub);
    // Two outputs that change together: a failed run leaves both as they were.
    std::vector<FileToWrite> outputs{meshFile(surface.mesh, o.outPath, format)};
    if (!o.scenePath.empty())
        outputs.push_back(fileWithContent(o.scenePath, sceneToJson(frameScene(scene, o.common.frame, field.balls()))));
    writeFilesTogether(outputs);

    if (!o.quiet) {
        if (!c.closed)
            std::cerr << "metavol mesh: warning: " << o.outPath << ": the mesh is not closed (" << c.borderEdges
                      << " border edges, " << c.rejectedTriangles
                      << " non-manifold triangles); its volume is not measured\n";
        else if (!c.withinExpectedError)
            std::cerr << "metavol mesh: warning: " << o.common.scenePath << " frame " << o.common.frame
                      << ": the mesh volume " << human(*c.volumeCgal) << " and the subdivision volume "
                      << human(sub.volume) << " differ by " << human(std::abs(*c.volumeCgal - sub.volume))
                      << ", more than the " << human(c.allowedDifference) << " the error models allow\n";
    }
    if (o.common.json)
        std::cout << resultJson(c, surface, o, subdivisionSeconds).dump(2) << "\n";
    else
        printSummary(scene, c, surface, o);
    return 0;
}

} // namespace

Action addMeshCommand(CLI::App& app)
{
    auto o = std::make_shared<MeshOptions>();
    CLI::App* cmd = app.add_subcommand(
        "mesh", "the isosurface of a frame (.vtp, .ply, .obj or .stl), its volume cross-checked with CGAL and VTK");
    addSceneArgument(*cmd, o->common);
    addFrameOption(*cmd, o->common);
    cmd->add_option("--resolution", o->resolution,
                    "cells along the longest axis of the sampled grid, which pads the influence spheres' bounds by "
                    "one cell on every side so the surface is closed")
        ->check(CLI::Range(4, 4096))
        ->capture_default_str();
    cmd->add_option("--cell-edge", o->cellEdge, "the grid's cell edge in scene units, instead of --resolution")
        ->check(positiveNumber())
        ->excludes(cmd->get_option("--resolution"));
    cmd->add_option("--out", o->outPath, "the mesh file; its ending (.vtp, .ply, .obj, .stl) picks the format")
        ->required();
    cmd->add_option("--scene-out", o->scenePath, "also write the frame's scene (its centres, R and q) as JSON");
    cmd->add_option("--rel-error", o->relError,
                    "the subdivision's target relative error (metavol volume --rel-error); its error for the "
                    "cross-check is the larger of the error control's estimate and the last depth's change")
        ->check(positiveNumber())
        ->capture_default_str();
    cmd->add_flag("--normals,!--no-normals", o->normals, "write unit normals -grad F / |grad F| (default on)");
    cmd->add_flag("--narrow-band", o->narrowBand,
                  "evaluate F only in blocks of 4^3 cells the tight inclusion (Sect. 3.2) cannot certify: the same "
                  "mesh from 20 to 40% of the evaluations");
    cmd->add_option("--memory-budget", o->memoryBudgetMb, "refuse a grid that needs more memory than this (MB)")
        ->check(positiveNumber())
        ->capture_default_str();
    addTermBudgetOption(*cmd, o->termBudget);
    addThreadsOption(*cmd, o->common);
    cmd->add_flag("--json", o->common.json,
                  "print the result as JSON: subdivision{volume,lower,upper}, mesh{triangles,closed,components,"
                  "volume_vtk,volume_cgal (null when not closed)}, relative_difference = |CGAL - subdivision| / "
                  "subdivision; the expected extraction error is |S| + |C_h - C_2h| with S the chord and corner "
                  "terms of mesh/extraction_error.h and C the mesh volume corrected by S");
    cmd->add_flag("--quiet", o->quiet, "no warnings on stderr");
    cmd->footer("The cross-check: the mesh is closed (CGAL::is_closed) or its volume is not measured; CGAL's "
                "PMP::volume and vtkMassProperties measure it; the difference from the subdivision volume is "
                "within the expected error when it is at most the extraction's expected error plus the "
                "subdivision's error.");
    return [o] { return run(*o); };
}

} // namespace mv::app
#endif // METAVOL_WITH_MESH
