#pragma once
#include <QImage>
#include <QString>

#include <string>

namespace mv::test {

// The one QApplication of the test run, made on first use so that listing the tests needs no display.
void ensureApplication();

// A bundled scene's path (data/).
QString dataFile(const std::string& name);

// Fraction of pixels whose largest channel difference exceeds channelTolerance; 1 when sizes differ.
double differingFraction(const QImage& a, const QImage& b, int channelTolerance);

} // namespace mv::test
