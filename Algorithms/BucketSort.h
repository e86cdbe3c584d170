// Sorting many items whose keys start with a small integer (a vertex): a counting sort into one bucket per value,
// then each bucket, a handful of items, sorted on its own. Linear in the items where one global sort costs
// n log n and scatters over the whole array; used for a mesh's sides and corners (HoleCaps.cxx,
// ConnectedSegments.cxx).
#pragma once

#include "Types.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace lps
{

/// The items that forEach produces, ordered by bucketOf(item) and, within a bucket, by less.
/// Inputs:  buckets      bucketOf(item) < buckets for every item
///          forEach      forEach(visit) calls visit(item) for every item, in the same order each time (it runs
///                       twice: to count, then to place)
///          bucketOf     the item's bucket, an integer in [0, buckets)
///          less         a strict weak order within a bucket (std::sort's)
///          parallelFor  sorts the buckets concurrently (the result does not depend on it)
/// Output:  the sorted items; within a bucket, what std::sort makes of them in the order forEach produced them.
template<typename Item, typename ForEach, typename BucketOf, typename Less>
LargeVector<Item> bucketSorted(std::size_t buckets, const ForEach& forEach, const BucketOf& bucketOf, const Less& less,
  const ParallelFor& parallelFor = serialFor)
{
  LargeVector<std::int64_t> start(buckets + 1, 0);
  forEach([&](const Item& item) { ++start[static_cast<std::size_t>(bucketOf(item)) + 1]; });
  std::partial_sum(start.begin(), start.end(), start.begin());
  LargeVector<Item> items(static_cast<std::size_t>(start.back()));
  {
    LargeVector<std::int64_t> at(start.begin(), start.end() - 1);
    forEach([&](const Item& item) { items[static_cast<std::size_t>(at[bucketOf(item)]++)] = item; });
  }
  parallelFor(buckets, [&](std::size_t first, std::size_t last) {
    for (std::size_t b = first; b < last; ++b)
    {
      std::sort(items.begin() + start[b], items.begin() + start[b + 1], less);
    }
  });
  return items;
}

} // namespace lps
