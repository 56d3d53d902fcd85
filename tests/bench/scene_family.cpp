#include "bench/scene_family.h"

#include "test_support.h"
#include "volume/lattice.h"

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace mv::test {

namespace {

std::vector<Ball> uniform(std::vector<Vec3> centres, double radius, double density = 1)
{
    std::vector<Ball> balls;
    for (const Vec3& c : centres)
        balls.push_back({c, radius, density});
    return balls;
}

std::vector<Ball> cubicGrid(int n, double spacing, double radius)
{
    std::vector<Vec3> c;
    const double o = -0.5 * (n - 1) * spacing;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k)
                c.emplace_back(o + i * spacing, o + j * spacing, o + k * spacing);
    return uniform(c, radius);
}

std::vector<Ball> squareSheet(int n, double spacing, double radius)
{
    std::vector<Vec3> c;
    const double o = -0.5 * (n - 1) * spacing;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            c.emplace_back(o + i * spacing, o + j * spacing, 0.0);
    return uniform(c, radius);
}

std::vector<Ball> line(int n, double spacing, double radius, const Vec3& direction)
{
    std::vector<Vec3> c;
    for (int i = 0; i < n; ++i)
        c.push_back((i - 0.5 * (n - 1)) * spacing * direction.normalized());
    return uniform(c, radius);
}

std::vector<Ball> cluster(int n, double spread, double rMin, double rMax, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1), r(rMin, rMax), q(0.7, 1.3);
    std::vector<Ball> balls;
    while (int(balls.size()) < n) {
        const Vec3 c(u(rng), u(rng), u(rng));
        if (c.squaredNorm() <= 1)
            balls.push_back({spread * c, r(rng), q(rng)});
    }
    return balls;
}

// The reference cluster repeated on a grid of cells `spacing` apart, each copy turned at random about the
// origin. The spacing must exceed twice the cluster's reach from the origin, so that no two copies' influence
// spheres meet (Fig. 3's five balls reach 5.3 from ball 0: 12 apart).
std::vector<Ball> copies(const std::vector<Ball>& reference, int count, double spacing, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> angle(0, 2 * M_PI);
    const int side = int(std::ceil(std::cbrt(double(count))));
    std::vector<Ball> balls;
    for (int k = 0; k < count; ++k) {
        const Vec3 at = spacing * Vec3(k % side, (k / side) % side, k / (side * side));
        const std::vector<Ball> turned = transformed(reference, angle(rng), angle(rng), angle(rng), at);
        balls.insert(balls.end(), turned.begin(), turned.end());
    }
    return balls;
}

// The rotation that takes general lattice k's axes onto the scene's: a scene turned by it lies aligned
// with that lattice, the worst case for it.
std::vector<Ball> alignedWith(const std::vector<Ball>& balls, int k)
{
    const Eigen::Matrix3d axes = generalPlacement(k).axes;
    std::vector<Ball> out = balls;
    for (Ball& b : out)
        b.center = axes * b.center;
    return out;
}

} // namespace

std::vector<Ball> hexagonalSheet()
{
    const int rows[7] = {4, 5, 6, 7, 6, 6, 4};
    std::vector<Vec3> c;
    for (int k = -3; k <= 3; ++k) {
        const int n = rows[k + 3];
        const double y = k * 0.9 * std::sqrt(3.0) / 2;
        for (int i = 0; i < n; ++i)
            c.emplace_back((i - 0.5 * (n - 1)) * 0.9, y, 0.0);
    }
    return uniform(c, 1.0);
}

Scene fallingSheet(int columns, int rows, const std::vector<int>& falling)
{
    Scene s;
    s.name = "falling sheet";
    s.kernel = "murakami";
    s.threshold = 0.3;
    for (int c = 0; c < columns; ++c)
        for (int r = 0; r < rows; ++r)
            s.balls.push_back({Vec3(0.9 * c, 0.9 * r, 0), 1.0, 1.0});
    s.animation.frames = 31;
    for (int i : falling) {
        const Vec3 at = s.balls[size_t(i)].center;
        s.animation.tracks.push_back({i, {{0, at}, {30, at - Vec3(0, 0, 4.5)}}});
    }
    return s;
}

std::vector<int> sheetColumn(int rows, int column, int count)
{
    std::vector<int> ids;
    for (int r = 0; r < count; ++r)
        ids.push_back(column * rows + r);
    return ids;
}

std::vector<int> sheetRow(int columns, int rows, int row)
{
    std::vector<int> ids;
    for (int c = 0; c < columns; ++c)
        ids.push_back(c * rows + row);
    return ids;
}

std::vector<Ball> transformed(std::vector<Ball> balls, double az, double ay, double ax, const Vec3& move)
{
    const Eigen::Matrix3d q = (Eigen::AngleAxisd(az, Vec3::UnitZ()) * Eigen::AngleAxisd(ay, Vec3::UnitY()) *
                               Eigen::AngleAxisd(ax, Vec3::UnitX()))
                                  .toRotationMatrix();
    for (Ball& b : balls)
        b.center = q * b.center + move;
    return balls;
}

