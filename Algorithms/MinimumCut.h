// Minimum s–t cut of a graph with non-negative capacities (push-relabel, then Boykov–Kolmogorov maximum flow).
//
// Used by the segment-boundary smoothing (SegmentBoundaries.h) to solve one alpha-expansion move. Boykov and
// Kolmogorov's algorithm (2004) grows a search tree from the source and one from the sink and keeps them between
// augmentations (orphans are re-adopted, not regrown), which on the band graphs of a mesh is many times faster than
// rebuilding a level graph per phase. The side it reports is the set of nodes reachable from the source in the
// final residual graph: the minimal minimum cut, unique whatever order the edges were added in.
//
// By default a push-relabel phase (Goldberg and Tarjan 1988: first in, first out, with global relabelling by a
// breadth-first search from the nodes with sink capacity) runs first and the search trees finish. Each augmenting
// path carries one small data term from inside a band to its boundary, so on wide bands the paths grow long (52
// arcs on average on the 1M-vertex benchmark sphere, 21 at 100k); push-relabel moves the excess of many nodes along
// one arc at once. Whatever flow it leaves is a preflow, whose excess becomes source capacity where it sits: every
// cut keeps its capacity, so the minimal minimum cut is the same, and the search trees find it. The cuts' time, one
// thread, on the benchmark spheres' smoothing: 0.039 s against 0.036–0.039 s with the search trees alone (100k
// vertices), 0.421–0.429 s against 0.648–0.652 s (1M); the 114 `.seg` files of the 57 Princeton benchmark models in
// both signature modes, and those of the spheres, are byte-identical either way.
//
// The search trees are kept beside Boost.Graph's boykov_kolmogorov_max_flow because they are faster on this
// project's graphs. Measured on every graph the boundary smoothing solves (recorded from the default `lps segment`
// runs; graph building, solve and reading the side, one thread, best of 11 over 3–5 runs), this class without the
// push-relabel phase against Boost with a compressed-sparse-row graph: cow 1.36 / 1.38 ms, PSB 307 33.8 / 37.9 ms,
// armadillo 38.2 / 44.0 ms, bunny00 86.2 / 93.4 ms; Boost's adjacency_list form took 1.8–2.1× as long. Boost was
// faster only on the 1M-vertex benchmark sphere (133.8 / 83.2 ms, under 1% of that run's 6.7 s). Both gave the same
// flow (to 1e-14) and the same source side on all 329 graphs, and the same labels through the whole smoothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lps
{

class MinimumCut
{
public:
  enum class Method
  {
    PushRelabelFirst, ///< push-relabel, then the search trees (the default; see above)
    SearchTrees       ///< Boykov and Kolmogorov's search trees alone
  };

  /// A graph of `nodes` nodes and no edges; the source and the sink are two further nodes, source() and sink().
  explicit MinimumCut(std::int32_t nodes, Method method = Method::PushRelabelFirst);

  std::int32_t source() const { return this->Nodes; }
  std::int32_t sink() const { return this->Nodes + 1; }

  /// Adds capacity `forward` from a to b and `backward` from b to a (finite, ≥ 0; a ≠ b; either end may be the
  /// source or the sink). Throws std::invalid_argument otherwise.
  void addEdge(std::int32_t a, std::int32_t b, double forward, double backward = 0.0);

  /// The push-relabel phase stops after this many arc visits (default: 64 × (nodes + arcs)), and the search trees
  /// finish from its preflow: the cut is the same whatever the bound (0: the search trees do all the work).
  void setPushRelabelWorkBound(std::size_t visits) { this->WorkBound = visits; }

  /// The maximum flow from source to sink, which is the capacity of a minimum cut. Call once.
  double solve();

  /// After solve(): whether node v (0..nodes−1) is on the source side of the minimal minimum cut.
  bool onSourceSide(std::int32_t v) const { return this->Tree[v] == SourceTree; }

private:
  enum : std::int8_t
  {
    Free = 0,
    SourceTree = 1,
    SinkTree = 2
  };
  static constexpr std::int32_t TerminalParent = -1, NoParent = -2;

  bool residualTowards(std::int32_t arc, std::int8_t tree) const;
  /// The distance from v to its tree's terminal along parents, or -1 when the path ends at an orphan.
  std::int32_t rootDepth(std::int32_t v);
  void augment(std::int32_t middle);
  void adopt(std::int32_t orphan);
  /// Pushes the source capacities' excess towards the sink capacities (Terminal before the search trees start), until
  /// no excess can reach one or the work passes a bound; excess left becomes source capacity.
  void pushRelabel();

  std::int32_t Nodes;
  Method Algorithm;
  std::size_t WorkBound = static_cast<std::size_t>(-1); // -1: the default bound
  double Flow = 0.0, Tolerance = 0.0;
  // Arc 2k and 2k + 1 are twins (each the other's reverse); Head/Next list each node's outgoing arcs.
  std::vector<std::int32_t> Head, Next, To;
  std::vector<double> Capacity;
  std::vector<double> FromSource, ToSink; // terminal capacities; solve() nets them into Terminal
  std::vector<double> Terminal;           // > 0: residual from the source, < 0: residual to the sink
  std::vector<std::int8_t> Tree;
  std::vector<std::int32_t> Parent;       // the arc from a node to its parent, TerminalParent or NoParent
  std::vector<std::int32_t> Stamp, Depth; // when Depth was last known right, and its value
  std::int32_t Time = 0;
  std::vector<std::int32_t> Orphans;
  std::vector<char> Active;
  std::vector<std::int32_t> Queue;
};

} // namespace lps
