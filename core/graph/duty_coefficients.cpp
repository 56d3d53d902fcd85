#include "graph/duty_coefficients.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace mv {

std::optional<CoefficientProblem> coefficientProblem(const std::vector<double>& coefficients)
{
    if (coefficients.empty())
        return CoefficientProblem{0, "must hold at least c_0"};
    for (size_t s = 0; s < coefficients.size(); ++s) {
        if (!std::isfinite(coefficients[s]))
            return CoefficientProblem{s, "must be a finite number"};
        if (coefficients[s] < 0)
            return CoefficientProblem{s, "must be >= 0"};
    }
    if (!(coefficients[0] > 0))
        return CoefficientProblem{0, "c_0 must be > 0"};
    return std::nullopt;
}

std::optional<std::vector<double>> parseCoefficientList(const std::string& text, std::string* bad)
{
    std::vector<double> c;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        const char* first = item.data();
        const char* last = item.data() + item.size();
        while (first < last && *first == ' ')
            ++first;
        while (last > first && last[-1] == ' ')
            --last;
        double v = 0;
        const auto r = std::from_chars(first, last, v);
        if (first == last || r.ec != std::errc() || r.ptr != last) {
            if (bad)
                *bad = item;
            return std::nullopt;
        }
        c.push_back(v);
    }
    return c;
}

} // namespace mv
