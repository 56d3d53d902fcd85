// Scene.graph: the metaball graph of a frame (paper Sect. 4.1), as metavol graph --json.
#include "arrays.h"
#include "bindings.h"

#include "graph/connection_matrix.h"
#include "graph/metaball_graph.h"

namespace py = pybind11;

namespace mv::python {

namespace {

struct Graph {
    size_t balls = 0;
    py::array_t<int64_t> edges; // (E, 2), i < j, sorted
    py::list components;        // int64 arrays, each sorted, ordered by their smallest index
    MetaballGraph graph;        // kept for the matrices
};

py::array_t<int64_t> edgeArray(const MetaballGraph& g)
{
    std::vector<int64_t> e(g.edges.size() * 2);
    for (size_t k = 0; k < g.edges.size(); ++k) {
        e[2 * k] = g.edges[k].first;
        e[2 * k + 1] = g.edges[k].second;
    }
    return arrayOf(std::move(e), {py::ssize_t(g.edges.size()), 2});
}

py::list setList(const Partition& sets)
{
    py::list out;
    for (const auto& set : sets)
        out.append(arrayOf(std::vector<int64_t>(set.begin(), set.end()), {py::ssize_t(set.size())}));
    return out;
}

Graph graphOf(const Scene& scene, int frame, uint64_t edgeBudget)
{
    checkFrame(scene, frame);
    Graph g;
    {
        const std::vector<Ball> balls = scene.ballsAtFrame(frame);
        py::gil_scoped_release release;
        g.graph = buildMetaballGraph(balls, edgeBudget);
    }
    g.balls = g.graph.balls;
    g.edges = edgeArray(g.graph);
    g.components = setList(connectedComponents(g.graph));
    return g;
}

// A as int64 (N, N); only for graphs small enough to print as the command line does.
py::array_t<int64_t> adjacency(const Graph& g)
{
    std::vector<int64_t> a(g.balls * g.balls, 0);
    for (const auto& [i, j] : g.graph.edges)
        a[i * g.balls + j] = a[j * g.balls + i] = 1;
    return arrayOf(std::move(a), {py::ssize_t(g.balls), py::ssize_t(g.balls)});
}

// C = I + A + ... + A^(n-1) in exact integers: Python ints, since the entries pass 2^64.
py::list connection(const Graph& g)
{
    if (g.balls > kMaxDenseBalls)
        throw py::value_error("connection: the matrix is given for at most " + std::to_string(kMaxDenseBalls) +
                              " balls, this graph has " + std::to_string(g.balls));
    py::list rows;
    for (const auto& row : connectionMatrix(g.graph)) {
        py::list r;
        for (const auto& v : row)
            r.append(py::int_(py::str(v.str())));
        rows.append(r);
    }
    return rows;
}

} // namespace

void bindGraph(py::module_& m)
{
    py::class_<Graph>(m, "Graph", "The metaball graph: an edge where Condition I holds (paper Sect. 4.1).")
        .def_readonly("balls", &Graph::balls)
        .def_readonly("edges", &Graph::edges, "(E, 2) int64: pairs i < j, sorted")
        .def_readonly("components", &Graph::components,
                      "the sets: int64 arrays of ball indices, each sorted, ordered by their smallest index")
        .def_property_readonly("adjacency", &adjacency, "A, (N, N) int64")
        .def_property_readonly("connection", &connection, "C = I + A + ... + A^(n-1), exact (n <= 64)")
        .def("__repr__", [](const Graph& g) {
            return "<metavol.Graph " + std::to_string(g.balls) + " balls, " + std::to_string(g.graph.edges.size()) +
                   " edges, " + std::to_string(py::len(g.components)) + " component(s)>";
        });
    auto scene = py::reinterpret_borrow<py::class_<Scene>>(m.attr("Scene"));
    scene.def("graph", &graphOf, py::arg("frame") = 0, py::arg("edge_budget") = kDefaultEdgeBudget,
              "The metaball graph of a frame: edges and components, as metavol graph --json.");
}

} // namespace mv::python
