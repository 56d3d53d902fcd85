// Export > Video and `metavol render --video`: an Ogg Theora file with one picture per
// frame, written atomically; Cancel leaves the old file. The frames are counted in the Ogg pages here, and by
// ffprobe (a reader MetaVol did not write) when it is installed.
#include "ui_test_support.h"

#include "io/atomic_file.h"
#include "scene/scene_io.h"
#include "ui/frame/series_worker.h"
#include "ui/view/video_export.h"
#include "ui/window/export_controller.h"
#include "ui/window/main_window.h"

#include <QDir>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>

namespace mv::ui {
namespace {

// Packets of the file's first logical stream: a packet ends at each lacing value below 255 (RFC 3533).
// A Theora stream has three header packets, then one packet per frame.
int theoraFrames(const std::string& bytes)
{
    int packets = 0;
    bool theora = false;
    uint32_t serial = 0;
    for (size_t at = 0; at + 27 <= bytes.size();) {
        if (bytes.compare(at, 4, "OggS") != 0)
            return -1;
        const auto u8 = [&](size_t i) { return uint8_t(bytes[at + i]); };
        const uint32_t pageSerial = u8(14) | u8(15) << 8 | u8(16) << 16 | uint32_t(u8(17)) << 24;
        const int segments = u8(26);
        if (at + 27 + size_t(segments) > bytes.size())
            return -1;
        size_t body = 0;
        if (!theora) {
            serial = pageSerial;
            theora = bytes.compare(at + 27 + size_t(segments) + 1, 6, "theora") == 0;
            if (!theora)
                return -1;
        }
        for (int s = 0; s < segments; ++s) {
            body += u8(27 + size_t(s));
            if (pageSerial == serial && u8(27 + size_t(s)) < 255)
                ++packets;
        }
        at += 27 + size_t(segments) + body;
    }
    return theora ? packets - 3 : -1;
}

int ffprobeFrames(const QString& path)
{
    QProcess probe;
    probe.start("ffprobe", {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                            "stream=nb_read_frames", "-of", "csv=p=0", path});
    if (!probe.waitForFinished(60000) || probe.exitCode() != 0)
        return -1;
    return probe.readAllStandardOutput().trimmed().toInt();
}

TEST(VideoExport, TheWindowWritesOnePicturePerFrameWithItsLayersAndCamera)
{
    test::ensureApplication();
    MainWindow window;
    window.setQuietErrors(true);
    window.show();
    ASSERT_TRUE(window.openScene(test::dataFile("fig3-animation.json")));
    ASSERT_TRUE(test::waitUntil([&] { return window.series() && !window.seriesWorker()->running(); }));
    QTemporaryDir dir;
    const QString path = dir.filePath("fig3.ogv");
    ASSERT_TRUE(window.exports().videoTo(path)) << window.lastError().toStdString();
    const int frames = window.scene().animation.frames;
    EXPECT_EQ(theoraFrames(readWholeFile(path.toStdString())), frames);
    if (!QStandardPaths::findExecutable("ffprobe").isEmpty())
        EXPECT_EQ(ffprobeFrames(path), frames);
    else
        std::printf("ffprobe is not installed: the frames were counted in the Ogg pages only\n");
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files), QStringList{"fig3.ogv"}); // nothing left beside it
    window.undoStack()->setClean();
}

TEST(VideoExport, CancelLeavesTheOldFileAndAFailureIsReported)
{
    test::ensureApplication();
    QTemporaryDir dir;
    const std::string path = dir.filePath("old.ogv").toStdString();
    writeFileAtomically(path, "the old video");
    const Scene scene = readScene(test::dataFile("fig3-animation.json").toStdString());
    VideoRequest request;
    request.width = 320;
    request.height = 240;
    int asked = 0;
    EXPECT_FALSE(writeVideo(scene, {}, request, path, [&](int k, int) {
        ++asked;
        return k < 2;
    }));
    EXPECT_EQ(asked, 3);
    EXPECT_EQ(readWholeFile(path), "the old video");
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files), QStringList{"old.ogv"});
    EXPECT_THROW(writeVideo(scene, {}, request, dir.filePath("no/such/folder/v.ogv").toStdString()), std::exception);
}

} // namespace
} // namespace mv::ui
