// The surface cross-check: every volume the core reports against the CGAL volume of the extracted surface,
// and the surfaces against the metaball graph's sets (Sect. 4.1, Figs. 3 and 4).
#include "test_support.h"

#include "field/kernel.h"
#include "mesh/frame_cross_check.h"
#include "volume/octree_volume.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace mv {
namespace {

// Every scene in data/, found when the tests start, so a new scene is checked without a new line here.
std::vector<std::string> dataScenes()
{
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(test::dataPath("")))
        if (entry.path().extension() == ".json")
            names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// The subdivision at a fixed depth, its error bounded by the change from one depth less: the linear leaf rule
// converges at least linearly in the cell edge, so |V_d - V| <= |V_d - V_(d-1)|.
SubdivisionVolume subdivide(const Field& field, int depth)
{
    SubdivisionOptions o;
    o.depth = depth - 1;
    const double coarser = subdivisionVolume(field, o).volume;
    o.depth = depth;
    const VolumeResult r = subdivisionVolume(field, o);
    return subdivisionVolumeOf(r, std::abs(r.volume - coarser));
}

FrameCrossCheck check(const Field& field, int resolution, const SubdivisionVolume& subdivision)
{
    IsosurfaceOptions o;
    o.grid.resolution = resolution;
    return crossCheckSurface(field, extractIsosurface(field, o), subdivision);
}

class DataScene : public ::testing::TestWithParam<std::string> {};

// Every bundled scene, at every frame checked, gives a closed mesh; on it CGAL's and vtkMassProperties' volumes
// agree to 1e-9, and at 128^3 the subdivision volume and the CGAL volume differ by no more than the error models
// allow (extraction: mesh/extraction_error.h; subdivision: depth 9 against depth 8). The allowance is
// not vacuous: the difference is at least half of it, and the extraction's corrected volume agrees with the
// subdivision within the model's residual.
TEST_P(DataScene, ClosedMeshAgreesWithSubdivisionAt128)
{
    const Scene scene = test::loadData(GetParam());
    const int last = scene.animation.frames - 1;
    std::vector<int> frames{0, last / 2, last};
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    for (int frame : frames) {
        const Field field(scene.ballsAtFrame(frame), kernelByName(scene.kernel), scene.threshold);
        const SubdivisionVolume sub = subdivide(field, 9);
        const FrameCrossCheck c = check(field, 128, sub);
        SCOPED_TRACE(GetParam() + " frame " + std::to_string(frame));
        ASSERT_TRUE(c.closed) << c.borderEdges << " border edges, " << c.rejectedTriangles << " rejected";
        ASSERT_TRUE(c.volumeCgal.has_value());
        EXPECT_GT(*c.volumeCgal, 0);
        EXPECT_LE(*c.libraryDifference, 1e-9);
        EXPECT_LE(std::abs(*c.volumeCgal - sub.volume), c.allowedDifference)
            << "CGAL " << *c.volumeCgal << " subdivision " << sub.volume << " +- " << sub.error << " extraction "
            << c.extraction.expected;
        EXPECT_TRUE(c.withinExpectedError);
        EXPECT_GE(std::abs(*c.volumeCgal - sub.volume), 0.5 * c.extraction.expected - sub.error);
        EXPECT_LE(std::abs(c.extraction.correctedVolume - sub.volume), c.extraction.residual + sub.error)
            << "corrected " << c.extraction.correctedVolume;
    }
}

INSTANTIATE_TEST_SUITE_P(Data, DataScene, ::testing::ValuesIn(dataScenes()), [](const auto& info) {
    std::string name = info.param;
    name = name.substr(0, name.find('.'));
    for (char& ch : name)
        if (ch == '-')
            ch = '_';
    return name;
});

// A mesh that is not closed is reported, never measured.
TEST(CrossCheck, OpenMeshIsReportedNotMeasured)
{
    const Field field = test::fieldOf(test::loadData("sphere-murakami.json"));
    IsosurfaceOptions o;
    o.grid.resolution = 24;
    Isosurface s = extractIsosurface(field, o);
    s.mesh.triangles.resize(s.mesh.triangles.size() - 3); // one triangle less: a hole
    const FrameCrossCheck c = crossCheckSurface(field, s, SubdivisionVolume{1.48, 1.4, 1.5, 0.01});
    EXPECT_FALSE(c.closed);
    EXPECT_EQ(c.borderEdges, 3u);
    EXPECT_FALSE(c.volumeCgal.has_value());
    EXPECT_FALSE(c.relativeDifference.has_value());
    EXPECT_FALSE(c.withinExpectedError);
}

// Fig. 3: edges V1-V2, V2-V4, V3-V5 give two sets, and each is one surface.
TEST(SurfaceComponents, Fig3TwoSetsTwoSurfaces)
{
    const Field field = test::fieldOf(test::loadData("fig3-five-balls.json"));
    const FrameCrossCheck c = check(field, 96, SubdivisionVolume{});
    EXPECT_EQ(c.components.sets, 2u);
    EXPECT_EQ(c.components.surfaces, 2u);
    EXPECT_EQ(c.components.surfacesPerSet, (std::vector<uint32_t>{1, 1}));
    EXPECT_TRUE(c.components.severalSurfaces.empty());
    EXPECT_TRUE(c.components.noSurface.empty());
}

// Fig. 4: two balls whose influence spheres overlap (one set, Condition I) while the field between them
// stays below T0 (2 f(0.9) = 0.072 < 0.25), so the set holds two isolated surfaces.
TEST(SurfaceComponents, Fig4OneSetTwoSurfacesIsReported)
{
    const Field field({Ball{Vec3(0, 0, 0), 1.0, 1.0}, Ball{Vec3(1.8, 0, 0), 1.0, 1.0}, Ball{Vec3(0, 5, 0), 1.0, 1.0}},
                      kernelByName("murakami"), 0.25);
    const FrameCrossCheck c = check(field, 96, SubdivisionVolume{});
    EXPECT_EQ(c.components.sets, 2u);
    EXPECT_EQ(c.components.surfaces, 3u);
    EXPECT_EQ(c.components.surfacesPerSet, (std::vector<uint32_t>{2, 1}));
    EXPECT_EQ(c.components.severalSurfaces, (std::vector<uint32_t>{0}));
    EXPECT_EQ(c.components.surfaceSet.size(), 3u);
}

// A set whose balls cannot pass T0 has no surface, and that is reported too.
TEST(SurfaceComponents, WeakSetHasNoSurface)
{
    const Field field({Ball{Vec3(0, 0, 0), 1.0, 1.0}, Ball{Vec3(4, 0, 0), 1.0, 0.2}}, kernelByName("murakami"), 0.25);
    const FrameCrossCheck c = check(field, 64, SubdivisionVolume{});
    EXPECT_EQ(c.components.sets, 2u);
    EXPECT_EQ(c.components.surfaces, 1u);
    EXPECT_EQ(c.components.noSurface, (std::vector<uint32_t>{1}));
}

} // namespace
} // namespace mv
