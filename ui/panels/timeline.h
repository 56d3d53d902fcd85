#pragma once
#include <QWidget>

class QAction;
class QComboBox;
class QLabel;
class QSlider;
class QSpinBox;
class QTimer;

namespace mv::ui {

// The animation's timeline under the 3D view: first frame (Home), previous frame, play and pause, next frame,
// last frame (End), the frame number, a slider and the playback speed. It keeps the playback clock; the window owns the
// frame shown.
class Timeline : public QWidget {
    Q_OBJECT
public:
    explicit Timeline(QWidget* parent = nullptr);

    void setFrameCount(int frames);
    // Moves the slider and the number to frame without asking for it (the window already shows it).
    void showFrame(int frame);
    void setPlaying(bool on);
    bool playing() const;
    // Playback speed: frames per second while playing.
    double framesPerSecond() const;

signals:
    void frameRequested(int frame);
    void playingChanged(bool playing);

private:
    void step(int delta);
    void updatePlayButton(bool on);

    int frames_ = 1;
    int frame_ = 0;
    QAction* play_;
    QSpinBox* number_;
    QLabel* count_;
    QSlider* slider_;
    QComboBox* speed_;
    QTimer* clock_;
};

} // namespace mv::ui
