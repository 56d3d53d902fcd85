#include "oracle/ray_volume.h"

#include "oracle/element_ray.h"
#include "oracle/gauss_kronrod.h"
#include "oracle/kernel_profile.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace mv::oracle {

namespace {

using namespace detail;

// The elements of a scene with a nonzero density (a zero one adds nothing anywhere).
std::vector<Element> elementsOf(const OracleScene& scene)
{
    std::vector<Element> out;
    for (const OracleBall& b : scene.balls)
        if (b.density != 0)
            out.push_back(makeElement(b));
    return out;
}

// Where the element's vertical shadow (the set of rays that meet its influence region) crosses the line x,
// as [lo, hi]; false when the line misses it. Also the y where the term's formula changes along the line
// in a way that is not smooth in y (a shadow's edge, Nishimura's inner shadow, a vertical switching plane).
bool lineShadow(const Element& e, Kind kind, double x, double& lo, double& hi, std::vector<double>& breaks)
{
    if (!elementShadow(e, 1, x, lo, hi))
        return false;
    breaks.push_back(lo);
    breaks.push_back(hi);
    double ilo = 0, ihi = 0;
    if (kind == Kind::Nishimura && elementShadow(e, 1.0 / 9, x, ilo, ihi)) {
        breaks.push_back(ilo);
        breaks.push_back(ihi);
    }
    ySwitches(e, x, lo, hi, breaks);
    return true;
}

// Sum over the ray's terms of q f and its z-derivative, minus T0.
struct RayField {
    const OracleScene& scene;
    Kind kind;
    std::vector<const RayTerm*> terms;