std::vector<FamilyScene> sceneFamily(bool large)
{
    std::vector<FamilyScene> f;
    const auto add = [&](std::string name, std::string kernel, double t0, std::vector<Ball> balls) {
        f.push_back({std::move(name), std::move(kernel), t0, balls, balls, 1, 1e-8, 1e-6});
    };
    const auto bundled = [&](const std::string& file, bool lastFrame) {
        const Scene s = loadData(file);
        const int frame = lastFrame ? s.animation.frames - 1 : 0;
        add(file.substr(0, file.size() - 5) + (lastFrame ? "@" + std::to_string(frame) : ""), s.kernel, s.threshold,
            s.ballsAtFrame(frame));
    };
    for (const char* file : {"sphere-murakami.json", "sphere-wyvill.json", "sphere-nishimura.json",
                             "fig3-five-balls.json", "ten-balls-one-point.json", "sheet-38.json", "fig6b.json"})
        bundled(file, false);
    bundled("drops-38.json", false);
    bundled("drops-38.json", true);
    bundled("ten-merge.json", false);
    bundled("ten-merge.json", true);

    const std::vector<Ball> sheet = hexagonalSheet();
    for (const char* kernel : {"murakami", "wyvill", "nishimura"})
        add(std::string("hex-sheet-") + kernel, kernel, 0.3, sheet);
    add("hex-sheet-tilted", "murakami", 0.3, transformed(sheet, 0.3, 0.5, 0.2));
    add("hex-sheet-moved", "murakami", 0.3, transformed(sheet, 0, 0, 0, Vec3(0.37, -1.21, 2.93)));
    add("hex-sheet-on-lattice-0", "murakami", 0.3, alignedWith(sheet, 0));
    add("hex-sheet-on-lattice-1", "murakami", 0.3, alignedWith(sheet, 1));
    add("hex-sheet-on-lattice-0-wyvill", "wyvill", 0.3, alignedWith(sheet, 0));

    // Square lattices on the plane z = 0, and small cubic grids. (A 4 x 4 x 4 grid was tried: the oracle's
    // quadrature did not converge on it within half an hour.)
    const std::vector<Ball> square = squareSheet(6, 0.9, 1.0);
    for (const char* kernel : {"murakami", "wyvill", "nishimura"})
        add(std::string("square-sheet-") + kernel, kernel, 0.3, square);
    add("square-sheet-on-lattice-1", "murakami", 0.3, alignedWith(square, 1));
    add("square-sheet-tilted", "murakami", 0.3, transformed(square, 0.7, 0.3, 1.2));
    add("grid-3x3x3", "murakami", 0.5, cubicGrid(3, 0.9, 1.0));
    add("grid-porous", "murakami", 0.9, cubicGrid(3, 1.0, 1.0));
    // The turned sheets' silhouettes cross the oracle's shadow breaks everywhere, and the grids' rays meet
    // many silhouettes: their references are to 1e-6, compared at targets 1e-3 and 1e-4 only.
    for (auto it = f.end() - 4; it != f.end(); ++it)
        it->referenceTolerance = 1e-6;

    add("line-x", "murakami", 0.4, line(12, 0.8, 1.0, Vec3::UnitX()));
    add("line-diagonal", "wyvill", 0.4, line(12, 0.8, 1.0, Vec3(1, 1, 1)));
    add("line-nishimura", "nishimura", 0.35, line(8, 0.7, 1.0, Vec3::UnitY()));
    // Random clusters are kept small: on 100 balls (and on blob-1000) the oracle did not converge in a
    // quarter of an hour, even to 1e-6.
    add("cluster-20", "murakami", 0.3, cluster(20, 2.0, 0.5, 1.0, 11));
    add("cluster-20-nishimura", "nishimura", 0.3, cluster(20, 2.0, 0.5, 1.0, 12));
    for (auto it = f.end() - 2; it != f.end(); ++it)
        it->referenceTolerance = 1e-6;
    add("one-far-pair", "murakami", 0.5, uniform({Vec3::Zero(), Vec3(40, 0, 0)}, 1.0));
    add("small-and-large", "murakami", 0.25, {{Vec3::Zero(), 2.0, 1.0}, {Vec3(3.5, 0, 0), 0.3, 1.0}});

    const std::vector<Ball> five = loadData("fig3-five-balls.json").balls;
    if (large) {
        f.push_back({"fig3-copies-2000", "murakami", 0.25, copies(five, 400, 12.0, 5), five, 400, 1e-8, 1e-6});
        f.push_back({"fig3-copies-100000", "murakami", 0.25, copies(five, 20000, 12.0, 6), five, 20000, 1e-8, 1e-6});
        f.back().smallestTarget = 1e-4; // 1e-6 would take a quarter of an hour on 2 cores
    }
    return f;
}

namespace {

// The bundled scene with every 100th ball drifting 0.15 per frame along x.
Scene everyHundredthDrifting(const std::string& file, int frames)
{
    Scene scene = test::loadData(file);
    scene.animation.frames = frames;
    for (size_t b = 0; b < scene.balls.size(); b += 100) {
        const Vec3 c = scene.balls[b].center;
        scene.animation.tracks.push_back(
            Track{int(b), {TrackKey{0, c}, TrackKey{frames - 1, c + Vec3(0.15 * (frames - 1), 0, 0)}}});
    }
    return scene;
}

} // namespace

Scene movingBlob(int frames)
{
    return everyHundredthDrifting("blob-1000.json", frames);
}

Scene movingCloud(int frames)
{
    return everyHundredthDrifting("cloud-10k.json", frames);
}

} // namespace mv::test
