// metavol_mesh_bench: extraction and cross-check time per frame (issue 4's benchmark table), not run by ctest.
// Usage: metavol_mesh_bench [resolution ...]   (default 64 128 256)
#include "test_support.h"

#include "mesh/cgal_mesh_check.h"
#include "mesh/isosurface.h"
#include "mesh/mass_properties.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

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
    // drops-38 over its first, middle and last frame: the sheet, drops leaving it, drops apart.
    const std::vector<Case> cases = {{"drops-38.json", {0, 30, 59}}, {"blob-1000.json", {0}}};

    std::printf("| scene | resolution | cells | triangles | sample s | contour s | extraction s | CGAL check s | "
                "vtkMassProperties s | cross-check s | closed | rel. difference |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Case& c : cases) {
        const Scene scene = test::loadData(c.file);
        for (int resolution : resolutions) {
            double sample = 0, contour = 0, cgal = 0, mass = 0, relDiff = 0;
            size_t triangles = 0;
            bool closed = true;
            std::string cells;
            for (int frame : c.frames) {
                const Field field(scene.ballsAtFrame(frame), kernelByName(scene.kernel), scene.threshold);
                IsosurfaceOptions o;
                o.grid.resolution = resolution;
                const Isosurface s = extractIsosurface(field, o);
                sample += s.sampleSeconds;
                contour += s.contourSeconds;
                triangles += s.mesh.triangleCount();
                cells = std::to_string(s.grid.cells[0]) + "x" + std::to_string(s.grid.cells[1]) + "x" +
                        std::to_string(s.grid.cells[2]);
                auto start = std::chrono::steady_clock::now();
                const CgalMeshCheck check = cgalMeshCheck(s.mesh);
                cgal += secondsSince(start);
                start = std::chrono::steady_clock::now();
                const MassProperties m = massProperties(s.mesh);
                mass += secondsSince(start);
                closed = closed && check.closed;
                if (check.volume)
                    relDiff = std::max(relDiff, std::abs(*check.volume - m.volume) / std::max(m.volume, 1e-300));
            }
            const double n = double(c.frames.size());
            std::printf("| %s | %d | %s | %zu | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %s | %.1e |\n", c.file,
                        resolution, cells.c_str(), size_t(double(triangles) / n), sample / n, contour / n,
                        (sample + contour) / n, cgal / n, mass / n, (cgal + mass) / n, closed ? "yes" : "NO",
                        relDiff);
            std::fflush(stdout);
        }
    }
    return 0;
}
