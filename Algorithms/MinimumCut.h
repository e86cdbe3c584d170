// Minimum s–t cut of a graph with non-negative capacities (Boykov–Kolmogorov maximum flow).
//
// Used by the segment-boundary smoothing (SegmentBoundaries.h) to solve one alpha-expansion move. Boykov and
// Kolmogorov's algorithm (2004) grows a search tree from the source and one from the sink and keeps them between
// augmentations (orphans are re-adopted, not regrown), which on the band graphs of a mesh is many times faster than
// rebuilding a level graph per phase. The side it reports is the set of nodes reachable from the source in the
// final residual graph: the minimal minimum cut, unique whatever order the edges were added in.
#pragma once

#include <cstdint>
#include <vector>

namespace lps
{

class MinimumCut
{
public:
  /// A graph of `nodes` nodes and no edges; the source and the sink are two further nodes, source() and sink().
  explicit MinimumCut(std::int32_t nodes);

  std::int32_t source() const { return this->Nodes; }
  std::int32_t sink() const { return this->Nodes + 1; }

  /// Adds capacity `forward` from a to b and `backward` from b to a (finite, ≥ 0; a ≠ b; either end may be the
  /// source or the sink). Throws std::invalid_argument otherwise.
  void addEdge(std::int32_t a, std::int32_t b, double forward, double backward = 0.0);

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

  std::int32_t Nodes;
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
