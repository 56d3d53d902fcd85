#include "graph/weights.h"

#include "graph/duty_coefficients.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace mv {

namespace {

// Local index of each ball of the set, and the set's adjacency in local indices.
struct LocalGraph {
    std::vector<std::vector<uint32_t>> neighbours;
};

LocalGraph localGraph(const MetaballGraph& graph, const std::vector<uint32_t>& set)
{
    std::unordered_map<uint32_t, uint32_t> local;
    local.reserve(set.size() * 2);
    for (uint32_t k = 0; k < set.size(); ++k)
        local.emplace(set[k], k);
    LocalGraph g;
    g.neighbours.resize(set.size());
    for (uint32_t k = 0; k < set.size(); ++k)
        for (uint32_t n : graph.neighbours[set[k]])
            if (auto it = local.find(n); it != local.end())
                g.neighbours[k].push_back(it->second);
    return g;
}

std::vector<char> movingInSet(const std::vector<uint32_t>& set, const std::vector<char>& moving)
{
    std::vector<char> m(set.size(), 0);
    bool any = false;
    for (size_t k = 0; k < set.size(); ++k)
        any |= (m[k] = set[k] < moving.size() && moving[set[k]] ? 1 : 0) != 0;
    if (!any)
        std::fill(m.begin(), m.end(), 1);
    return m;
}

std::vector<double> normalized(std::vector<double> d)
{
    double sum = 0;
    for (double v : d)
        sum += v;
    if (sum > 0)
        for (double& v : d)
            v /= sum;
    return d;
}

std::vector<int> localHops(const LocalGraph& g, const std::vector<char>& m)
{
    std::vector<int> dist(m.size(), -1);
    std::vector<uint32_t> frontier;
    for (uint32_t k = 0; k < m.size(); ++k)
        if (m[k]) {
            dist[k] = 0;
            frontier.push_back(k);
        }
    for (size_t head = 0; head < frontier.size(); ++head) {
        const uint32_t v = frontier[head];
        for (uint32_t w : g.neighbours[v])
            if (dist[w] < 0) {
                dist[w] = dist[v] + 1;
                frontier.push_back(w);
            }
    }
    return dist;
}

std::vector<double> walkDuties(const LocalGraph& g, const std::vector<char>& m, const std::vector<double>& c,
                               size_t graphBalls)
{
    const size_t n = m.size();
    // v = A^s m / exp(logV); d = (sum_s c_s A^s m) / exp(logD). Since A is symmetric, (A^s m)_j is
    // sum over moving i of (A^s)_ij, the walk counts of Sect. 4.2.
    std::vector<double> v(n), next(n), d(n, 0.0);
    for (size_t k = 0; k < n; ++k)
        v[k] = m[k] ? 1.0 : 0.0;
    double logV = 0, logD = 0;
    const size_t steps = dutyTerms(c.size(), graphBalls);
    for (size_t s = 0; s < steps; ++s) {
        if (s > 0) {
            double peak = 0;
            for (size_t k = 0; k < n; ++k) {
                double sum = 0;
                for (uint32_t w : g.neighbours[k])
                    sum += v[w];
                next[k] = sum;
                peak = std::max(peak, sum);
            }
            if (peak == 0)
                break;
            for (size_t k = 0; k < n; ++k)
                v[k] = next[k] / peak;
            logV += std::log(peak);
        }
        if (c[s] == 0)
            continue;
        if (logV > logD) {
            const double shrink = std::exp(logD - logV);
            for (double& x : d)
                x *= shrink;
            logD = logV;
        }
        const double scale = c[s] * std::exp(logV - logD);
        for (size_t k = 0; k < n; ++k)
            d[k] += scale * v[k];
    }
    return d;
}

} // namespace

std::vector<int> hopDistances(const MetaballGraph& graph, const std::vector<uint32_t>& set,
                              const std::vector<char>& moving)
{
    std::vector<char> m(set.size(), 0);
    for (size_t k = 0; k < set.size(); ++k)
        m[k] = set[k] < moving.size() && moving[set[k]] ? 1 : 0;
    return localHops(localGraph(graph, set), m);
}

std::vector<double> weightsOfSet(const MetaballGraph& graph, const std::vector<uint32_t>& set,
                                 const std::vector<char>& moving, const WeightOptions& options)
{
    if (set.empty())
        return {};
    if (options.scheme == WeightScheme::Equal)
        return std::vector<double>(set.size(), 1.0 / double(set.size()));
    const LocalGraph g = localGraph(graph, set);
    const std::vector<char> m = movingInSet(set, moving);
    if (options.scheme == WeightScheme::Walks)
        return normalized(walkDuties(g, m, options.coefficients, graph.balls));
    const std::vector<int> hops = localHops(g, m);
    std::vector<double> d(set.size(), 0.0);
    for (size_t k = 0; k < set.size(); ++k)
        if (hops[k] >= 0 && size_t(hops[k]) < options.coefficients.size())
            d[k] = options.coefficients[size_t(hops[k])];
    return normalized(d);
}

} // namespace mv
