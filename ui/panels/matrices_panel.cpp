#include "ui/panels/matrices_panel.h"

#include "graph/connection_matrix.h"
#include "graph/duty_matrix.h"

#include <QHeaderView>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollArea>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolTip>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace mv::ui {

namespace {

// White to deep blue; t in [0, 1].
QColor heat(double t)
{
    t = std::clamp(t, 0.0, 1.0);
    return QColor::fromRgbF(1.0 - 0.84 * t, 1.0 - 0.6 * t, 1.0 - 0.25 * t);
}

// One matrix, as text and as a heat value per entry (0 for the smallest, 1 for the largest).
struct Grid {
    std::vector<QString> rowLabels, columnLabels;
    std::vector<std::vector<QString>> text;
    std::vector<std::vector<double>> value; // heat input (log-scaled by the caller where entries explode)
};

QWidget* makeTable(const Grid& g, QWidget* parent)
{
    auto* table = new QTableWidget(int(g.rowLabels.size()), int(g.columnLabels.size()), parent);
    QStringList rows, columns;
    for (const QString& s : g.rowLabels)
        rows << s;
    for (const QString& s : g.columnLabels)
        columns << s;
    table->setVerticalHeaderLabels(rows);
    table->setHorizontalHeaderLabels(columns);
    // Zero is white; the others are shaded by rank, since C's entries differ by orders of magnitude within a
    // set and by much more between sets, and the zeros (other sets) are what the block form is about.
    std::vector<double> distinct;
    for (const auto& row : g.value)
        for (double v : row)
            if (v != 0)
                distinct.push_back(v);
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    auto shade = [&](double v) {
        if (v == 0 || distinct.empty())
            return 0.0;
        const size_t rank = size_t(std::lower_bound(distinct.begin(), distinct.end(), v) - distinct.begin());
        return distinct.size() == 1 ? 0.6 : 0.2 + 0.8 * double(rank) / double(distinct.size() - 1);
    };
    for (size_t r = 0; r < g.text.size(); ++r)
        for (size_t c = 0; c < g.text[r].size(); ++c) {
            auto* item = new QTableWidgetItem(g.text[r][c]);
            item->setFlags(item->flags() & ~Qt::ItemIsEditable);
            item->setTextAlignment(Qt::AlignCenter);
            const double t = shade(g.value[r][c]);
            item->setBackground(heat(t));
            item->setForeground(t > 0.55 ? Qt::white : Qt::black);
            item->setToolTip(QString("row %1, column %2: %3").arg(g.rowLabels[r], g.columnLabels[c], g.text[r][c]));
            table->setItem(int(r), int(c), item);
        }
    table->horizontalHeader()->setDefaultSectionSize(
        std::max(28, 9 * int(g.text.empty() ? 2 : g.text[0][0].size() + 2)));
    table->verticalHeader()->setDefaultSectionSize(22);
    table->resizeColumnsToContents();
    return table;
}

// A matrix as pixels, magnified to about 640 pixels a side; what lies under the mouse in a tool tip.
class MatrixPicture : public QLabel {
public:
    explicit MatrixPicture(QWidget* parent) : QLabel(parent)
    {
        setMouseTracking(true);
        setAlignment(Qt::AlignLeft | Qt::AlignTop);
    }

protected:
    void showImage(const QImage& image)
    {
        rows_ = image.height();
        columns_ = image.width();
        scale_ = std::max(1, 640 / std::max({rows_, columns_, 1}));
        setPixmap(QPixmap::fromImage(image.scaled(columns_ * scale_, rows_ * scale_)));
    }
    // The tool tip of pixel (r, c), inside the image.
    virtual QString entryAt(int r, int c) const = 0;

    void mouseMoveEvent(QMouseEvent* e) override
    {
        const int r = e->pos().y() / scale_, c = e->pos().x() / scale_;
        if (r >= 0 && c >= 0 && r < rows_ && c < columns_)
            QToolTip::showText(e->globalPos(), entryAt(r, c), this);
    }

private:
    int rows_ = 0, columns_ = 0, scale_ = 1;
};

// A large matrix, a pixel an entry.
class MatrixImage : public MatrixPicture {
public:
    MatrixImage(Grid grid, QWidget* parent) : MatrixPicture(parent), grid_(std::move(grid))
    {
        const int rows = int(grid_.rowLabels.size()), columns = int(grid_.columnLabels.size());
        double hi = 0;
        for (const auto& row : grid_.value)
            for (double v : row)
                hi = std::max(hi, v);
        QImage image(columns, rows, QImage::Format_RGB32);
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < columns; ++c)
                image.setPixelColor(c, r, heat(hi > 0 ? grid_.value[size_t(r)][size_t(c)] / hi : 0));
        showImage(image);
    }

protected:
    QString entryAt(int r, int c) const override
    {
        return QString("row %1, column %2: %3")
            .arg(grid_.rowLabels[size_t(r)], grid_.columnLabels[size_t(c)], grid_.text[size_t(r)][size_t(c)]);
    }

private:
    Grid grid_;
};

