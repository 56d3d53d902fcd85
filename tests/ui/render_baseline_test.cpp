// `metavol render` against baseline PNGs: the picture the window shows, for three scenes. The tolerance
// allows for another Mesa llvmpipe (antialiasing of lines and text); a failure writes the image beside
// the test binary so a person can look at it.
#include "ui_test_support.h"

#include "scene/scene_io.h"
#include "ui/view/layer.h"
#include "ui/view/offscreen_render.h"

#include <QDir>
#include <QImage>

#include <gtest/gtest.h>

#include <ostream>

namespace mv::ui {
namespace {

struct BaselineCase {
    const char* scene;
    const char* layers;
    int depthLimit;
    const char* baseline;
};

// ctest shows the scene, not the struct's bytes.
void PrintTo(const BaselineCase& c, std::ostream* os)
{
    *os << c.scene << " [" << c.layers << "]";
}

// Pixels that may differ by more than kChannelTolerance in some channel.
constexpr int kChannelTolerance = 48;
constexpr double kMaxDifferingFraction = 0.02;

class RenderBaseline : public ::testing::TestWithParam<BaselineCase> {};

TEST_P(RenderBaseline, MatchesTheBaseline)
{
    test::ensureApplication();
    const BaselineCase& c = GetParam();
    RenderRequest request;
    request.width = 480;
    request.height = 320;
    request.layers = parseLayers(c.layers);
    request.depthLimit = c.depthLimit;
    const std::string out = QDir::current().filePath(QString("render-") + c.baseline).toStdString();
    renderScenePng(readScene(test::dataFile(c.scene).toStdString()), request, out);
    const QImage rendered(QString::fromStdString(out));
    const QImage baseline(QString(METAVOL_BASELINE_DIR) + "/" + c.baseline);
    ASSERT_FALSE(baseline.isNull()) << "missing baseline " << c.baseline << "; the render is " << out;
    const double differing = test::differingFraction(rendered, baseline, kChannelTolerance);
    EXPECT_LE(differing, kMaxDifferingFraction)
        << c.scene << ": " << differing * 100 << "% of the pixels differ; see " << out;
    if (differing <= kMaxDifferingFraction)
        QFile::remove(QString::fromStdString(out));
    // The test can fail: a different picture (another layer set) is far from this baseline.
    RenderRequest other = request;
    other.layers = parseLayers("cube");
    const std::string otherOut = out + ".other.png";
    renderScenePng(readScene(test::dataFile(c.scene).toStdString()), other, otherOut);
    EXPECT_GT(test::differingFraction(QImage(QString::fromStdString(otherOut)), baseline, kChannelTolerance),
              kMaxDifferingFraction);
    QFile::remove(QString::fromStdString(otherOut));
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, RenderBaseline,
    ::testing::Values(BaselineCase{"drops-38.json", "centres,influence,edges,cube,legend", -1, "drops-38.png"},
                      BaselineCase{"fig3-five-balls.json", "centres,edges,octree,cube,legend", 4, "fig3-octree.png"},
                      BaselineCase{"ten-balls-one-point.json", "centres,influence,outside,octree,legend", 3,
                                   "ten-balls-octree.png"}),
    [](const ::testing::TestParamInfo<BaselineCase>& info) {
        std::string name = info.param.baseline;
        name = name.substr(0, name.find('.'));
        for (char& ch : name)
            if (ch == '-')
                ch = '_';
        return name;
    });

} // namespace
} // namespace mv::ui
