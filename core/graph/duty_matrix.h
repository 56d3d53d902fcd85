#pragma once
#include "graph/metaball_graph.h"

#include <vector>

namespace mv {

// G = c_0 I + c_1 A + c_2 A^2 + ... (paper Sect. 4.2), dense, for display: g_ij is ball j's duty when ball i
// moves, before the row sums of the moving balls are normalised into weights. It sums the terms the solver's
// weights sum (dutyTerms). Throws InputError past kMaxDenseBalls (connection_matrix.h); entries grow like
// degree^s.
std::vector<std::vector<double>> dutyMatrix(const MetaballGraph& graph, const std::vector<double>& coefficients);

} // namespace mv
