#include "graph/duty_matrix.h"

#include "error.h"
#include "graph/connection_matrix.h"
#include "graph/duty_coefficients.h"

#include <string>

namespace mv {

std::vector<std::vector<double>> dutyMatrix(const MetaballGraph& graph, const std::vector<double>& coefficients)
{
    const size_t n = graph.balls;
    if (n > kMaxDenseBalls)
        throw InputError("the matrix G is shown for at most " + std::to_string(kMaxDenseBalls) + " balls, not " +
                         std::to_string(n));
    std::vector<std::vector<double>> g(n, std::vector<double>(n, 0.0));
    // power = A^s, one sparse product with the neighbour lists per step.
    std::vector<std::vector<double>> power(n, std::vector<double>(n, 0.0));
    for (size_t i = 0; i < n; ++i)
        power[i][i] = 1.0;
    for (size_t s = 0; s < dutyTerms(coefficients.size(), n); ++s) {
        if (s > 0) {
            std::vector<std::vector<double>> next(n, std::vector<double>(n, 0.0));
            for (size_t i = 0; i < n; ++i)
                for (size_t k = 0; k < n; ++k)
                    if (power[i][k] != 0)
                        for (uint32_t j : graph.neighbours[k])
                            next[i][j] += power[i][k];
            power.swap(next);
        }
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j < n; ++j)
                g[i][j] += coefficients[s] * power[i][j];
    }
    return g;
}

} // namespace mv
