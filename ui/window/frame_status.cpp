#include "ui/window/frame_status.h"

#include "ui/frame/number_format.h"

#include <QLabel>
#include <QStatusBar>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace mv::ui {

FrameStatus::FrameStatus(QStatusBar* bar)
    : volume_(new QLabel(bar)), preserve_(new QLabel(bar)), sets_(new QLabel(bar)), time_(new QLabel(bar)),
      notice_(new QLabel(bar)),
      preview_(
          new QLabel("<b>preview</b> while it moves: linear leaf rule, coarse surface; full frame when it stops", bar))
{
    volume_->setObjectName("statusVolume");
    preview_->setObjectName("statusPreview");
    preview_->hide();
    notice_->setObjectName("statusNotice");
    notice_->hide();
    for (QLabel* l : {notice_, preview_, volume_, preserve_, sets_, time_})
        bar->addPermanentWidget(l);
}

void FrameStatus::show(const FrameSnapshot& snapshot, const FrameResult* result, double frameSeconds, bool preview)
{
    const VolumeResult& v = snapshot.volume;
    QString volume =
        QString("V = %1 (%2 %3 to %4)")
            .arg(humanText(v.volume), v.certified ? "certified" : "bounds", humanText(v.lower), humanText(v.upper));
    if (snapshot.estimatedError >= 0 && v.volume > 0)
        volume += QString(" est. rel. error %1").arg(humanText(snapshot.estimatedError / v.volume));
    else
        volume += QString(" depth %1").arg(v.depth);
    if (!snapshot.volumeKnown)
        volume = preview && result
                     ? QString("V = %1, its sets as the solver measured them").arg(humanText(result->totalVolume))
                     : QString("V not computed (see the note beside)");
    volume_->setText(volume);
    QString extra;
    preview_->setVisible(preview);
    if (snapshot.hasSurface && !preview)
        extra = snapshot.cgalVolume ? QString("mesh (CGAL) %1").arg(humanText(*snapshot.cgalVolume))
                                    : QString("mesh not closed");
    if (result) {
        double worst = 0;
        for (const SetResult& set : result->sets)
            worst = std::max(worst, std::abs(set.relativeError()));
        extra += QString(extra.isEmpty() ? "" : "  ") +
                 QString("target %1, worst set error %2").arg(humanText(result->totalTarget), humanText(worst));
    }
    preserve_->setText(extra);
    preserve_->setVisible(!extra.isEmpty());
    sets_->setText(QString("%1 set%2").arg(snapshot.sets.size()).arg(snapshot.sets.size() == 1 ? "" : "s"));
    time_->setText(QString("frame time %1 ms").arg(frameSeconds * 1e3, 0, 'f', 1));
    // What the frame left out stays in view while that frame does; the whole reason is in the tooltip.
    const QString notice = QString::fromStdString(snapshot.notice);
    QStringList heads;
    for (const QString& line : notice.split('\n', Qt::SkipEmptyParts))
        heads << line.section(':', 0, 0);
    notice_->setText("<b>" + heads.join(", ") + "</b>");
    notice_->setToolTip(notice);
    notice_->setVisible(!notice.isEmpty());
}

} // namespace mv::ui
