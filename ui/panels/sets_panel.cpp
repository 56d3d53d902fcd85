#include "ui/panels/sets_panel.h"

#include "ui/view/palette.h"

#include <QListWidget>
#include <QPixmap>
#include <QVBoxLayout>

namespace mv::ui {

SetsPanel::SetsPanel(QWidget* parent) : QWidget(parent), list_(new QListWidget(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(list_);
    list_->setWordWrap(true);
    connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
        if (row >= 0 && size_t(row) < sets_.size() && !sets_[size_t(row)].empty())
            emit ballSelected(int(sets_[size_t(row)].front()));
    });
}

void SetsPanel::setSnapshot(const FrameSnapshot& snapshot)
{
    if (snapshot.sets == sets_)
        return;
    sets_ = snapshot.sets;
    const QSignalBlocker block(list_);
    list_->clear();
    for (size_t s = 0; s < sets_.size(); ++s) {
        const auto& set = sets_[s];
        QString members;
        for (size_t k = 0; k < set.size() && k < 24; ++k)
            members += (k ? ", " : "") + QString::number(set[k]);
        if (set.size() > 24)
            members += ", ...";
        const QString text =
            QString("set %1: %2 ball%3  {%4}").arg(s + 1).arg(set.size()).arg(set.size() == 1 ? "" : "s").arg(members);
        QPixmap swatch(14, 14);
        const Rgb c = setColour(s);
        swatch.fill(QColor::fromRgbF(c[0], c[1], c[2]));
        list_->addItem(new QListWidgetItem(QIcon(swatch), text));
    }
}

} // namespace mv::ui