    double value(double z, double* slope = nullptr) const
    {
        double sum = -scene.threshold, ds = 0;
        for (const RayTerm* t : terms) {
            double dudz = 0;
            const Profile p = profile(kind, t->u(z, &dudz));
            sum += t->density() * p.f;
            ds += t->density() * p.dfdu * dudz;
        }
        if (slope)
            *slope = ds;
        return sum;
    }
};

// A root of g in [a, b] where g(a) and g(b) differ in sign (Illinois, then bisection if it stalls).
template <typename G>
double bracketedRoot(const G& g, double a, double b, double ga, double gb)
{
    int side = 0;
    for (int it = 0; it < 200; ++it) {
        const double width = b - a;
        if (!(width > 4 * std::numeric_limits<double>::epsilon() * std::max(std::fabs(a), std::fabs(b))))
            break;
        double m = (a * gb - b * ga) / (gb - ga);
        if (!(m > a && m < b) || it % 8 == 7)
            m = 0.5 * (a + b); // a bisection now and then bounds the iterations whatever the shape
        const double gm = g(m);
        if (gm == 0)
            return m;
        if ((gm > 0) == (ga > 0)) {
            a = m;
            ga = gm;
            if (side == -1)
                gb *= 0.5;
            side = -1;
        } else {
            b = m;
            gb = gm;
            if (side == 1)
                ga *= 0.5;
            side = 1;
        }
    }
    return 0.5 * (a + b);
}

// The length of {F > 0} and the number of sign changes on [z0, z1], from samples `step` apart: a sign change
// between samples is one root; an extremum between them (a sign change of F', which is continuous for these
// C1 kernels) at which F crosses 0 is a pair.
void sampledPiece(const RayField& field, double z0, double z1, double step, RayLength& out)
{
    const int n = std::clamp(int(std::ceil((z1 - z0) / step)), 2, 4096);
    double za = z0, sa = 0;
    double fa = field.value(za, &sa);
    for (int k = 1; k <= n; ++k) {
        const double zb = k == n ? z1 : z0 + (z1 - z0) * k / n;
        double sb = 0;
        const double fb = field.value(zb, &sb);
        const bool pa = fa > 0, pb = fb > 0;
        auto f = [&](double z) { return field.value(z); };
        if (pa != pb) {
            const double r = bracketedRoot(f, za, zb, fa, fb);
            out.length += pa ? r - za : zb - r;
            out.roots += 1;
        } else if ((sa > 0) != (sb > 0) && sa != 0 && sb != 0) {
            auto slope = [&](double z) {
                double s = 0;
                field.value(z, &s);
                return s;
            };
            const double zc = bracketedRoot(slope, za, zb, sa, sb);
            const double fc = field.value(zc);
            if ((fc > 0) != pa) {
                const double r1 = bracketedRoot(f, za, zc, fa, fc), r2 = bracketedRoot(f, zc, zb, fc, fb);
                out.length += pa ? (r1 - za) + (zb - r2) : r2 - r1;
                out.roots += 2;
            } else if (pa) {
                out.length += zb - za;
            }
        } else if (pa) {
            out.length += zb - za;
        }
        za = zb;
        fa = fb;
        sa = sb;
    }
}

// A ray's term with the z-interval where the ray lies in its influence region.
struct RayBall {
    const RayTerm* term;
    double zLo, zHi;
};

// Bounds of F over the ray piece [a, b]: each term's range from the smallest and largest u there (f
// decreases; u is convex along a line, so its largest value is at an end). A negative term's bounds are the
// other way round; positive collects the upper bound of the positive terms alone.
void pieceBounds(const RayField& field, const std::vector<RayBall>& balls, double a, double b, double& lo, double& hi,
                 double& positive)
{
    lo = hi = positive = -field.scene.threshold;
    for (const RayBall& rb : balls) {
        const RayTerm& t = *rb.term;
        const double fLeast = profile(field.kind, std::max(t.u(a), t.u(b))).f;
        const double fMost = profile(field.kind, t.minU(a, b)).f;
        const double q = t.density();
        if (q > 0) {
            lo += q * fLeast;
            hi += q * fMost;
            positive += q * fMost;
        } else {
            lo += q * fMost;
            hi += q * fLeast;
        }
    }
}

// Splits [a, b] until F is certainly positive or certainly not there, or the piece is short enough to sample.
void adaptivePiece(const RayField& field, const std::vector<RayBall>& balls, double a, double b, RayLength& out,
                   int depth = 0)
{
    std::vector<RayBall> active;
    double step = std::numeric_limits<double>::infinity();
    for (const RayBall& rb : balls)
        if (rb.zHi > a && rb.zLo < b) {
            active.push_back(rb);
            step = std::min(step, rb.term->zScale() / 16);
        }
    if (active.empty())
        return;
    double lo = 0, hi = 0, positive = 0;
    pieceBounds(field, active, a, b, lo, hi, positive);
    // Margins for rounding: the bounds are sums of a few dozen terms of size |q|, which may cancel.
    double size = 1 + field.scene.threshold;
    for (const RayBall& rb : active)
        size += std::fabs(rb.term->density());
    const double margin = 1e-12 * size;
    const bool last = hi < -margin || lo > margin || b - a <= 4 * step || depth >= 60;
    if (last) {
        // The pieces that end the recursion cover the ray.
        out.maxBound = std::max(out.maxBound, hi);
        out.positiveBound = std::max(out.positiveBound, positive);
    }
    if (hi < -margin)
        return;
    if (lo > margin) {
        out.length += b - a;
        return;
    }
    if (b - a <= 4 * step || depth >= 60) {
        RayField local{field.scene, field.kind, {}};
        for (const RayBall& rb : active)
            local.terms.push_back(rb.term);
        sampledPiece(local, a, b, step, out);
        return;
    }
    const double m = 0.5 * (a + b);
    adaptivePiece(field, active, a, m, out, depth + 1);
    adaptivePiece(field, active, m, b, out, depth + 1);
}

RayLength castRay(const OracleScene& scene, Kind kind, double x, double y, const std::vector<const Element*>& elements)
{
    RayLength out;
    // Where no positive term reaches, F <= -T0: the liquid lies within the positive terms' intervals.
    out.maxBound = out.positiveBound = -scene.threshold;
    std::vector<RayTerm> terms;
    terms.reserve(elements.size());
    std::vector<std::pair<double, double>> intervals;
    double zLo = std::numeric_limits<double>::infinity(), zHi = -zLo;
    std::vector<double> crossings;
    for (const Element* e : elements) {
        const RayTerm t = rayTerm(*e, x, y);
        crossings.clear();
        t.crossings(1, crossings);
        if (crossings.empty())
            continue;
        // The influence region's ends along the ray are the outermost crossings (u is convex).
        const auto [lo, hi] = std::minmax_element(crossings.begin(), crossings.end());
        terms.push_back(t);
        intervals.emplace_back(*lo, *hi);
        if (e->density > 0) {
            zLo = std::min(zLo, *lo);
            zHi = std::max(zHi, *hi);
        }
    }
    if (!(zLo < zHi))
        return out;
    std::vector<RayBall> rayBalls;
    for (size_t k = 0; k < terms.size(); ++k)
        rayBalls.push_back({&terms[k], intervals[k].first, intervals[k].second});
    const RayField field{scene, kind, {}};
    adaptivePiece(field, rayBalls, zLo, zHi, out);
    return out;
}

// The Lipschitz constants in y of F's largest value along the rays: from every term, and from the positive
// terms alone (which bound F from above by themselves).
struct Lipschitz {
    double all = 0, positive = 0;
};

class Integrator {
public:
    Integrator(const OracleScene& scene)
        : scene_(scene), kind_(kindOf(scene.kernel)), slope_(kernelSlopeBound(kind_)), elements_(elementsOf(scene))
    {
    }

