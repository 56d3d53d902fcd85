// metavol graph: the metaball graph of a frame (paper Sect. 4.1): Condition I edges, sets (printed as
// "components"), and for small scenes the adjacency matrix and the connection matrix C = I + A + ... + A^(n-1)
// with its block form.
#include "command_common.h"
#include "commands.h"

#include "graph/connection_matrix.h"

#include <iostream>
#include <sstream>

namespace mv::app {

namespace {

struct GraphOptions {
    CommonOptions common;
    uint64_t edgeBudget = kDefaultEdgeBudget;
};

// JSON is written by hand: C's entries pass 2^64 quickly, and JSON numbers may have any number of digits.
template <typename Row>
void writeMatrix(std::ostream& out, const std::vector<Row>& m, const char* indent)
{
    out << "[";
    for (size_t r = 0; r < m.size(); ++r) {
        out << (r ? ",\n" : "\n") << indent << "  [";
        for (size_t c = 0; c < m[r].size(); ++c)
            out << (c ? ", " : "") << m[r][c];
        out << "]";
    }
    out << (m.empty() ? "]" : "\n" + std::string(indent) + "]");
}

template <typename List>
void writeList(std::ostream& out, const List& list)
{
    out << "[";
    for (size_t k = 0; k < list.size(); ++k)
        out << (k ? ", " : "") << list[k];
    out << "]";
}

void writeJson(std::ostream& out, const MetaballGraph& g, const Partition& sets)
{
    out << "{\n  \"balls\": " << g.balls << ",\n  \"edges\": [";
    for (size_t e = 0; e < g.edges.size(); ++e)
        out << (e ? ", " : "") << "[" << g.edges[e].first << ", " << g.edges[e].second << "]";
    out << "],\n  \"components\": [";
    for (size_t c = 0; c < sets.size(); ++c) {
        out << (c ? ", " : "");
        writeList(out, sets[c]);
    }
    out << "]";
    if (g.balls <= kMaxDenseBalls) {
        const std::vector<uint32_t> order = setOrder(sets);
        const BigMatrix c = connectionMatrix(g);
        out << ",\n  \"adjacency\": ";
        writeMatrix(out, adjacencyMatrix(g), "  ");
        out << ",\n  \"connection\": ";
        writeMatrix(out, c, "  ");
        out << ",\n  \"block_order\": ";
        writeList(out, order);
        out << ",\n  \"connection_blocks\": ";
        writeMatrix(out, permuteSymmetric(c, order), "  ");
    }
    out << "\n}\n";
}

void writeText(std::ostream& out, const std::string& path, int frame, const MetaballGraph& g, const Partition& sets,
               bool capsules)
{
    // With capsules the distance is between skeletons (docs/cli.md); a point scene's line names the centres'.
    out << "scene " << path << ", frame " << frame << ": " << g.balls << " balls, " << g.edges.size()
        << (capsules ? " edges (Condition I: the skeletons closer than R_i + R_j), "
                     : " edges (Condition I: |c_i - c_j| < R_i + R_j), ")
        << sets.size() << " component(s)\n";
    for (size_t c = 0; c < sets.size(); ++c) {
        out << "  component " << c << ": ";
        writeList(out, sets[c]);
        out << "\n";
    }
    if (g.balls > kMaxDenseBalls) {
        out << "(matrices are shown for at most " << kMaxDenseBalls << " balls)\n";
        return;
    }
    const std::vector<uint32_t> order = setOrder(sets);
    const BigMatrix c = connectionMatrix(g);
    auto print = [&](const char* title, const auto& m) {
        out << title << "\n";
        for (const auto& row : m) {
            out << " ";
            for (const auto& v : row)
                out << " " << v;
            out << "\n";
        }
    };
    print("adjacency A:", adjacencyMatrix(g));
    print("connection C = I + A + ... + A^(n-1):", c);
    out << "block order: ";
    writeList(out, order);
    out << "\n";
    print("C with rows and columns in block order (one block per set):", permuteSymmetric(c, order));
}

int run(const GraphOptions& o)
{
    ThreadLimit limit(o.common.threads);
    const Scene scene = loadScene(o.common);
    const MetaballGraph g = namingScene(
        o.common.scenePath, [&] { return buildMetaballGraph(scene.ballsAtFrame(o.common.frame), o.edgeBudget); });
    const Partition sets = connectedComponents(g);
    std::ostringstream out;
    if (o.common.json)
        writeJson(out, g, sets);
    else
        writeText(out, o.common.scenePath, o.common.frame, g, sets, scene.hasCapsules());
    std::cout << out.str();
    return 0;
}

} // namespace

Action addGraphCommand(CLI::App& app)
{
    auto o = std::make_shared<GraphOptions>();
    CLI::App* cmd =
        app.add_subcommand("graph", "the metaball graph of a frame: edges, components, matrices (Sect. 4.1)");
    addSceneArgument(*cmd, o->common);
    addFrameOption(*cmd, o->common);
    cmd->add_option("--edge-budget", o->edgeBudget,
                    "refuse a graph with more edges than this (16 bytes each in memory, about 20 printed)")
        ->check(positiveNumber())
        ->capture_default_str();
    addThreadsOption(*cmd, o->common);
    cmd->add_flag("--json", o->common.json,
                  "print balls, edges, components and, for n <= 64, adjacency and connection (keys as in CLI.md), "
                  "plus block_order and connection_blocks");
    return [o] { return run(*o); };
}

} // namespace mv::app
