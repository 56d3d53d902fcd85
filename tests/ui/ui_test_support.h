#pragma once
#include <QImage>
#include <QString>

#include <functional>
#include <string>
#include <vector>

namespace mv::test {

// The one QApplication of the test run, made on first use so that listing the tests needs no display.
void ensureApplication();

// Runs the event loop until condition holds or ms pass; returns whether it held. The one wait of the UI
// tests: no sleeps, events (the worker's results, renders) keep coming while it waits.
bool waitUntil(const std::function<bool()>& condition, int ms = 20000);

// The numbers a widget's text shows, in the order written ("target 7.5, drift -1e-05": 7.5, -1e-05), as a
// reader of the window parses them.
std::vector<double> numbersIn(const QString& text);

// A bundled scene's path (data/).
QString dataFile(const std::string& name);

// Fraction of pixels whose largest channel difference exceeds channelTolerance; 1 when sizes differ.
double differingFraction(const QImage& a, const QImage& b, int channelTolerance);

} // namespace mv::test
