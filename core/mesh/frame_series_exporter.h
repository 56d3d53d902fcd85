#pragma once
#include "mesh/frame_cross_check.h"
#include "mesh/isosurface.h"
#include "preserve/animation.h"
#include "scene/scene.h"

#include <string>
#include <vector>

namespace mv {

struct FrameExportOptions {
    IsosurfaceOptions extraction; // resolution 128 cells along the longest axis by default; normals written
    bool sceneJson = true;        // also write each frame's scene (its centres, adjusted R and q) as JSON
    FrameExportOptions() { extraction.normals = true; }
};

// The scene of one frame: its balls (centres, and R and q as adjusted), one frame, no tracks; the kernel, T0 and
// preserve block of the animation's scene. Loading it gives that frame's field.
Scene frameScene(const Scene& scene, int frame, const std::vector<Ball>& balls);

// Writes an animation for ParaView and others, frame by frame, into one folder:
//   frame_NNNN.vtp    the frame's surface (with normals)
//   frame_NNNN.json   the frame's scene (frameScene), when options.sceneJson
//   metavol.pvd       the time series: one DataSet per frame written so far (timestep = frame)
//   volumes.csv       one row per frame: the cross-check (header in volumesCsvHeader)
// Every file is written atomically. The .pvd and the .csv are written last, by finish(), once every frame's
// files exist: a series stopped part way (a full disk, Ctrl+C, a cancelled export) has frame files but no .pvd
// or .csv, so it never looks finished. A .pvd and a .csv left in the folder by an earlier export are removed
// when the exporter starts, since they would list this run's frames among that run's.
class FrameSeriesExporter {
public:
    // Creates the folder if needed; throws IoError when it cannot.
    FrameSeriesExporter(std::string directory, Scene scene, FrameExportOptions options = {});

    // Writes metavol.pvd and volumes.csv for the frames added; call once, after the last frame.
    void finish();
    // What a run that stops before finish() leaves, for its message: "frame_0000 to frame_0003 (.vtp, .json)
    // in DIR, and no metavol.pvd or volumes.csv".
    std::string leftBehind() const;

    // Extracts and cross-checks the frame's surface from its balls, then writes its files.
    const FrameCrossCheck& addFrame(int frame, const std::vector<Ball>& balls, const SubdivisionVolume& subdivision);
    // A frame of a preserved animation, measured by the solver set by set on the lattice of this leaf edge. The
    // solver keeps no enclosure of the whole frame, so one pass over all its balls on that lattice gives it;
    // relativeError is the lattice's estimated relative error (0 when unknown).
    const FrameCrossCheck& addPreservedFrame(const FrameResult& frame, double latticeEdge, double relativeError);

    const std::vector<FrameCrossCheck>& frames() const { return checks_; }
    std::string meshPath(int frame) const;
    std::string scenePath(int frame) const;
    std::string seriesPath() const;
    std::string csvPath() const;

private:
    std::string directory_;
    Scene scene_;
    FrameExportOptions options_;
    std::vector<int> frameNumbers_;
    std::vector<FrameCrossCheck> checks_;
    std::string csv_;
    int written_ = 0; // frames whose files are all written
};

// frame,balls,subdivision_volume,subdivision_lower,subdivision_upper,subdivision_error,volume_cgal,volume_vtk,
// relative_difference,allowed_difference,within_expected_error,closed,triangles,surfaces,graph_components,
// several_surfaces,cell_edge,extraction_seconds,check_seconds
std::string volumesCsvHeader();
// One row for a frame (no newline); an empty field where a value is absent (not closed).
std::string volumesCsvRow(int frame, size_t balls, const FrameCrossCheck& check);

} // namespace mv