    // Integral over y of the ray length along the line x, to absolute error about tolerance.
    Quadrature line(double x, double tolerance)
    {
        std::vector<const Element*> onLine;
        std::vector<double> lo, hi, breaks;
        std::vector<std::pair<double, double>> shadows; // the positive elements': where the liquid can be
        double smallest = INFINITY;
        for (const Element& e : elements_) {
            double l = 0, h = 0;
            if (lineShadow(e, kind_, x, l, h, breaks)) {
                onLine.push_back(&e);
                lo.push_back(l);
                hi.push_back(h);
                smallest = std::min(smallest, featureSize(e));
                if (e.density > 0)
                    shadows.emplace_back(l, h);
            }
        }
        if (shadows.empty())
            return {};
        sortUnique(breaks);
        const double density = tolerance / std::max(unionLength(shadows), 1e-300);
        std::vector<const Element*> scratch;
        auto ray = [&](double y) {
            scratch.clear();
            for (size_t k = 0; k < onLine.size(); ++k)
                if (y > lo[k] && y < hi[k])
                    scratch.push_back(onLine[k]);
            rays_.fetch_add(1, std::memory_order_relaxed);
            return castRay(scene_, kind_, x, y, scratch);
        };
        Quadrature total;
        for (size_t k = 0; k + 1 < breaks.size(); ++k) {
            const double a = breaks[k], b = breaks[k + 1];
            if (!(b > a))
                continue;
            Lipschitz lipschitz;
            bool liquid = false; // whether a positive element's shadow reaches the piece
            for (size_t j = 0; j < onLine.size(); ++j)
                if (hi[j] > a && lo[j] < b) {
                    const double q = onLine[j]->density, l = std::fabs(q) * slope_ * distanceSlope(*onLine[j]);
                    lipschitz.all += l;
                    if (q > 0) {
                        lipschitz.positive += l;
                        liquid = true;
                    }
                }
            if (!liquid)
                continue; // F <= -T0 on every ray of the piece
            for (const auto& [s0, s1, singular0, singular1] : smoothSpans(ray, a, b, smallest, lipschitz)) {
                const Quadrature q =
                    integratePiece([&](double y) { return ray(y).length; }, s0, s1, singular0, singular1, density);
                total.value += q.value;
                total.error += q.error;
            }
        }
        return total;
    }

    Quadrature volume(double tolerance)
    {
        // The liquid lies in the positive elements' shadows: they set the range of x and the span the
        // tolerance is spread on; a negative element's edges inside that range are breaks too.
        std::vector<double> candidates;
        std::vector<std::pair<double, double>> reaches;
        for (const Element& e : elements_) {
            const double reach = support(e, {1, 0, 0}, 1);
            candidates.push_back(e.center[0] - reach);
            candidates.push_back(e.center[0] + reach);
            if (e.density > 0)
                reaches.emplace_back(e.center[0] - reach, e.center[0] + reach);
            if (kind_ == Kind::Nishimura) {
                const double inner = support(e, {1, 0, 0}, 1.0 / 9);
                candidates.push_back(e.center[0] - inner);
                candidates.push_back(e.center[0] + inner);
            }
            xSwitches(e, candidates);
        }
        if (reaches.empty())
            return {};
        double from = INFINITY, to = -INFINITY;
        for (const auto& [l, h] : reaches) {
            from = std::min(from, l);
            to = std::max(to, h);
        }
        std::vector<double> breaks = {from, to};
        for (double c : candidates)
            if (c > from && c < to)
                breaks.push_back(c);
        sortUnique(breaks);
        const double span = unionLength(reaches);
        // The lines are asked for twenty times the accuracy the integral over x needs per unit of x, so that
        // their own errors cannot look like a wrong panel to it.
        const double lineTolerance = 0.05 * tolerance / span;
        const double density = 0.8 * tolerance / span;
        Quadrature total;
        auto lines = [&](const double* t, int n, double* out) {
            std::vector<Quadrature> q(static_cast<size_t>(n));
            tbb::parallel_for(0, n, [&](int k) { q[size_t(k)] = line(t[k], lineTolerance); });
            for (int k = 0; k < n; ++k)
                out[k] = q[size_t(k)].value;
        };
        for (size_t k = 0; k + 1 < breaks.size(); ++k) {
            const Quadrature q = adaptive(lines, breaks[k], breaks[k + 1], density);
            total.value += q.value;
            total.error += q.error;
        }
        return total;
    }

    uint64_t rays() const { return rays_.load(); }

private:
    struct Span {
        double a, b;
        bool singularA, singularB;
    };

