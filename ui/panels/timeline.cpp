#include "ui/panels/timeline.h"

#include <QAction>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QTimer>
#include <QToolButton>

#include <algorithm>
#include <array>
#include <cmath>

namespace mv::ui {

namespace {

// The paper's animations are made at 24 frames per second; slower speeds follow one step at a time.
constexpr double kBaseFramesPerSecond = 24.0;
constexpr std::array<double, 5> kSpeeds{0.25, 0.5, 1.0, 2.0, 4.0};
constexpr int kDefaultSpeed = 2; // 1x

QToolButton* buttonFor(QAction* action, QWidget* parent)
{
    auto* b = new QToolButton(parent);
    b->setDefaultAction(action);
    b->setAutoRaise(true);
    return b;
}

} // namespace

Timeline::Timeline(QWidget* parent)
    : QWidget(parent), play_(new QAction(this)), number_(new QSpinBox(this)), count_(new QLabel(this)),
      slider_(new QSlider(Qt::Horizontal, this)), speed_(new QComboBox(this)), clock_(new QTimer(this))
{
    setObjectName("timeline");
    auto* first = new QAction(style()->standardIcon(QStyle::SP_MediaSkipBackward), "First frame", this);
    first->setObjectName("timelineFirst");
    first->setShortcut(QKeySequence(Qt::Key_Home));
    first->setToolTip("First frame (Home)");
    connect(first, &QAction::triggered, this, [this] { emit frameRequested(0); });
    auto* last = new QAction(style()->standardIcon(QStyle::SP_MediaSkipForward), "Last frame", this);
    last->setObjectName("timelineLast");
    last->setShortcut(QKeySequence(Qt::Key_End));
    last->setToolTip("Last frame (End)");
    connect(last, &QAction::triggered, this, [this] { emit frameRequested(frames_ - 1); });
    auto* previous = new QAction(style()->standardIcon(QStyle::SP_MediaSeekBackward), "Previous frame", this);
    previous->setObjectName("timelinePrevious");
    previous->setShortcut(QKeySequence(Qt::Key_Comma));
    previous->setToolTip("Previous frame (,)");
    connect(previous, &QAction::triggered, this, [this] { step(-1); });
    play_->setObjectName("timelinePlay");
    play_->setCheckable(true);
    play_->setShortcut(QKeySequence(Qt::Key_Space));
    updatePlayButton(false);
    connect(play_, &QAction::toggled, this, [this](bool on) {
        updatePlayButton(on);
        on ? clock_->start() : clock_->stop();
        emit playingChanged(on);
    });
    auto* next = new QAction(style()->standardIcon(QStyle::SP_MediaSeekForward), "Next frame", this);
    next->setObjectName("timelineNext");
    next->setShortcut(QKeySequence(Qt::Key_Period));
    next->setToolTip("Next frame (.)");
    connect(next, &QAction::triggered, this, [this] { step(1); });

    number_->setObjectName("timelineFrame");
    number_->setToolTip("The frame shown");
    slider_->setObjectName("timelineSlider");
    slider_->setMinimumWidth(120);
    speed_->setObjectName("timelineSpeed");
    speed_->setToolTip("Playback speed");
    for (double s : kSpeeds)
        speed_->addItem(QString("%1x").arg(s), s);
    speed_->setCurrentIndex(kDefaultSpeed);
    clock_->setInterval(int(std::lround(1000 / framesPerSecond())));
    connect(speed_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this] { clock_->setInterval(int(std::lround(1000 / framesPerSecond()))); });
    // Playing wraps around: a lecture loops the animation while it is talked over.
    connect(clock_, &QTimer::timeout, this, [this] { emit frameRequested((frame_ + 1) % frames_); });
    connect(slider_, &QSlider::valueChanged, this, &Timeline::frameRequested);
    connect(number_, qOverload<int>(&QSpinBox::valueChanged), this, &Timeline::frameRequested);

    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(4, 2, 4, 2);
    row->addWidget(buttonFor(first, this));
    row->addWidget(buttonFor(previous, this));
    row->addWidget(buttonFor(play_, this));
    row->addWidget(buttonFor(next, this));
    row->addWidget(buttonFor(last, this));
    row->addWidget(new QLabel("frame", this));
    row->addWidget(number_);
    row->addWidget(count_);
    row->addWidget(slider_, 1);
    row->addWidget(new QLabel("speed", this));
    row->addWidget(speed_);
    setFrameCount(1);
}

void Timeline::setFrameCount(int frames)
{
    frames_ = std::max(1, frames);
    const QSignalBlocker a(slider_), b(number_);
    slider_->setRange(0, frames_ - 1);
    number_->setRange(0, frames_ - 1);
    count_->setText(QString("/ %1").arg(frames_ - 1)); // frames count from 0
    showFrame(std::min(frame_, frames_ - 1));
}

void Timeline::showFrame(int frame)
{
    frame_ = frame;
    const QSignalBlocker a(slider_), b(number_);
    slider_->setValue(frame);
    number_->setValue(frame);
}

void Timeline::setPlaying(bool on)
{
    play_->setChecked(on);
}

bool Timeline::playing() const
{
    return play_->isChecked();
}

double Timeline::framesPerSecond() const
{
    return kBaseFramesPerSecond * speed_->currentData().toDouble();
}

void Timeline::step(int delta)
{
    emit frameRequested(std::clamp(frame_ + delta, 0, frames_ - 1));
}

void Timeline::updatePlayButton(bool on)
{
    play_->setIcon(style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    play_->setText(on ? "Pause" : "Play");
    play_->setToolTip(on ? "Pause (Space)" : "Play (Space)");
}

} // namespace mv::ui
