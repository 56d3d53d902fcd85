// The balls panel: a capsule's half-axis and each element's type and size are shown beside its centre, R
// and q, in frames that have such elements, and the columns stay out of the way in frames of point balls.
#include "ui_test_support.h"

#include "ui/panels/balls_panel.h"

#include <QTableWidget>

#include <gtest/gtest.h>

namespace mv::ui {
namespace {

FrameSnapshot frameOf(const std::vector<Ball>& balls)
{
    FrameSnapshot s;
    s.balls = balls;
    s.setOf.assign(balls.size(), 0);
    return s;
}

Ball ballAt(const Vec3& c, const Vec3& axis = Vec3::Zero())
{
    Ball b;
    b.center = c;
    b.radius = 1;
    b.density = 1;
    b.axis = axis;
    return b;
}

TEST(BallsPanel, ShowsACapsulesHalfAxisOnlyInFramesWithCapsules)
{
    test::ensureApplication();
    BallsPanel panel;
    QTableWidget* table = panel.table();
    panel.setSnapshot(frameOf({ballAt(Vec3(0, 0, 0), Vec3(1.5, 0, 0)), ballAt(Vec3(3, 0, 0))}));
    EXPECT_FALSE(table->isColumnHidden(BallsPanel::Axis));
    EXPECT_EQ(table->item(0, BallsPanel::Axis)->text(), "1.5, 0, 0");
    EXPECT_EQ(table->item(1, BallsPanel::Axis)->text(), "point");
    EXPECT_FALSE(table->item(0, BallsPanel::Axis)->flags() & Qt::ItemIsEditable);
    // The same table on a frame of point balls.
    panel.setSnapshot(frameOf({ballAt(Vec3(0, 0, 0)), ballAt(Vec3(3, 0, 0))}));
    EXPECT_TRUE(table->isColumnHidden(BallsPanel::Axis));
    EXPECT_TRUE(table->isColumnHidden(BallsPanel::Type));
}

Ball elementAt(Shape shape, const Vec3& c, const Vec3& size, double density = 1)
{
    Ball b = ballAt(c);
    b.shape = shape;
    b.size = size;
    b.density = density;
    return b;
}

// Which row is which element: its type, negative ones marked in their own colour, and its size.
TEST(BallsPanel, ShowsEachElementsTypeAndSizeAndMarksNegativeOnes)
{
    test::ensureApplication();
    BallsPanel panel;
    QTableWidget* table = panel.table();
    Ball negativeBall = ballAt(Vec3(0, 4, 0));
    negativeBall.density = -1.5;
    panel.setSnapshot(frameOf({ballAt(Vec3(0, 0, 0)), ballAt(Vec3(1, 0, 0), Vec3(0.5, 0, 0)),
                               elementAt(Shape::Plane, Vec3(2, 0, 0), Vec3(0.5, 0.25, 0)),
                               elementAt(Shape::Ellipsoid, Vec3(3, 0, 0), Vec3(1.5, 1, 0.5)),
                               elementAt(Shape::Cube, Vec3(4, 0, 0), Vec3(0.5, 0.3, 0.2), -2), negativeBall}));
    EXPECT_FALSE(table->isColumnHidden(BallsPanel::Type));
    const QStringList types{"ball", "capsule", "plane", "ellipsoid", "neg. cube", "neg. ball"};
    const QStringList sizes{"point", "0.5, 0, 0", "0.5, 0.25", "1.5, 1, 0.5", "0.5, 0.3, 0.2", "point"};
    for (int r = 0; r < 6; ++r) {
        EXPECT_EQ(table->item(r, BallsPanel::Type)->text(), types[r]);
        EXPECT_EQ(table->item(r, BallsPanel::Axis)->text(), sizes[r]);
        EXPECT_FALSE(table->item(r, BallsPanel::Type)->flags() & Qt::ItemIsEditable);
        EXPECT_EQ(table->item(r, BallsPanel::Type)->toolTip().contains("carves"), r >= 4);
    }
    EXPECT_EQ(table->horizontalHeaderItem(BallsPanel::Axis)->text(), "half-axis / size");
    EXPECT_NE(table->item(4, BallsPanel::Type)->foreground().color(),
              table->item(3, BallsPanel::Type)->foreground().color());
    EXPECT_EQ(table->item(4, BallsPanel::Density)->text(), "-2");
    // A frame of one negative ball among point balls still says which one carves.
    panel.setSnapshot(frameOf({ballAt(Vec3(0, 0, 0)), negativeBall}));
    EXPECT_FALSE(table->isColumnHidden(BallsPanel::Type));
    EXPECT_EQ(table->item(1, BallsPanel::Type)->text(), "neg. ball");
    EXPECT_EQ(table->item(0, BallsPanel::Type)->text(), "ball");
    EXPECT_TRUE(table->isColumnHidden(BallsPanel::Axis));
}

} // namespace
} // namespace mv::ui

namespace mv::ui {
namespace {

// A large table (past the size that is fitted to every row) widens to the rows in view when a preserved frame
// gives R and q more digits: a drag used to leave them cut to "1…".
TEST(BallsPanel, ALargeTablesColumnsWidenToTheDigitsOfTheRowsInView)
{
    test::ensureApplication();
    BallsPanel panel;
    panel.resize(500, 400);
    panel.show();
    std::vector<Ball> balls(300, ballAt(Vec3::Zero()));
    panel.setSnapshot(frameOf(balls));
    for (Ball& b : balls) {
        b.radius = 1.23456789;
        b.density = 0.987654321;
    }
    panel.setSnapshot(frameOf(balls));
    QTableWidget* table = panel.table();
    const QFontMetrics metrics(table->font());
    for (int column : {BallsPanel::Radius, BallsPanel::Density})
        EXPECT_GE(table->columnWidth(column), metrics.horizontalAdvance(table->item(0, column)->text()))
            << table->item(0, column)->text().toStdString();
}

} // namespace
} // namespace mv::ui
