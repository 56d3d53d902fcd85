#include "mesh/frame_series_exporter.h"

#include "error.h"
#include "field/kernel.h"
#include "io/atomic_file.h"
#include "mesh/mesh_io.h"
#include "number_text.h"
#include "scene/scene_io.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace mv {

namespace {

// Exact for a double; empty for a value that is not known (NaN).
std::string number(double v)
{
    return std::isnan(v) ? std::string() : exactNumber(v);
}

std::string frameName(int frame, const char* ending)
{
    char buf[48];
    std::snprintf(buf, sizeof buf, "frame_%04d%s", frame, ending);
    return buf;
}

} // namespace

Scene frameScene(const Scene& scene, int frame, const std::vector<Ball>& balls)
{
    Scene s;
    s.name = (scene.name.empty() ? std::string("scene") : scene.name) + ", frame " + std::to_string(frame);
    s.kernel = scene.kernel;
    s.threshold = scene.threshold;
    s.balls = balls;
    s.animation.frames = 1;
    s.preserve = scene.preserve;
    return s;
}

std::string volumesCsvHeader()
{
    return "frame,balls,subdivision_volume,subdivision_lower,subdivision_upper,subdivision_error,volume_cgal,"
           "volume_vtk,relative_difference,allowed_difference,within_expected_error,closed,triangles,surfaces,"
           "graph_components,several_surfaces,cell_edge,extraction_seconds,check_seconds";
}

std::string volumesCsvRow(int frame, size_t balls, const FrameCrossCheck& c)
{
    std::string several;
    for (size_t k = 0; k < c.components.severalSurfaces.size(); ++k)
        several += (k ? ";" : "") + std::to_string(c.components.severalSurfaces[k]);
    std::string row = std::to_string(frame) + "," + std::to_string(balls);
    for (double v : {c.subdivision.volume, c.subdivision.lower, c.subdivision.upper, c.subdivision.error})
        row += "," + number(v);
    row += "," + (c.volumeCgal ? number(*c.volumeCgal) : std::string());
    row += "," + number(c.volumeVtk);
    row += "," + (c.relativeDifference ? number(*c.relativeDifference) : std::string());
    row += "," + number(c.allowedDifference);
    row += std::string(",") + (c.withinExpectedError ? "1" : "0") + "," + (c.closed ? "1" : "0");
    row += "," + std::to_string(c.triangles) + "," + std::to_string(c.components.surfaces) + "," +
           std::to_string(c.components.sets) + "," + several;
    row += "," + number(c.cellEdge) + "," + number(c.extractionSeconds) + "," + number(c.checkSeconds);
    return row;
}

FrameSeriesExporter::FrameSeriesExporter(std::string directory, Scene scene, FrameExportOptions options)
    : directory_(std::move(directory)), scene_(std::move(scene)), options_(options)
{
    std::error_code ec;
    std::filesystem::create_directories(directory_, ec);
    if (ec || !std::filesystem::is_directory(directory_))
        throw IoError("cannot write " + directory_ + ": " + (ec ? ec.message() : std::string("not a directory")));
    csv_ = volumesCsvHeader() + "\n";
    for (const std::string& old : {seriesPath(), csvPath()})
        if (std::filesystem::is_regular_file(old, ec) && !std::filesystem::remove(old, ec))
            throw IoError("cannot remove the earlier series' " + old + ": " + ec.message());
}

std::string FrameSeriesExporter::meshPath(int frame) const
{
    return (std::filesystem::path(directory_) / frameName(frame, ".vtp")).string();
}

std::string FrameSeriesExporter::scenePath(int frame) const
{
    return (std::filesystem::path(directory_) / frameName(frame, ".json")).string();
}

std::string FrameSeriesExporter::seriesPath() const
{
    return (std::filesystem::path(directory_) / "metavol.pvd").string();
}

std::string FrameSeriesExporter::csvPath() const
{
    return (std::filesystem::path(directory_) / "volumes.csv").string();
}

const FrameCrossCheck& FrameSeriesExporter::addPreservedFrame(const FrameResult& frame, double latticeEdge,
                                                              double relativeError)
{
    const std::vector<Ball> balls = adjustedBalls(frame);
    SubdivisionOptions lattice;
    lattice.eps = latticeEdge;
    lattice.leaf = LeafRule::Half; // the leaf rule does not change the bounds: the cheapest serves
    const VolumeResult whole = subdivisionVolume(Field(balls, kernelByName(scene_.kernel), scene_.threshold), lattice);
    return addFrame(frame.frame, balls,
                    SubdivisionVolume{frame.totalVolume, whole.lower, whole.upper, relativeError * frame.totalVolume});
}

const FrameCrossCheck& FrameSeriesExporter::addFrame(int frame, const std::vector<Ball>& balls,
                                                     const SubdivisionVolume& subdivision)
{
    const Field field(balls, kernelByName(scene_.kernel), scene_.threshold);
    const Isosurface surface = extractIsosurface(field, options_.extraction);
    checks_.push_back(crossCheckSurface(field, surface, subdivision));
    frameNumbers_.push_back(frame);

    writeMesh(surface.mesh, meshPath(frame), MeshFormat::Vtp);
    if (options_.sceneJson)
        writeScene(frameScene(scene_, frame, balls), scenePath(frame));

    csv_ += volumesCsvRow(frame, balls.size(), checks_.back()) + "\n";
    ++written_;
    return checks_.back();
}

void FrameSeriesExporter::finish()
{
    std::string pvd = "<?xml version=\"1.0\"?>\n"
                      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                      "  <Collection>\n";
    for (int f : frameNumbers_)
        pvd += "    <DataSet timestep=\"" + std::to_string(f) + "\" group=\"\" part=\"0\" file=\"" +
               frameName(f, ".vtp") + "\"/>\n";
    pvd += "  </Collection>\n</VTKFile>\n";
    // The table before the series: a folder with a .pvd then always has its volumes.csv too.
    writeFileAtomically(csvPath(), csv_);
    writeFileAtomically(seriesPath(), pvd);
}

std::string FrameSeriesExporter::leftBehind() const
{
    if (written_ == 0)
        return "no frame of its own in " + directory_ + ", and no metavol.pvd or volumes.csv";
    const std::string endings = options_.sceneJson ? " (.vtp, .json)" : " (.vtp)";
    const std::string first = frameName(frameNumbers_.front(), "");
    const std::string last = frameName(frameNumbers_[size_t(written_ - 1)], "");
    return (written_ == 1 ? first : first + " to " + last) + endings + " in " + directory_ +
           ", and no metavol.pvd or volumes.csv";
}

} // namespace mv
