// Exports: each format written with VTK's writer and read back with VTK's reader, the time series
// parsed, the scene of a frame loaded again, the volumes CSV.
#include "test_support.h"

#include "error.h"
#include "field/kernel.h"
#include "io/atomic_file.h"
#include "mesh/frame_series_exporter.h"
#include "mesh/isosurface.h"
#include "mesh/mesh_io.h"
#include "scene/scene_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <sstream>
#include <unistd.h>

namespace mv {
namespace {

namespace fs = std::filesystem;

class TempDir {
public:
    TempDir()
    {
        std::string tmpl = (fs::temp_directory_path() / "metavol-mesh-test-XXXXXX").string();
        path_ = ::mkdtemp(tmpl.data());
    }
    ~TempDir()
    {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

TriangleMesh fig3Mesh(bool normals)
{
    const Field field = test::fieldOf(test::loadData("fig3-five-balls.json"));
    IsosurfaceOptions o;
    o.grid.resolution = 40;
    o.normals = normals;
    return extractIsosurface(field, o).mesh;
}

class RoundTrip : public ::testing::TestWithParam<const char*> {};

// The same points and triangles come back; corner coordinates to float precision (OBJ is text: 1e-5).
TEST_P(RoundTrip, WrittenMeshReadsBackWithVtk)
{
    const TriangleMesh mesh = fig3Mesh(true);
    TempDir dir;
    const std::string path = dir.file(std::string("fig3") + GetParam());
    writeMesh(mesh, path);
    const TriangleMesh back = readMesh(path);
    ASSERT_EQ(back.pointCount(), mesh.pointCount());
    ASSERT_EQ(back.triangleCount(), mesh.triangleCount());
    // Triangles keep their order (STL's reader merges corners, so only positions can be compared, as here).
    const double tolerance = std::string(GetParam()) == ".obj" ? 1e-5 : 0.0;
    for (size_t t = 0; t < mesh.triangleCount(); t += 97)
        for (int k = 0; k < 3; ++k)
            for (int a = 0; a < 3; ++a) {
                const float expected = mesh.points[3 * mesh.triangles[3 * t + k] + a];
                const float got = back.points[3 * back.triangles[3 * t + k] + a];
                ASSERT_NEAR(got, expected, tolerance) << "triangle " << t;
            }
    // No temporary is left beside the file.
    size_t files = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir.path()))
        ++files;
    EXPECT_EQ(files, 1u);
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip, ::testing::Values(".vtp", ".ply", ".obj", ".stl"),
                         [](const auto& info) { return std::string(info.param).substr(1); });

TEST(MeshIo, RefusesUnknownEndingsAndUnwritablePaths)
{
    const TriangleMesh mesh = fig3Mesh(false);
    EXPECT_THROW(meshFormatOf("surface.xyz"), InputError);
    EXPECT_EQ(meshFormatOf("A.VTP"), MeshFormat::Vtp);
    EXPECT_THROW(writeMesh(mesh, "/nonexistent-folder/surface.vtp"), IoError);
    EXPECT_THROW(readMesh("/nonexistent-folder/surface.vtp"), InputError);
    TempDir dir;
    writeFileAtomically(dir.file("bad.vtp"), "not xml");
    EXPECT_THROW(readMesh(dir.file("bad.vtp")), InputError);
}

// The exporter's folder: one .vtp per frame that reads back with the cross-check's counts, a .pvd that lists
// them in order, each frame's scene with its R and q, and one CSV row per frame.
TEST(FrameSeriesExporter, WritesMeshesSeriesScenesAndCsv)
{
    const Scene scene = test::loadData("fig3-animation.json");
    TempDir dir;
    FrameExportOptions options;
    options.extraction.grid.resolution = 32;
    FrameSeriesExporter exporter(dir.file("out"), scene, options);
    const std::vector<int> frames{0, 5, 10};
    for (int frame : frames) {
        std::vector<Ball> balls = scene.ballsAtFrame(frame);
        balls[0].radius *= 1.0 + 0.01 * frame; // as if preservation had adjusted R and q
        balls[0].density *= 1.0 + 0.02 * frame;
        exporter.addFrame(frame, balls, SubdivisionVolume{7.5, 7.0, 8.0, 0.5});
        EXPECT_FALSE(std::filesystem::exists(exporter.seriesPath())) << "a series listed before its last frame";
        EXPECT_FALSE(std::filesystem::exists(exporter.csvPath()));
    }
    ASSERT_EQ(exporter.frames().size(), 3u);
    exporter.finish();

    const std::string pvd = readWholeFile(exporter.seriesPath());
    const std::regex dataset("<DataSet timestep=\"([0-9]+)\" group=\"\" part=\"0\" file=\"([^\"]+)\"/>");
    std::vector<int> listed;
    for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), dataset); it != std::sregex_iterator(); ++it) {
        const int frame = std::stoi((*it)[1]);
        listed.push_back(frame);
        const size_t k = listed.size() - 1;
        const TriangleMesh back = readMesh((dir.path() / "out" / (*it)[2].str()).string());
        EXPECT_EQ(back.pointCount(), exporter.frames()[k].points);
        EXPECT_EQ(back.triangleCount(), exporter.frames()[k].triangles);
    }
    EXPECT_EQ(listed, frames);
    EXPECT_NE(pvd.find("<VTKFile type=\"Collection\""), std::string::npos);

    const Scene frame10 = readScene(exporter.scenePath(10));
    EXPECT_EQ(frame10.animation.frames, 1);
    EXPECT_DOUBLE_EQ(frame10.balls[0].radius, scene.balls[0].radius * 1.1);
    EXPECT_DOUBLE_EQ(frame10.balls[0].density, scene.balls[0].density * 1.2);
    EXPECT_EQ(frame10.balls[3].center, scene.ballsAtFrame(10)[3].center);

    std::istringstream csv(readWholeFile(exporter.csvPath()));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, volumesCsvHeader());
    const size_t columns = size_t(std::count(line.begin(), line.end(), ',')) + 1;
    int rows = 0;
    while (std::getline(csv, line)) {
        EXPECT_EQ(size_t(std::count(line.begin(), line.end(), ',')) + 1, columns) << line;
        EXPECT_EQ(line.substr(0, line.find(',')), std::to_string(frames[size_t(rows)]));
        ++rows;
    }
    EXPECT_EQ(rows, 3);
}

TEST(FrameSeriesExporter, RefusesAFolderItCannotMake)
{
    TempDir dir;
    writeFileAtomically(dir.file("file"), "x");
    EXPECT_THROW(FrameSeriesExporter(dir.file("file/sub"), test::loadData("fig3-five-balls.json")), IoError);
}

} // namespace
} // namespace mv
