#include "ContextSignature.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace lps
{
namespace
{
constexpr int BlockSize = 64; // sources that share one breadth-first search, one bit each

/// Per-thread scratch kept across blocks and calls (its arrays are n long, so they are not rebuilt per block).
struct Scratch
{
  std::vector<std::uint64_t> reached;  // bit s: vertex reached by source s of the current block
  std::vector<std::uint64_t> arrivedA; // bits that reached the vertex at the previous hop / at this hop
  std::vector<std::uint64_t> arrivedB;
  std::vector<std::int32_t> touched; // vertices with reached != 0, to reset after the block
  std::vector<std::int32_t> frontier, next;
};

/// Context of the sources[0 .. count), count ≤ 64, by one bit-parallel breadth-first search: bit s of a vertex's
/// masks stands for source s, so one sweep over the block's neighbourhood serves 64 sources. Ring i's sums are
/// finished before ring i + 1 starts, so they take 64 × m doubles (first-level cache), not 64 × m × (nr + 1).
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
// The m-vector adds dominate; AVX2 where the processor has it (run-time dispatch), SSE2 elsewhere.
__attribute__((target_clones("avx2", "default")))
#endif
void contextOfBlock(const SparseRows& rings, const double* signature, int m, int numberOfRings,
  const std::int32_t* sources, int count, double* context, const std::int64_t* rowOf, Scratch& scratch,
  std::vector<double>& sums, std::vector<std::int64_t>& counts)
{
  const auto row = [rowOf](std::int32_t v) { return static_cast<std::size_t>(rowOf ? rowOf[v] : v); };
  const std::int64_t* rowStart = rings.rowStart.data();
  const std::int32_t* column = rings.column.data();
  std::uint64_t* reached = scratch.reached.data();
  std::uint64_t* arrived = scratch.arrivedA.data();  // bits that arrived at the frontier at the previous hop
  std::uint64_t* arriving = scratch.arrivedB.data(); // bits arriving at this hop
  const std::size_t width = static_cast<std::size_t>(m) * (numberOfRings + 1);

  std::vector<std::int32_t>& frontier = scratch.frontier;
  std::vector<std::int32_t>& next = scratch.next;
  frontier.clear();
  for (int s = 0; s < count; ++s)
  {
    const std::int32_t v = sources[s];
    const std::uint64_t bit = std::uint64_t(1) << s;
    reached[v] = bit; // sources are distinct vertices
    arrived[v] = bit;
    scratch.touched.push_back(v);
    frontier.push_back(v);
    std::memcpy(context + row(v) * width, signature + static_cast<std::size_t>(v) * m,
      sizeof(double) * m); // ring 0 is the vertex itself
  }
  for (int i = 1; i <= numberOfRings; ++i)
  {
    next.clear();
    for (const std::int32_t u : frontier)
    {
      const std::uint64_t bits = arrived[u];
      for (std::int64_t e = rowStart[u]; e < rowStart[u + 1]; ++e)
      {
        const std::int32_t w = column[e];
        const std::uint64_t fresh = bits & ~reached[w];
        if (fresh)
        {
          if (!arriving[w])
          {
            next.push_back(w);
          }
          if (!reached[w])
          {
            scratch.touched.push_back(w);
          }
          arriving[w] |= fresh;
          reached[w] |= fresh;
        }
      }
    }
    for (const std::int32_t u : frontier)
    {
      arrived[u] = 0;
    }
    // Ring i of source s: the vertices whose arriving mask holds bit s.
    std::fill(sums.begin(), sums.end(), 0.0);
    std::fill(counts.begin(), counts.end(), 0);
    for (const std::int32_t w : next)
    {
      const double* row = signature + static_cast<std::size_t>(w) * m;
      for (std::uint64_t bits = arriving[w]; bits; bits &= bits - 1)
      {
        const int s = __builtin_ctzll(bits);
        double* target = sums.data() + static_cast<std::size_t>(s) * m;
        for (int k = 0; k < m; ++k)
        {
          target[k] += row[k];
        }
        ++counts[s];
      }
    }
    for (int s = 0; s < count; ++s)
    {
      double* target = context + row(sources[s]) * width + static_cast<std::size_t>(i) * m;
      if (counts[s] == 0)
      {
        std::memcpy(target, target - m, sizeof(double) * m); // empty ring: repeat the last non-empty mean
        continue;
      }
      const double inverse = 1.0 / static_cast<double>(counts[s]);
      const double* sum = sums.data() + static_cast<std::size_t>(s) * m;
      for (int k = 0; k < m; ++k)
      {
        target[k] = sum[k] * inverse;
      }
    }
    std::swap(arrived, arriving); // this hop's arrivals drive the next hop
    frontier.swap(next);
  }
  for (const std::int32_t u : frontier)
  {
    arrived[u] = 0;
  }
  for (const std::int32_t t : scratch.touched)
  {
    reached[t] = 0;
  }
  scratch.touched.clear();
}

/// Vertices in Morton (Z-curve) order of their positions, so that 64 consecutive ones form a compact patch whose
/// balls overlap: the shared search then visits far fewer vertices than for a strip of 64 ids.
std::vector<std::int32_t> spatialOrder(const Points& positions)
{
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  std::vector<std::int32_t> order(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    order[i] = static_cast<std::int32_t>(i);
  }
  if (n == 0)
  {
    return order;
  }
  const Eigen::RowVector3d lo = positions.colwise().minCoeff();
  const double extent = std::max((positions.colwise().maxCoeff() - lo).maxCoeff(), 1e-300);
  const auto spread = [](std::uint64_t x) { // 21 bits → every third bit
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
  };
  std::vector<std::uint64_t> code(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::uint64_t c = 0;
    for (int a = 0; a < 3; ++a)
    {
      const double raw = (positions(i, a) - lo[a]) / extent;
      const double t = std::isfinite(raw) ? raw : 0.0; // NaN positions only lose locality
      c |= spread(static_cast<std::uint64_t>(std::clamp(t, 0.0, 1.0) * 2097151.0)) << a;
    }
    code[i] = c;
  }
  std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) { return code[a] < code[b]; });
  return order;
}
} // namespace

