#include "ui/window/frame_status.h"

#include "ui/frame/number_format.h"

#include <QLabel>
#include <QStatusBar>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace mv::ui {

namespace {

// Temporary messages are drawn left of the permanent fields; this much room stays theirs at any window width.
constexpr int kMessageRoom = 160;

const QString kVolumeTip =
    "The volume of the liquid {F > 0}: the octree's proven bounds, refined off the window's thread until their half "
    "width is the parameters' Volume \u00b1 (as metavol volume --certified --rel-error). V is their midpoint. The "
    "octree depth only draws the picture.";

// v rounded down (up) to `digits` significant digits, so that a shown interval still holds what the bounds hold.
double roundedOutward(double v, int digits, bool up)
{
    if (v == 0 || !std::isfinite(v))
        return v;
    const double step = std::pow(10.0, std::floor(std::log10(std::abs(v))) - digits + 1);
    return (up ? std::ceil(v / step) : std::floor(v / step)) * step;
}

// Bounds with the digits that tell them apart, two past the first digit where they differ, rounded outward.
QString interval(double lower, double upper)
{
    const double scale = std::max(std::abs(lower), std::abs(upper));
    const double width = scale > 0 ? (upper - lower) / scale : 1.0;
    const int digits = width > 0 ? std::clamp(int(std::ceil(-std::log10(width))) + 2, 3, 8) : 8;
    return QString("[%1, %2]")
        .arg(humanText(roundedOutward(lower, digits, false), digits),
             humanText(roundedOutward(upper, digits, true), digits));
}

QString signedText(double v)
{
    return (v >= 0 ? "+" : "") + humanText(v);
}

} // namespace

QString certifiedVolumeText(const CertifiedVolume& v)
{
    const QString in = QString::fromUtf8(" \u2208 ");
    if (v.done && v.certified)
        return QString("V = %1%2%3 (certified)").arg(humanText(v.volume), in, interval(v.lower, v.upper));
    if (v.done)
        return QString("V \u2248 %1%2%3 (not certified)").arg(humanText(v.volume), in, interval(v.lower, v.upper));
    return QString("V \u2248 %1%2%3 (refining)").arg(humanText(v.volume), in, interval(v.lower, v.upper));
}

QString previewVolumeText(const FrameSnapshot& snapshot, const FrameResult* result)
{
    if (snapshot.volumeKnown)
        return QString("V \u2248 %1 (preview, depth %2)")
            .arg(humanText(snapshot.volume.volume))
            .arg(snapshot.volume.depth);
    if (result)
        return QString("V \u2248 %1 (preview, as solved)").arg(humanText(result->totalVolume));
    return "V: preview without a volume";
}

QString meshVolumeText(const FrameSnapshot& snapshot)
{
    if (!snapshot.cgalVolume)
        return "mesh not closed";
    QString text = QString("mesh %1").arg(humanText(*snapshot.cgalVolume));
    if (snapshot.meshError >= 0)
        text += QString(" \u00b1 %1").arg(humanText(snapshot.meshError, 2));
    return text;
}

QString preserveText(const FrameResult& result, bool preview)
{
    const double drift = result.totalTarget > 0 ? (result.totalVolume - result.totalTarget) / result.totalTarget : 0.0;
    if (preview)
        return QString("drift %1 (preview lattice)").arg(signedText(drift));
    return QString("target %1, drift %2").arg(humanText(result.totalTarget), signedText(drift));
}

FrameStatus::FrameStatus(QStatusBar* bar)
    : volume_(new QLabel(bar)), mesh_(new QLabel(bar)), preserve_(new QLabel(bar)), sets_(new QLabel(bar)),
      time_(new QLabel(bar)), notice_(new QLabel(bar))
{
    auto* messageRoom = new QWidget(bar);
    messageRoom->setMinimumWidth(kMessageRoom);
    bar->addWidget(messageRoom, 1);
    volume_->setObjectName("statusVolume");
    volume_->setToolTip(kVolumeTip);
    mesh_->setObjectName("statusMesh");
    mesh_->setToolTip("The volume of the drawn isosurface mesh, by CGAL, with the extraction's expected error. It is "
                      "the mesh's, not the liquid's: V is the liquid's.");
    preserve_->setObjectName("statusPreserve");
    preserve_->setToolTip("Preservation: the frame's target volume of its sets, and how far the adjusted sets' total "
                          "is from it (relative), both measured on the solver's lattice; the tolerance bounds each "
                          "set's drift.");
    sets_->setObjectName("statusSets");
    time_->setObjectName("statusTime");
    notice_->setObjectName("statusNotice");
    notice_->hide();
    for (QLabel* l : {notice_, volume_, mesh_, preserve_, sets_, time_})
        bar->addPermanentWidget(l);
}

void FrameStatus::show(const FrameSnapshot& snapshot, const FrameResult* result, double frameSeconds, bool preview)
{
    if (preview)
        volume_->setText(previewVolumeText(snapshot, result));
    mesh_->setText(snapshot.hasSurface && !preview ? meshVolumeText(snapshot) : QString());
    mesh_->setVisible(!mesh_->text().isEmpty());
    preserve_->setText(result ? preserveText(*result, preview) : QString());
    preserve_->setVisible(result != nullptr);
    sets_->setText(QString("%1 set%2").arg(snapshot.sets.size()).arg(snapshot.sets.size() == 1 ? "" : "s"));
    time_->setText(QString("%1 ms").arg(frameSeconds * 1e3, 0, 'f', 1));
    time_->setToolTip("the time this frame's picture took (the certified volume follows in the background)");
    // What the frame left out stays in view while that frame does; the whole reason is in the tooltip.
    const QString notice = QString::fromStdString(snapshot.notice);
    QStringList heads;
    for (const QString& line : notice.split('\n', Qt::SkipEmptyParts))
        heads << line.section(':', 0, 0);
    notice_->setText("<b>" + heads.join(", ") + "</b>");
    notice_->setToolTip(notice);
    notice_->setVisible(!notice.isEmpty());
}

void FrameStatus::showVolume(const CertifiedVolume& volume)
{
    volume_->setText(certifiedVolumeText(volume));
    QString tip = kVolumeTip + QString("\n\nLast pass: depth %1, %2 s since the frame was shown.")
                                   .arg(volume.depth)
                                   .arg(volume.seconds, 0, 'f', 2);
    if (!volume.stopReason.empty())
        tip += "\nNot certified: " + QString::fromStdString(volume.stopReason);
    volume_->setToolTip(tip);
}

void FrameStatus::volumeStarted(double relError)
{
    volume_->setText(QString("V: certifying to \u00b1%1\u2026").arg(humanText(relError)));
}

void FrameStatus::volumeFailed(const QString& message)
{
    volume_->setText("V not computed: " + message.section(':', 0, 0));
    volume_->setToolTip(kVolumeTip + "\n\n" + message);
}

} // namespace mv::ui
