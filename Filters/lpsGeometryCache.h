// The filters' one cache of mesh operators: a value built from an input mesh (G and the topology, the robust
// operators, the eigenpairs, the one-rings) kept while the input's geometry (GeometryKey: the points' and cells'
// modification times and counts) is the one it was built on and the value still fits the filter's settings. A
// filter that runs again on the same mesh with other levels, times or rings then reuses it.
#pragma once

#include "lpsVTKMeshConversion.h"

#include <memory>

class vtkPolyData;

namespace lps
{
namespace adapters
{

template<typename Value>
class GeometryCache
{
public:
  /// The kept value when input's geometry is the one it was built on and fits(value) holds, else build()'s (the old
  /// value freed first: it can be large). build may throw (Cancelled, say): nothing is kept then.
  template<typename Fits, typename Build>
  Value& require(vtkPolyData* input, const Fits& fits, const Build& build)
  {
    const GeometryKey key(input);
    this->Reused = this->Kept && this->Key == key && fits(*this->Kept);
    if (!this->Reused)
    {
      this->Kept.reset();
      this->Kept.reset(new Value(build()));
      this->Key = key;
    }
    return *this->Kept;
  }

  /// Whether the last require() reused the kept value.
  bool reused() const { return this->Reused; }

  /// The kept value, or nullptr.
  Value* value() const { return this->Kept.get(); }

  void release()
  {
    this->Kept.reset();
    this->Reused = false;
  }

private:
  GeometryKey Key;
  std::unique_ptr<Value> Kept;
  bool Reused = false;
};

} // namespace adapters
} // namespace lps
