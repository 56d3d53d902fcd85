// The panels explain themselves and fit a narrow dock: every parameter's name has a tooltip, and the octree
// table's headers are never cut.
#include "ui_test_support.h"

#include "ui/panels/octree_panel.h"
#include "ui/panels/parameters_panel.h"

#include <QApplication>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QStyle>
#include <QTableWidget>

#include <gtest/gtest.h>

namespace mv::ui {
namespace {

TEST(ParametersPanel, EveryParametersNameSaysWhatItIsOnHover)
{
    test::ensureApplication();
    ParametersPanel panel;
    auto* form = panel.findChild<QFormLayout*>();
    ASSERT_NE(form, nullptr);
    int named = 0;
    for (int row = 0; row < form->rowCount(); ++row) {
        QLayoutItem* field = form->itemAt(row, QFormLayout::FieldRole);
        QLayoutItem* label = form->itemAt(row, QFormLayout::LabelRole);
        if (!field || !label || !label->widget())
            continue; // a section's heading spans the row
        ++named;
        EXPECT_FALSE(label->widget()->toolTip().isEmpty())
            << qobject_cast<QLabel*>(label->widget())->text().toStdString();
        EXPECT_EQ(label->widget()->toolTip(), field->widget()->toolTip());
    }
    EXPECT_GE(named, 10);
}

TEST(OctreePanel, TheTablesHeadersFitANarrowDock)
{
    test::ensureApplication();
    OctreePanel panel;
    panel.resize(260, 400);
    panel.show();
    QApplication::processEvents();
    auto* table = panel.findChild<QTableWidget*>();
    ASSERT_NE(table, nullptr);
    const QHeaderView* header = table->horizontalHeader();
    for (int c = 0; c < table->columnCount(); ++c) {
        const QString text = table->horizontalHeaderItem(c)->text();
        const int needed =
            header->fontMetrics().horizontalAdvance(text) + 2 * header->style()->pixelMetric(QStyle::PM_HeaderMargin);
        EXPECT_LE(needed, header->sectionSize(c)) << text.toStdString();
        EXPECT_FALSE(table->horizontalHeaderItem(c)->toolTip().isEmpty()) << text.toStdString();
    }
}

} // namespace
} // namespace mv::ui
