#include "field/segment_distance.h"

namespace mv {

namespace {

double dot(const double u[3], const double v[3])
{
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

} // namespace

double segmentSegmentSq(const double c1[3], const double a1[3], const double c2[3], const double a2[3])
{
    // Segments p_k + s d_k, s in [0, 1], from c - a to c + a.
    double d1[3], d2[3], r[3];
    for (int k = 0; k < 3; ++k) {
        d1[k] = 2 * a1[k];
        d2[k] = 2 * a2[k];
        r[k] = (c1[k] - a1[k]) - (c2[k] - a2[k]);
    }
    const double aa = dot(d1, d1), ee = dot(d2, d2), f = dot(d2, r);
    double s = 0, t = 0;
    if (aa == 0) {
        t = ee == 0 ? 0.0 : std::clamp(f / ee, 0.0, 1.0);
    } else {
        const double c = dot(d1, r);
        if (ee == 0) {
            s = std::clamp(-c / aa, 0.0, 1.0);
        } else {
            // The unclamped nearest pair's s, clamped; then t for it, and s again when t had to be clamped.
            const double b = dot(d1, d2), denom = aa * ee - b * b;
            s = denom > 0 ? std::clamp((b * f - c * ee) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / ee;
            if (t < 0) {
                t = 0;
                s = std::clamp(-c / aa, 0.0, 1.0);
            } else if (t > 1) {
                t = 1;
                s = std::clamp((b - c) / aa, 0.0, 1.0);
            }
        }
    }
    double sq = 0;
    for (int k = 0; k < 3; ++k) {
        const double e = r[k] + s * d1[k] - t * d2[k];
        sq += e * e;
    }
    return sq;
}

} // namespace mv
