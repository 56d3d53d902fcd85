// The section plane through the octree: cells beyond it hidden, cut cells drawn cut,
// the surface clipped with them, inside cells shaded by level, the same section in the criteria window.
#include "ui_test_support.h"

#include "ui/panels/criteria_view.h"
#include "ui/panels/octree_panel.h"
#include "ui/view/palette.h"
#include "ui/view/section_plane.h"
#include "ui/window/export_controller.h"
#include "ui/window/main_window.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QImage>
#include <QSlider>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace mv::ui {
namespace {

TEST(SectionPlane, KeepsTheChosenHalfAndCutsTheBoxesItCrosses)
{
    const Box root{Vec3(0, 0, 0), Vec3(4, 4, 4)};
    SectionPlane s;
    s.axis = 1;
    s.position = 0.5; // y = 2
    Box crossing{Vec3(1, 1, 1), Vec3(2, 3, 2)}, below{Vec3(0, 0, 0), Vec3(1, 1, 1)};
    EXPECT_TRUE(keptPart(s, root, crossing));
    EXPECT_EQ(crossing.lo.y(), 2);
    EXPECT_EQ(crossing.hi.y(), 3);
    EXPECT_FALSE(keptPart(s, root, below));
    s.keepHigh = false;
    Box again{Vec3(1, 1, 1), Vec3(2, 3, 2)};
    EXPECT_TRUE(keptPart(s, root, again));
    EXPECT_EQ(again.hi.y(), 2);
    SectionPlane none;
    Box whole = below;
    EXPECT_TRUE(keptPart(none, root, whole));
    EXPECT_EQ(whole.hi, below.hi);
}

TEST(SectionPlane, InsideCellsAreLighterAsTheyAreCoarser)
{
    const auto lightness = [](const Rgb& c) { return c[0] + c[1] + c[2]; };
    EXPECT_GT(lightness(insideShade(2, 2, 6)), lightness(insideShade(4, 2, 6)));
    EXPECT_GT(lightness(insideShade(4, 2, 6)), lightness(insideShade(6, 2, 6)));
    EXPECT_EQ(insideShade(6, 2, 6), kInsideColour);
}

// Pixels of the blue family of inside cells (any level's shade), against the orange shell and grey background.
double insideFraction(const QImage& image)
{
    long n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            n += c.blue() > c.red() + 40 && c.blue() > c.green() + 15;
        }
    return double(n) / (double(image.width()) * image.height());
}

// Without a section the orange shell of undetermined cells hides the inside cells; with one they show.
TEST(SectionPlane, ShowsTheInsideCellsTheShellHid)
{
    test::ensureApplication();
    MainWindow window;
    window.setQuietErrors(true);
    window.resize(1280, 720);
    window.show();
    ASSERT_TRUE(window.openScene(test::dataFile("fig3-five-balls.json")));
    for (const char* name : {"layer_surface", "layer_influence", "layer_centres", "layer_edges"})
        window.findChild<QAction*>(name)->setChecked(false);
    window.findChild<QAction*>("layer_octree")->setChecked(true);
    QApplication::processEvents();
    const QTemporaryDir pictures;
    const QString out = pictures.filePath("section-");
    ASSERT_TRUE(window.exports().viewScreenshotTo(out + "none.png"));
    auto* panel = window.findChild<OctreePanel*>("octreePanel");
    panel->findChild<QComboBox*>("sectionAxis")->setCurrentText("z");
    panel->findChild<QSlider*>("sectionPosition")->setValue(50);
    QApplication::processEvents();
    ASSERT_TRUE(window.exports().viewScreenshotTo(out + "z.png"));
    const double before = insideFraction(QImage(out + "none.png"));
    const double after = insideFraction(QImage(out + "z.png"));
    EXPECT_GT(after, 2 * before + 0.01) << "inside cells: " << before << " of the view without, " << after << " with";
    EXPECT_EQ(window.view().section().axis, 2);

    // The liquid is clipped with the cells: the surface alone changes too.
    window.findChild<QAction*>("layer_octree")->setChecked(false);
    window.findChild<QAction*>("layer_surface")->setChecked(true);
    QApplication::processEvents();
    ASSERT_TRUE(window.exports().viewScreenshotTo(out + "surface-z.png"));
    panel->findChild<QComboBox*>("sectionAxis")->setCurrentText("none");
    QApplication::processEvents();
    ASSERT_TRUE(window.exports().viewScreenshotTo(out + "surface-none.png"));
    EXPECT_GT(test::differingFraction(QImage(out + "surface-z.png"), QImage(out + "surface-none.png"), 24), 0.02);
}

// Criteria side by side: the main view's section in all three, and the counts per level beside each.
// A section belongs to the scene it was set on: the next scene opens whole, in the view and in the panel.
TEST(SectionPlane, OpeningAnotherSceneRemovesIt)
{
    test::ensureApplication();
    MainWindow window;
    window.setQuietErrors(true);
    ASSERT_TRUE(window.openScene(test::dataFile("fig3-five-balls.json")));
    auto* panel = window.findChild<OctreePanel*>();
    ASSERT_NE(panel, nullptr);
    SectionPlane z;
    z.axis = 2;
    panel->setSection(z);
    QApplication::processEvents();
    ASSERT_TRUE(window.view().section().enabled()); // the test can fail: the panel's section reached the view
    ASSERT_TRUE(window.openScene(test::dataFile("sheet-38.json")));
    EXPECT_FALSE(window.view().section().enabled());
    EXPECT_FALSE(panel->section().enabled());
}

TEST(SectionPlane, CriteriaSideBySideUseTheSameSectionAndListTheLevels)
{
    test::ensureApplication();
    MainWindow window;
    window.setQuietErrors(true);
    window.show();
    ASSERT_TRUE(window.openScene(test::dataFile("fig3-five-balls.json")));
    CriteriaView* criteria = window.showCriteria();
    criteria->resize(1500, 560);
    const QTemporaryDir pictures;
    const QString out = pictures.filePath("section-criteria-");
    ASSERT_TRUE(window.exports().widgetScreenshotTo(criteria, out + "none.png"));
    auto* panel = window.findChild<OctreePanel*>("octreePanel");
    panel->findChild<QComboBox*>("sectionAxis")->setCurrentText("z");
    QApplication::processEvents();
    ASSERT_TRUE(window.exports().widgetScreenshotTo(criteria, out + "z.png"));
    for (size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(criteria->sections()[k].axis, 2) << k;
        const std::string& table = criteria->levelTables()[k];
        EXPECT_EQ(table.rfind("level", 0), 0u) << table;
        EXPECT_GE(std::count(table.begin(), table.end(), '\n'), 5) << table; // levels 0..5 at least
    }
    EXPECT_NE(criteria->levelTables()[0], criteria->levelTables()[2]); // range and tight differ per level
    EXPECT_GT(insideFraction(QImage(out + "z.png")), insideFraction(QImage(out + "none.png")));
}

} // namespace
} // namespace mv::ui
