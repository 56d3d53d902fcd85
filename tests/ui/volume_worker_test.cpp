// The window's volume (VolumeWorker): the command line's certified measurement of the same balls, bit for bit,
// its passes reported on the way, and a stale start's reports never arriving.
#include "ui_test_support.h"

#include "field/field.h"
#include "field/kernel.h"
#include "scene/scene_io.h"
#include "ui/frame/volume_worker.h"
#include "volume/error_control.h"

#include <gtest/gtest.h>

#include <vector>

namespace mv::ui {
namespace {

TEST(VolumeWorker, GivesTheCommandLinesCertifiedVolumeAndItsPassesOnTheWay)
{
    test::ensureApplication();
    const Scene scene = readScene(test::dataFile("fig3-five-balls.json").toStdString());
    VolumeWorker worker;
    std::vector<CertifiedVolume> reports;
    QObject::connect(&worker, &VolumeWorker::refined, [&](const CertifiedVolume& v) { reports.push_back(v); });
    worker.start(scene.balls, scene.kernel, scene.threshold, SubdivisionOptions{}, 1e-3);
    ASSERT_TRUE(test::waitUntil([&] { return !reports.empty() && reports.back().done; }, 60000));
    const CertifiedVolume& last = reports.back();
    EXPECT_TRUE(last.certified);
    EXPECT_GE(reports.size(), 2u); // a pass on the way, then the last
    ErrorControlOptions control;
    control.relError = 1e-3;
    control.certified = true;
    const ControlledVolume cli =
        refineToRelativeError(Field(scene.balls, kernelByName(scene.kernel), scene.threshold), {}, control);
    EXPECT_EQ(last.volume, cli.estimate.volume);
    EXPECT_EQ(last.lower, cli.estimate.lower);
    EXPECT_EQ(last.upper, cli.estimate.upper);
    EXPECT_EQ(last.depth, cli.result.depth);
    EXPECT_LE(last.halfWidth(), 1e-3);
}

TEST(VolumeWorker, ANewStartDropsTheReportsOfTheOldOne)
{
    test::ensureApplication();
    const Scene scene = readScene(test::dataFile("fig3-five-balls.json").toStdString());
    VolumeWorker worker;
    std::vector<CertifiedVolume> reports;
    QObject::connect(&worker, &VolumeWorker::refined, [&](const CertifiedVolume& v) { reports.push_back(v); });
    worker.start(scene.balls, scene.kernel, scene.threshold, SubdivisionOptions{}, 1e-4);
    std::vector<Ball> one{scene.balls.front()};
    worker.start(one, scene.kernel, scene.threshold, SubdivisionOptions{}, 1e-3);
    ASSERT_TRUE(test::waitUntil([&] { return !reports.empty() && reports.back().done; }, 60000));
    for (const CertifiedVolume& v : reports)
        EXPECT_EQ(v.relError, 1e-3) << "a report of the first start arrived";
}

} // namespace
} // namespace mv::ui
