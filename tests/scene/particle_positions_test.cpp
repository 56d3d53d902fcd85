// Particle positions (a simulation's centres at every frame): the .npy reader and writer, the scene model,
// scene files that name them, and edits of the balls they place.
#include "scene/npy_file.h"
#include "scene/scene_edit.h"
#include "scene/scene_io.h"

#include "error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace mv {
namespace {

namespace fs = std::filesystem;

// Positions of `balls` balls over `frames` frames in memory: ball i at (i, frame, 0.5 i).
std::shared_ptr<const ParticlePositions> inMemory(size_t frames, size_t balls)
{
    auto values = std::make_shared<std::vector<double>>();
    for (size_t f = 0; f < frames; ++f)
        for (size_t i = 0; i < balls; ++i)
            values->insert(values->end(), {double(i), double(f), 0.5 * double(i)});
    const double* data = values->data();
    return std::make_shared<const ParticlePositions>(values, data, ParticlePositions::Precision::Float64, frames,
                                                     balls);
}

Scene threeBalls()
{
    Scene s;
    s.balls = {Ball{Vec3(0, 0, 0), 1, 1}, Ball{Vec3(1, 0, 0), 1, 1}, Ball{Vec3(2, 0, 0), 1, 1}};
    return s;
}

class PositionsFiles : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() / ("metavol-positions-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    void write(const std::string& name, const std::string& bytes) const
    {
        std::ofstream(path(name), std::ios::binary) << bytes;
    }
    fs::path dir_;
};

TEST_F(PositionsFiles, WhatIsWrittenReadsBackBitForBit)
{
    const auto p = inMemory(4, 3);
    writePositionsNpy(*p, path("p.npy"), "p.npy");
    const auto back = readPositionsNpy(path("p.npy"));
    ASSERT_EQ(back->frames(), 4u);
    ASSERT_EQ(back->balls(), 3u);
    for (size_t f = 0; f < 4; ++f)
        for (size_t i = 0; i < 3; ++i)
            EXPECT_EQ(back->center(f, i), p->center(f, i));
    EXPECT_EQ(back->file(), path("p.npy"));
}

TEST_F(PositionsFiles, ABadFileIsRefusedWithItsNameAndTheReason)
{
    write("text.npy", "hello, not numpy");
    EXPECT_THROW(
        {
            try {
                readPositionsNpy(path("text.npy"));
            } catch (const InputError& e) {
                EXPECT_EQ(std::string(e.what()), path("text.npy") + ": not a NumPy .npy file (it does not start "
                                                                    "with \\x93NUMPY)");
                throw;
            }
        },
        InputError);
    EXPECT_THROW(readPositionsNpy(path("missing.npy")), InputError);
    // A FIFO nobody writes to is refused at once instead of blocking the reader.
    ASSERT_EQ(::mkfifo(path("fifo.npy").c_str(), 0600), 0);
    EXPECT_THROW(readPositionsNpy(path("fifo.npy")), InputError);
    EXPECT_THROW(readPositionsNpy("/dev/zero"), InputError);
}

TEST(ScenePositions, PlaceEveryBallAtEveryFrameAndHoldPastTheLast)
{
    Scene s = threeBalls();
    s.animation.tracks = {Track{0, {TrackKey{0, Vec3(9, 9, 9)}}}};
    usePositions(s, inMemory(5, 3), "positions");
    EXPECT_EQ(s.animation.frames, 5);
    EXPECT_TRUE(s.animation.tracks.empty());
    EXPECT_EQ(s.ballsAtFrame(2)[1].center, Vec3(1, 2, 0.5));
    EXPECT_EQ(s.ballsAtFrame(9)[2].center, Vec3(2, 4, 1));
}

TEST(ScenePositions, AnotherNumberOfBallsOrABadValueIsRefused)
{
    Scene s = threeBalls();
    try {
        usePositions(s, inMemory(5, 2), "p.npy");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "p.npy: holds 2 balls per frame (shape (5, 2, 3)), the scene has 3");
    }
    auto values = std::make_shared<std::vector<double>>(2 * 3 * 3, 0.0);
    (*values)[(1 * 3 + 2) * 3 + 1] = NAN;
    const double* data = values->data();
    const auto bad =
        std::make_shared<const ParticlePositions>(values, data, ParticlePositions::Precision::Float64, 2, 3);
    try {
        usePositions(s, bad, "positions");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "positions[1, 2, 1]: must be finite");
    }
    EXPECT_EQ(s.animation.positions, nullptr);
}

TEST_F(PositionsFiles, ASceneFileNamesItsPositionsBesideIt)
{
    writePositionsNpy(*inMemory(6, 3), path("drops.npy"), "drops.npy");
    const std::string head = R"({"format": "metavol-scene", "version": 1, "kernel": "murakami", "threshold": 0.25,
        "balls": [{"center": [0, 0, 0], "radius": 1, "density": 1}, {"center": [1, 0, 0], "radius": 1, "density": 1},
                  {"center": [2, 0, 0], "radius": 1, "density": 1}], "animation": )";
    write("s.json", head + R"({"positions": "drops.npy"}})");
    const Scene s = readScene(path("s.json"));
    EXPECT_EQ(s.animation.frames, 6);
    EXPECT_EQ(s.ballsAtFrame(5)[2].center, Vec3(2, 5, 1));
    write("frames.json", head + R"({"positions": "drops.npy", "frames": 7}})");
    EXPECT_THROW(readScene(path("frames.json")), InputError);
    write("tracks.json", head + R"({"positions": "drops.npy", "tracks": []}})");
    EXPECT_THROW(readScene(path("tracks.json")), InputError);
    write("none.json", head + R"({"positions": "nowhere.npy"}})");
    try {
        readScene(path("none.json"));
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("none.json: animation.positions: "), std::string::npos) << e.what();
    }
}

TEST_F(PositionsFiles, PositionsInMemoryAreSavedBesideTheScene)
{
    Scene s = threeBalls();
    usePositions(s, inMemory(4, 3), "positions");
    EXPECT_THROW(sceneToJson(s), InputError);
    writeScene(s, path("kept.json"));
    ASSERT_TRUE(fs::exists(path("kept.positions.npy")));
    const Scene back = readScene(path("kept.json"));
    EXPECT_EQ(back.ballsAtFrame(3)[1].center, s.ballsAtFrame(3)[1].center);
    // A scene read from a file names that file again.
    EXPECT_NE(sceneToJson(back).find(path("kept.positions.npy")), std::string::npos);
}

TEST(ScenePositions, MovingABallShiftsItsCentresAtEveryFrame)
{
    Scene s = threeBalls();
    usePositions(s, inMemory(5, 3), "positions");
    const auto before = s.animation.positions;
    moveBallAtFrame(s, 1, 2, Vec3(1, 2, 3.5));
    EXPECT_EQ(s.ballsAtFrame(2)[1].center, Vec3(1, 2, 3.5));
    EXPECT_EQ(s.ballsAtFrame(4)[1].center, Vec3(1, 4, 3.5));
    EXPECT_EQ(s.ballsAtFrame(4)[0].center, Vec3(0, 4, 0));
    EXPECT_EQ(before->center(2, 1), Vec3(1, 2, 0.5)); // the array other scenes share is left alone
}

} // namespace
} // namespace mv