void contextSignature(const SparseRows& rings, const Points* positions, const double* signature, int m,
  int numberOfRings, double* context, const ParallelFor& parallelFor, const ProgressCallback& progress,
  std::size_t sourceCount, const std::int64_t* rowOf)
{
  if (m < 1 || numberOfRings < 0)
  {
    throw std::invalid_argument("the context needs m ≥ 1 levels and nr ≥ 0 rings, got m = " + std::to_string(m) +
      ", nr = " + std::to_string(numberOfRings));
  }
  const std::size_t n = rings.rows();
  if (positions && static_cast<std::size_t>(positions->rows()) != n)
  {
    throw std::invalid_argument("the positions do not match the rings' vertex count");
  }
  std::vector<std::int32_t> order;
  if (positions)
  {
    order = spatialOrder(*positions);
  }
  else
  {
    order.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      order[i] = static_cast<std::int32_t>(i);
    }
  }
  if (sourceCount < n)
  {
    order.erase(std::remove_if(order.begin(), order.end(),
                  [sourceCount](std::int32_t v) { return static_cast<std::size_t>(v) >= sourceCount; }),
      order.end());
  }
  const std::size_t sources = order.size();
  const std::size_t blocks = (sources + BlockSize - 1) / BlockSize;
  // Progress (and cancellation) from the calling thread only, between slices of blocks.
  const std::size_t slices = progress ? 20 : 1;
  for (std::size_t slice = 0; slice < slices; ++slice)
  {
    const std::size_t sliceBegin = blocks * slice / slices, sliceEnd = blocks * (slice + 1) / slices;
    parallelFor(sliceEnd - sliceBegin, [&](std::size_t begin, std::size_t end) {
      thread_local Scratch scratch;
      if (scratch.reached.size() != n)
      {
        scratch.reached.assign(n, 0);
        scratch.arrivedA.assign(n, 0);
        scratch.arrivedB.assign(n, 0);
        scratch.touched.clear();
      }
      std::vector<double> sums(static_cast<std::size_t>(BlockSize) * m);
      std::vector<std::int64_t> counts(BlockSize);
      for (std::size_t b = sliceBegin + begin; b < sliceBegin + end; ++b)
      {
        const std::size_t first = b * BlockSize;
        const int count = static_cast<int>(std::min<std::size_t>(BlockSize, sources - first));
        contextOfBlock(
          rings, signature, m, numberOfRings, order.data() + first, count, context, rowOf, scratch, sums, counts);
      }
    });
    if (progress && !progress(static_cast<double>(slice + 1) / slices))
    {
      throw Cancelled();
    }
  }
}

} // namespace lps