// A of a big frame: each pixel a block of rows and columns, shaded by its share of ones, so the image stays
// within kMaxImageSide pixels a side and its memory O(N + edges) for any N (a dense grid of 10,000 balls'
// A would be 10^8 entries, gigabytes). The tool tip names the block and its count.
class AdjacencyImage : public MatrixPicture {
public:
    AdjacencyImage(const MetaballGraph& graph, QWidget* parent) : MatrixPicture(parent), balls_(graph.balls)
    {
        constexpr size_t kMaxImageSide = 1024;
        block_ = std::max<size_t>(1, (balls_ + kMaxImageSide - 1) / kMaxImageSide);
        side_ = int((balls_ + block_ - 1) / block_);
        ones_.assign(size_t(side_) * size_t(side_), 0);
        for (const auto& [i, j] : graph.edges) {
            ++ones_[pixel(i / block_, j / block_)];
            ++ones_[pixel(j / block_, i / block_)];
        }
        QImage image(side_, side_, QImage::Format_RGB32);
        const double full = double(block_) * double(block_);
        for (int r = 0; r < side_; ++r)
            for (int c = 0; c < side_; ++c) {
                const uint32_t k = ones_[pixel(size_t(r), size_t(c))];
                // Any edge shows: a block of a sparse graph holds few ones among block^2 entries.
                image.setPixel(c, r, heat(k == 0 ? 0.0 : 0.35 + 0.65 * double(k) / full).rgb());
            }
        showImage(image);
    }

protected:
    QString entryAt(int r, int c) const override
    {
        const auto range = [&](int b) {
            const size_t first = size_t(b) * block_, last = std::min(balls_, first + block_) - 1;
            return first == last ? QString::number(first) : QString("%1 to %2").arg(first).arg(last);
        };
        const uint32_t k = ones_[pixel(size_t(r), size_t(c))];
        return block_ == 1 ? QString("row %1, column %2: %3").arg(range(r), range(c)).arg(k)
                           : QString("rows %1, columns %2: %3 ones").arg(range(r), range(c)).arg(k);
    }

private:
    size_t pixel(size_t r, size_t c) const { return r * size_t(side_) + c; }

    size_t balls_ = 0;
    size_t block_ = 1;
    int side_ = 0;
    std::vector<uint32_t> ones_; // per pixel
};

QWidget* inScrollArea(QWidget* content, QWidget* parent)
{
    auto* scroll = new QScrollArea(parent);
    content->setParent(scroll);
    scroll->setWidget(content);
    return scroll;
}

QWidget* makeView(const Grid& g, QWidget* parent)
{
    if (g.rowLabels.size() <= kMaxDenseBalls && g.columnLabels.size() <= kMaxDenseBalls)
        return makeTable(g, parent);
    return inScrollArea(new MatrixImage(g, nullptr), parent);
}

QWidget* note(const QString& text, QWidget* parent)
{
    auto* label = new QLabel(text, parent);
    label->setWordWrap(true);
    label->setAlignment(Qt::AlignCenter);
    return label;
}

QString bigText(const BigInt& v)
{
    const std::string s = v.str();
    if (s.size() <= 6)
        return QString::fromStdString(s);
    // 1.23e31: the digits that matter on screen; the tool tip's row and column find the exact entry.
    return QString("%1.%2e%3").arg(QChar(s[0])).arg(QString::fromStdString(s.substr(1, 2))).arg(s.size() - 1);
}

double bigLog(const BigInt& v)
{
    const std::string s = v.str();
    if (s == "0")
        return 0;
    const double lead = std::stod(s.substr(0, std::min<size_t>(s.size(), 15)));
    return std::log10(1.0 + lead) + double(s.size() > 15 ? s.size() - 15 : 0);
}

