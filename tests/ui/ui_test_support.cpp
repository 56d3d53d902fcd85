#include "ui_test_support.h"

#include <QRegularExpression>

#include <QApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>

#include <QVTKOpenGLNativeWidget.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

namespace mv::test {

void ensureApplication()
{
    static QApplication* app = nullptr;
    if (app)
        return;
    // Recent files and window state go to a throw-away place, not the user's settings, and each test process
    // has its own: ctest runs tests in parallel processes, and one test's saved dock layout must not shape
    // another's view.
    QStandardPaths::setTestModeEnabled(true);
    static QTemporaryDir settingsDir;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir.path());
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication::setOrganizationName("MetaVolTests");
    QApplication::setApplicationName("metavol_ui_tests");
    static int argc = 1;
    static char name[] = "metavol_ui_tests";
    static char* argv[] = {name, nullptr};
    // Never destroyed: VTK and Qt statics go down at exit in an order that a destroyed QApplication breaks.
    app = new QApplication(argc, argv);
}

bool waitUntil(const std::function<bool()>& condition, int ms)
{
    return QTest::qWaitFor(condition, ms);
}

QString dataFile(const std::string& name)
{
    return QString::fromStdString(std::string(METAVOL_DATA_DIR) + "/" + name);
}

double differingFraction(const QImage& a, const QImage& b, int channelTolerance)
{
    if (a.size() != b.size() || a.isNull())
        return 1.0;
    const QImage x = a.convertToFormat(QImage::Format_RGB32);
    const QImage y = b.convertToFormat(QImage::Format_RGB32);
    long differing = 0;
    for (int row = 0; row < x.height(); ++row) {
        const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(row));
        const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(row));
        for (int col = 0; col < x.width(); ++col) {
            const int d = std::max({std::abs(qRed(p[col]) - qRed(q[col])), std::abs(qGreen(p[col]) - qGreen(q[col])),
                                    std::abs(qBlue(p[col]) - qBlue(q[col]))});
            differing += d > channelTolerance;
        }
    }
    return double(differing) / (double(x.width()) * x.height());
}

std::vector<double> numbersIn(const QString& text)
{
    std::vector<double> out;
    const QRegularExpression number(R"([-+]?\d+(\.\d+)?([eE][-+]?\d+)?)");
    for (auto it = number.globalMatch(text); it.hasNext();)
        out.push_back(it.next().captured(0).toDouble());
    return out;
}

} // namespace mv::test
