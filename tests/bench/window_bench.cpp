// Not run by ctest: how interactive the window is on drops-38, blob-1000, an animated
// copy of blob-1000 (every 100th ball moving, for playback: the bundled one has one frame) and cloud-10k.
// Under xvfb-run, per scene and window size (a laptop's or projector's 1280 x 720, and 1500 x 950): the time
// from opening the file to the first picture, the drag rate (a ball moved through the mouse's path: edit,
// re-solve, preview snapshot, render), the time until the status bar's V is certified and its interval's
// relative width, and the playback rate once the preserved series is computed (the Play
// button at its fastest speed: each frame's preview and render). The machine's load average is printed
// beside, since other work on a 2-core machine lowers every rate.
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/bin/metavol_window_bench [--steps N] [--size WxH ...]
//   [SCENE.json ...]
// On llvmpipe a frame's drawing and Qt's compositing of the window cost in proportion to its pixels, so the
// rates fall with the window's size.
#include "bench/drag_rate.h"
#include "fixtures/scene_family.h"
#include "scene/scene_io.h"
#include "ui/frame/series_worker.h"
#include "ui/panels/timeline.h"
#include "ui/window/main_window.h"

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QFileInfo>
#include <QSize>
#include <QStringList>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>

#include <QVTKOpenGLNativeWidget.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

constexpr int kSeriesWaitMs = 600000;
constexpr int kMovingBlobFrames = 20;

struct Row {
    std::string scene;
    QSize window;
    size_t balls = 0;
    double firstPicture = 0; // s
    double certified = -1;   // s from opening to the status bar's certified interval; -1: not certified
    double width = 0;        // that interval's relative width, (upper - lower) / lower
    double drag = 0;         // updates/s
    double playback = -1;    // frames/s; -1: the scene has one frame, nothing to play
};

QString loadAverage()
{
    QFile f("/proc/loadavg");
    return f.open(QIODevice::ReadOnly) ? QString::fromLatin1(f.readAll()).section(' ', 0, 0) : QString("?");
}

void waitForSeries(mv::ui::MainWindow& window)
{
    QEventLoop loop;
    QTimer::singleShot(kSeriesWaitMs, &loop, &QEventLoop::quit);
    QObject::connect(window.seriesWorker(), &mv::ui::SeriesWorker::finished, &loop, &QEventLoop::quit);
    if (!window.series())
        loop.exec();
    QApplication::processEvents();
}

Row measure(const QString& path, int steps, QSize size)
{
    Row row;
    row.scene = QFileInfo(path).baseName().toStdString();
    mv::ui::MainWindow window;
    window.setBatch(true);
    window.setQuietErrors(true);
    window.resize(size);
    row.window = window.size();
    window.show();
    QElapsedTimer clock;
    clock.start();
    if (!window.openScene(path)) {
        std::fprintf(stderr, "window_bench: %s\n", window.lastError().toStdString().c_str());
        return row;
    }
    window.view().render();
    row.firstPicture = clock.nsecsElapsed() * 1e-9;
    row.balls = window.snapshot().balls.size();
    {
        QEventLoop poll;
        while (!window.certifiedVolume().done && clock.elapsed() < kSeriesWaitMs) {
            QTimer::singleShot(5, &poll, &QEventLoop::quit);
            poll.exec();
        }
        const mv::ui::CertifiedVolume& v = window.certifiedVolume();
        if (v.certified) {
            row.certified = clock.nsecsElapsed() * 1e-9;
            row.width = v.lower > 0 ? (v.upper - v.lower) / v.lower : 0;
        }
    }
    waitForSeries(window);
    row.drag = mv::ui::measureDragRate(window, 5, steps);
    waitForSeries(window); // the drag's edit starts the series again
    // Playback as the Play button does it, at the fastest speed: the rate is what a frame costs.
    auto* timeline = window.findChild<mv::ui::Timeline*>("timeline");
    auto* speed = timeline->findChild<QComboBox*>("timelineSpeed");
    speed->setCurrentIndex(speed->count() - 1);
    window.setFrame(0);
    const int frames = window.scene().animation.frames - 1;
    if (frames < 1) {
        window.undoStack()->setClean();
        return row;
    }
    int shown = 0;
    QEventLoop playing;
    QObject::connect(timeline, &mv::ui::Timeline::frameRequested, &playing, [&] {
        if (++shown == frames)
            playing.quit();
    });
    clock.restart();
    timeline->setPlaying(true);
    playing.exec();
    row.playback = frames / (clock.nsecsElapsed() * 1e-9);
    timeline->setPlaying(false);
    window.undoStack()->setClean();
    window.close();
    return row;
}

} // namespace

int main(int argc, char** argv)
{
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication::setOrganizationName("MetaVolBench");
    QApplication::setApplicationName("metavol_window_bench");
    QApplication app(argc, argv);
    int steps = 30;
    std::vector<QString> scenes;
    std::vector<QSize> sizes;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--steps" && i + 1 < argc) {
            steps = std::stoi(argv[++i]);
        } else if (a == "--size" && i + 1 < argc) {
            const QStringList wh = QString(argv[++i]).split('x');
            const QSize size(wh.value(0).toInt(), wh.value(1).toInt());
            if (wh.size() != 2 || size.width() <= 0 || size.height() <= 0) {
                std::fprintf(stderr, "window_bench: --size %s: expected WIDTHxHEIGHT, e.g. 1280x720\n", argv[i]);
                return 2;
            }
            sizes.push_back(size);
        } else
            scenes.push_back(QString::fromLocal8Bit(argv[i]));
    }
    QTemporaryDir dir;
    if (scenes.empty()) {
        // blob-1000 has one frame; its playback is measured on the preserve bench's animated copy.
        const QString moving = dir.filePath("blob-1000-moving.json");
        mv::writeScene(mv::test::movingBlob(kMovingBlobFrames), moving.toStdString());
        scenes = {METAVOL_DATA_DIR "/drops-38.json", METAVOL_DATA_DIR "/blob-1000.json", moving,
                  METAVOL_DATA_DIR "/cloud-10k.json"};
    }
    if (sizes.empty())
        sizes = {QSize(1280, 720), QSize(1500, 950)};
    std::printf("%-17s %6s %10s %14s %14s %10s %18s %20s %6s\n", "scene", "balls", "window", "first picture",
                "certified V", "its width", "drag (updates/s)", "playback (frames/s)", "load");
    for (const QString& s : scenes)
        for (const QSize& size : sizes) {
            const QString before = loadAverage();
            const Row r = measure(s, steps, size);
            const std::string playback =
                r.playback < 0 ? "(one frame)" : QString::number(r.playback, 'f', 1).toStdString();
            const std::string window = QString("%1x%2").arg(r.window.width()).arg(r.window.height()).toStdString();
            std::printf("%-17s %6zu %10s %12.2f s %12.2f s %10.1e %18.1f %20s %6s\n", r.scene.c_str(), r.balls,
                        window.c_str(), r.firstPicture, r.certified, r.width, r.drag, playback.c_str(),
                        (before + "-" + loadAverage()).toStdString().c_str());
            std::fflush(stdout);
        }
    return 0;
}