    // Splits [a, b] at the silhouettes, where the ray's root count changes, found by bisection on the count
    // between probes. Between two probes that see no root a sliver of liquid can hide only if F's bound along
    // the rays, moved by the Lipschitz constant, reaches 0 somewhere between them (the bound from every term
    // with every term's constant, or the positive terms' bound with theirs: both hold, and a negative element
    // makes the second the weaker): then the gap is probed again, down to gaps a thousandth of the smallest
    // feature wide. A sliver narrower than that lies where the line passes within (1e-3 R)^2 / R of a
    // component's extreme, and all of them together hold under (1e-3 R)^4 / R of volume: far below any
    // tolerance the oracle is asked for.
    template <typename Ray>
    std::vector<Span> smoothSpans(const Ray& ray, double a, double b, double smallestFeature,
                                  const Lipschitz& lipschitz) const
    {
        // Probes a quarter of the smallest feature apart, at least four.
        const int probes = std::clamp(int(std::ceil((b - a) / (0.25 * smallestFeature))), 4, 64);
        std::vector<double> at(size_t(probes) + 1);
        std::vector<RayLength> seen(size_t(probes) + 1);
        for (int k = 0; k <= probes; ++k) {
            // Just inside the ends: on a shadow's edge the ray is tangent to an influence region.
            const double t = (k == 0 ? 1e-9 : k == probes ? 1 - 1e-9 : double(k) / probes);
            at[size_t(k)] = a + (b - a) * t;
            seen[size_t(k)] = ray(at[size_t(k)]);
        }
        const double resolution = 1e-15 * std::max({std::fabs(a), std::fabs(b), b - a});
        const double narrowest = 1e-3 * smallestFeature;
        std::vector<double> silhouettes;
        std::function<void(double, const RayLength&, double, const RayLength&)> scan =
            [&](double lo, const RayLength& rLo, double hi, const RayLength& rHi) {
                const double m = 0.5 * (lo + hi);
                if (rLo.roots != rHi.roots) {
                    if (m <= lo || m >= hi || hi - lo <= resolution) {
                        silhouettes.push_back(m);
                        return;
                    }
                } else if (rLo.roots != 0 || hi - lo <= narrowest ||
                           rLo.maxBound + rHi.maxBound + lipschitz.all * (hi - lo) < 0 ||
                           rLo.positiveBound + rHi.positiveBound + lipschitz.positive * (hi - lo) < 0) {
                    return;
                }
                const RayLength rm = ray(m);
                scan(lo, rLo, m, rm);
                scan(m, rm, hi, rHi);
            };
        for (int k = 0; k < probes; ++k)
            scan(at[size_t(k)], seen[size_t(k)], at[size_t(k + 1)], seen[size_t(k + 1)]);
        std::vector<Span> spans;
        double from = a;
        bool singularFrom = false;
        for (double s : silhouettes) {
            if (s > from)
                spans.push_back({from, s, singularFrom, true});
            from = s;
            singularFrom = true;
        }
        if (b > from)
            spans.push_back({from, b, singularFrom, false});
        return spans;
    }

    const OracleScene& scene_;
    Kind kind_;
    double slope_;
    std::vector<Element> elements_;
    std::atomic<uint64_t> rays_{0};
};

} // namespace

RayLength rayLength(const OracleScene& scene, double x, double y)
{
    const Kind kind = kindOf(scene.kernel);
    const std::vector<Element> elements = elementsOf(scene);
    std::vector<const Element*> onRay;
    std::vector<double> unused;
    for (const Element& e : elements) {
        double lo = 0, hi = 0;
        if (lineShadow(e, kind, x, lo, hi, unused) && y > lo && y < hi)
            onRay.push_back(&e);
    }
    return castRay(scene, kind, x, y, onRay);
}

OracleResult rayVolume(const OracleScene& scene, double relTolerance)
{
    OracleResult out;
    // A first pass to an absolute tolerance from the positive elements' influence volumes (which hold the
    // liquid) sets the scale of the second; without a positive element F <= -T0 everywhere.
    double scale = 0;
    for (const Element& e : elementsOf(scene))
        if (e.density > 0)
            scale += influenceVolume(e);
    if (!(scale > 0))
        return out;
    Integrator coarse(scene);
    Quadrature q = coarse.volume(1e-3 * scale);
    out.rays += coarse.rays();
    for (int pass = 0; pass < 4 && q.value < 1e-2 * scale; ++pass) {
        // A small liquid next to the elements' volumes: tighten until it is resolved relative to itself.
        scale *= 1e-3;
        Integrator again(scene);
        q = again.volume(1e-3 * scale);
        out.rays += again.rays();
    }
    if (q.value > 0) {
        Integrator fine(scene);
        q = fine.volume(relTolerance * q.value);
        out.rays += fine.rays();
    }
    out.volume = q.value;
    out.errorEstimate = q.error;
    return out;
}

} // namespace mv::oracle
