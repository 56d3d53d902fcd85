// The matrices panel on a big frame (Sect. 4.1's A): past the dense tables, A is a picture of blocks whose
// size and memory do not grow with N squared, and every edge shows in it.
#include "ui_test_support.h"

#include "ui/panels/matrices_panel.h"

#include <QLabel>
#include <QScrollArea>
#include <QTabWidget>

#include <gtest/gtest.h>

namespace mv::ui {
namespace {

FrameSnapshot chainOf(size_t n)
{
    FrameSnapshot s;
    s.balls.assign(n, Ball{});
    s.graph.balls = n;
    s.graph.neighbours.assign(n, {});
    for (uint32_t i = 0; i + 1 < n; i += 7)
        s.graph.edges.emplace_back(i, i + 1);
    s.graph.edges.emplace_back(0, uint32_t(n - 1)); // the far corner
    s.sets = {{}};
    for (uint32_t i = 0; i < n; ++i)
        s.sets[0].push_back(i);
    s.setOf.assign(n, 0);
    return s;
}

TEST(MatricesPanelSect4_1, ABigFramesAdjacencyIsABoundedPictureOfBlocks)
{
    test::ensureApplication();
    const size_t n = 20'000;
    MatricesPanel panel;
    panel.setFrame(chainOf(n), {4, 4, 2, 1}, nullptr);
    auto* scroll = qobject_cast<QScrollArea*>(panel.tabs()->widget(0));
    ASSERT_NE(scroll, nullptr);
    EXPECT_EQ(panel.tabs()->tabText(0), "A");
    auto* label = qobject_cast<QLabel*>(scroll->widget());
    ASSERT_NE(label, nullptr);
    const QImage image = label->pixmap(Qt::ReturnByValue).toImage();
    EXPECT_LE(image.width(), 1024);
    EXPECT_EQ(image.width(), image.height());
    const int side = image.width();
    const QRgb white = QColor(Qt::white).rgb();
    EXPECT_NE(image.pixel(side - 1, 0), white) << "the edge (0, N - 1) is in the top right block";
    EXPECT_NE(image.pixel(0, side - 1), white) << "and in its mirror";
    EXPECT_EQ(image.pixel(side / 2, side / 4), white) << "far from the chain's diagonal";
    EXPECT_NE(image.pixel(side / 2, side / 2), white) << "on the diagonal";
}

} // namespace
} // namespace mv::ui