std::vector<QString> labels(const std::vector<uint32_t>& order)
{
    std::vector<QString> l;
    l.reserve(order.size());
    for (uint32_t i : order)
        l.push_back(QString::number(i));
    return l;
}

} // namespace

MatricesPanel::MatricesPanel(QWidget* parent) : QWidget(parent), tabs_(new QTabWidget(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(tabs_);
}

void MatricesPanel::setFrame(const FrameSnapshot& snapshot, const std::vector<double>& coefficients,
                             const FrameResult* result)
{
    const std::vector<double> weights = ballWeights(result);
    // The tables only change with the graph, the coefficients or the weights (not on every drag step).
    if (snapshot.graph.edges == edges_ && snapshot.balls.size() == balls_ && weights == weights_ &&
        coefficients == coefficients_)
        return;
    edges_ = snapshot.graph.edges;
    balls_ = snapshot.balls.size();
    weights_ = weights;
    coefficients_ = coefficients;

    const int current = tabs_->currentIndex();
    while (tabs_->count() > 0) {
        QWidget* w = tabs_->widget(0);
        tabs_->removeTab(0);
        delete w;
    }
    const size_t n = snapshot.balls.size();
    std::vector<uint32_t> identity(n);
    for (size_t i = 0; i < n; ++i)
        identity[i] = uint32_t(i);
    const std::vector<QString> names = labels(identity);

    // A from the edge list: a table up to kMaxDenseBalls, pixels past it.
    if (n <= kMaxDenseBalls) {
        Grid a{names, names, std::vector<std::vector<QString>>(n, std::vector<QString>(n, "0")),
               std::vector<std::vector<double>>(n, std::vector<double>(n, 0.0))};
        for (const auto& [i, j] : snapshot.graph.edges) {
            a.text[i][j] = a.text[j][i] = "1";
            a.value[i][j] = a.value[j][i] = 1;
        }
        tabs_->addTab(makeTable(a, tabs_), "A");
    } else {
        tabs_->addTab(inScrollArea(new AdjacencyImage(snapshot.graph, nullptr), tabs_), "A");
    }

    if (n <= kMaxDenseBalls && n > 0) {
        const BigMatrix c = connectionMatrix(snapshot.graph);
        auto bigGrid = [&](const BigMatrix& m, const std::vector<QString>& l) {
            Grid g{l, l, {}, {}};
            for (const auto& row : m) {
                g.text.emplace_back();
                g.value.emplace_back();
                for (const BigInt& v : row) {
                    g.text.back().push_back(bigText(v));
                    g.value.back().push_back(bigLog(v));
                }
            }
            return g;
        };
        tabs_->addTab(makeView(bigGrid(c, names), tabs_), "C");
        const std::vector<uint32_t> order = setOrder(snapshot.sets);
        tabs_->addTab(makeView(bigGrid(permuteSymmetric(c, order), labels(order)), tabs_), "C (block form)");
        const auto g = dutyMatrix(snapshot.graph, coefficients);
        Grid gg{names, names, {}, {}};
        for (const auto& row : g) {
            gg.text.emplace_back();
            gg.value.emplace_back();
            for (double v : row) {
                gg.text.back().push_back(QString::number(v, 'g', 4));
                gg.value.back().push_back(std::log10(1.0 + std::max(0.0, v)));
            }
        }
        tabs_->addTab(makeView(gg, tabs_), "G");
    } else {
        const QString why = QString("C and G are shown for at most %1 balls: C costs O(n^4) and its entries "
                                    "pass any machine word (Sect. 4.1). This frame has %2.")
                                .arg(kMaxDenseBalls)
                                .arg(n);
        tabs_->addTab(note(why, tabs_), "C");
        tabs_->addTab(note(why, tabs_), "G");
    }

    if (!weights.empty()) {
        Grid w{names, {"w"}, {}, {}};
        for (size_t i = 0; i < weights.size(); ++i) {
            w.text.push_back({QString::number(weights[i], 'g', 4)});
            w.value.push_back({weights[i]});
        }
        tabs_->addTab(makeView(w, tabs_), "weights");
    } else {
        tabs_->addTab(note("No weights: volume preservation is off or its frames are still being computed.", tabs_),
                      "weights");
    }
    tabs_->setCurrentIndex(std::clamp(current, 0, tabs_->count() - 1));
}

} // namespace mv::ui
