// metavol_mesh_bench: extraction and cross-check time per frame (docs/benchmarks.md, "Surfaces"), not run by ctest.
// Usage: metavol_mesh_bench [resolution ...]   (default 64 128 256)
// The cross-check is crossCheckSurface: CGAL (Surface_mesh, is_closed, connected components, PMP::volume),
// vtkMassProperties, the extraction error model (which extracts a second time at twice the cell edge) and the
// surfaces against the metaball graph. Its subdivision volume is not timed here (metavol volume's benchmark is).
#include "test_support.h"

#include "field/kernel.h"
#include "mesh/frame_cross_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    using namespace mv;
    std::vector<int> resolutions;
    for (int k = 1; k < argc; ++k)
        resolutions.push_back(std::atoi(argv[k]));
    if (resolutions.empty())
        resolutions = {64, 128, 256};

    struct Case {
        const char* file;
        std::vector<int> frames;
    };
    // drops-38 over its first, middle and last frame (the sheet, drops leaving it, drops apart).
    const std::vector<Case> cases = {{"drops-38.json", {0, 30, 59}}, {"blob-1000.json", {0}}};

    std::printf("| scene | resolution | grid | triangles | sampling s | contour s | extraction s | cross-check s | "
                "CGAL vs VTK | expected extraction error | narrow-band sampling s | evaluated |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Case& c : cases) {
        const Scene scene = test::loadData(c.file);
        for (int resolution : resolutions) {
            double sample = 0, contour = 0, check = 0, library = 0, expected = 0, band = 0, evaluated = 0;
            size_t triangles = 0;
            bool closed = true;
            std::string grid;
            for (int frame : c.frames) {
                const Field field(scene.ballsAtFrame(frame), kernelByName(scene.kernel), scene.threshold);
                IsosurfaceOptions o;
                o.grid.resolution = resolution;
                const Isosurface s = extractIsosurface(field, o);
                const FrameCrossCheck x = crossCheckSurface(field, s, SubdivisionVolume{});
                o.narrowBand = true;
                const Isosurface b = extractIsosurface(field, o);
                band += b.sampleSeconds;
                evaluated += double(b.evaluations) / double(s.evaluations);
                sample += s.sampleSeconds;
                contour += s.contourSeconds;
                check += x.checkSeconds;
                triangles += x.triangles;
                closed = closed && x.closed;
                if (x.libraryDifference)
                    library = std::max(library, *x.libraryDifference);
                expected = std::max(expected, x.extraction.expected / std::max(1e-300, x.volumeVtk));
                grid = std::to_string(s.grid.cells[0]) + "x" + std::to_string(s.grid.cells[1]) + "x" +
                       std::to_string(s.grid.cells[2]);
            }
            const double n = double(c.frames.size());
            std::printf("| %s | %d | %s | %zu | %.3f | %.3f | %.3f | %.3f | %s %.1e | %.2e | %.3f | %.0f%% |\n", c.file,
                        resolution, grid.c_str(), size_t(double(triangles) / n), sample / n, contour / n,
                        (sample + contour) / n, check / n, closed ? "closed," : "NOT closed,", library, expected,
                        band / n, 100 * evaluated / n);
            std::fflush(stdout);
        }
    }
    return 0;
}
