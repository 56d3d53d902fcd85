#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace mv {

// What is wrong with c_0, c_1, ... as the coefficients of G = sum c_s A^s (paper Sect. 4.2): each must be
// finite and >= 0, and c_0 > 0 so that every ball keeps a share of its own set's change.
struct CoefficientProblem {
    size_t index = 0;   // the offending coefficient (0 for an empty list)
    std::string reason; // e.g. "must be >= 0"
};

// The one rule, for the scene reader, the command line, the animation and the window; nullopt when fine.
std::optional<CoefficientProblem> coefficientProblem(const std::vector<double>& coefficients);

// How many terms c_0 I .. c_(k-1) A^(k-1) of G a graph of `balls` balls sums: G stops at A^(N-1) (the
// connection matrix's last power, Sect. 4.1), and coefficients past the list are 0.
inline size_t dutyTerms(size_t coefficients, size_t balls)
{
    return coefficients < balls ? coefficients : balls;
}

// "4, 4, 2, 1" or "4,4,2,1" as numbers; nullopt with the item that is not a number in `bad`.
std::optional<std::vector<double>> parseCoefficientList(const std::string& text, std::string* bad = nullptr);

} // namespace mv
