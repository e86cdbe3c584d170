#include "GatheredSurface.h"

#include "MessageReader.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace lps
{

void GatheredSurface::gather(DistributedSurface built)
{
  this->Surface = std::move(built);
  this->Surface.finishHalo(); // the piece's points owned elsewhere get their rows through the halo exchange
  const DistributedSurface& surface = this->Surface;
  const Communicator& group = surface.group();
  const std::size_t owned = surface.ownedCount();
  const std::vector<std::int64_t>& ids = surface.globalIds();
  const Points local = surface.positions();
  const Triangles triangles = surface.triangles();
  // To process 0: [owned count, the owned ids, then the kept triangles' corner ids] and the owned positions.
  std::vector<std::vector<std::int64_t>> idsOut(static_cast<std::size_t>(group.size()));
  std::vector<std::vector<double>> xyzOut(static_cast<std::size_t>(group.size()));
  std::vector<std::int64_t>& message = idsOut[0];
  message.push_back(static_cast<std::int64_t>(owned));
  message.insert(message.end(), ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(owned));
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    // Every process that owns a corner holds the triangle: the owner of its lowest-id corner sends it.
    Eigen::Index lowest = 0;
    for (Eigen::Index c = 1; c < 3; ++c)
    {
      if (ids[static_cast<std::size_t>(triangles(t, c))] < ids[static_cast<std::size_t>(triangles(t, lowest))])
      {
        lowest = c;
      }
    }
    if (static_cast<std::size_t>(triangles(t, lowest)) < owned)
    {
      for (Eigen::Index c = 0; c < 3; ++c)
      {
        message.push_back(ids[static_cast<std::size_t>(triangles(t, c))]);
      }
    }
  }
  xyzOut[0].assign(local.data(), local.data() + 3 * owned);
  const auto idsIn = group.allToAll(idsOut);
  const auto xyzIn = group.allToAll(xyzOut);
  if (group.rank() != 0)
  {
    return;
  }
  std::vector<std::int64_t> all;
  for (const auto& from : idsIn)
  {
    MessageReader<std::int64_t> in(from);
    const std::size_t count = in.nextSize();
    const std::int64_t* owned = in.take(count);
    all.insert(all.end(), owned, owned + count);
  }
  std::sort(all.begin(), all.end());
  const auto rowOf = [&](std::int64_t id) {
    const auto at = std::lower_bound(all.begin(), all.end(), id);
    if (at == all.end() || *at != id)
    {
      throw std::logic_error("a triangle's corner is owned by no process");
    }
    return static_cast<std::int64_t>(at - all.begin());
  };
  this->Positions.resize(static_cast<Eigen::Index>(all.size()), 3);
  this->RowsOf.resize(idsIn.size());
  std::vector<std::int32_t> corners;
  for (std::size_t r = 0; r < idsIn.size(); ++r)
  {
    MessageReader<std::int64_t> in(idsIn[r]);
    MessageReader<double> xyz(xyzIn[r]);
    const std::size_t count = in.nextSize();
    for (std::size_t k = 0; k < count; ++k)
    {
      const std::int64_t row = rowOf(in.next());
      this->RowsOf[r].push_back(row);
      const double* position = xyz.take(3);
      for (int a = 0; a < 3; ++a)
      {
        this->Positions(row, a) = position[a];
      }
    }
    while (!in.done())
    {
      corners.push_back(static_cast<std::int32_t>(rowOf(in.next())));
    }
  }
  this->Corners = Eigen::Map<const Triangles>(corners.data(), static_cast<Eigen::Index>(corners.size() / 3), 3);
}

std::vector<double> GatheredSurface::gatherPiece(const double* pieceRows, int components) const
{
  const Communicator& group = this->Surface.group();
  const std::size_t width = static_cast<std::size_t>(components);
  const std::vector<std::int64_t>& pieceRow = this->Surface.ownedPieceRows();
  std::vector<std::vector<double>> out(static_cast<std::size_t>(group.size()));
  out[0].resize(pieceRow.size() * width);
  for (std::size_t v = 0; v < pieceRow.size(); ++v)
  {
    std::copy_n(pieceRows + static_cast<std::size_t>(pieceRow[v]) * width, width,
      out[0].begin() + static_cast<std::ptrdiff_t>(v * width));
  }
  const auto in = group.allToAll(out);
  std::vector<double> whole;
  if (group.rank() != 0)
  {
    return whole;
  }
  whole.resize(static_cast<std::size_t>(this->Positions.rows()) * width);
  for (std::size_t r = 0; r < in.size(); ++r)
  {
    for (std::size_t k = 0; k < this->RowsOf[r].size(); ++k)
    {
      std::copy_n(in[r].begin() + static_cast<std::ptrdiff_t>(k * width), width,
        whole.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(this->RowsOf[r][k]) * width));
    }
  }
  return whole;
}

void GatheredSurface::scatterToPiece(const std::vector<double>& wholeRows, int components, double* pieceRows) const
{
  const Communicator& group = this->Surface.group();
  const std::size_t width = static_cast<std::size_t>(components);
  std::vector<std::vector<double>> out(static_cast<std::size_t>(group.size()));
  if (group.rank() == 0)
  {
    for (std::size_t r = 0; r < out.size(); ++r)
    {
      out[r].resize(this->RowsOf[r].size() * width);
      for (std::size_t k = 0; k < this->RowsOf[r].size(); ++k)
      {
        std::copy_n(
          wholeRows.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(this->RowsOf[r][k]) * width), width,
          out[r].begin() + static_cast<std::ptrdiff_t>(k * width));
      }
    }
  }
  const std::vector<double> mine = group.allToAll(out)[0];
  const std::vector<std::int64_t>& pieceRow = this->Surface.ownedPieceRows();
  for (std::size_t v = 0; v < pieceRow.size(); ++v)
  {
    std::copy_n(mine.begin() + static_cast<std::ptrdiff_t>(v * width), width,
      pieceRows + static_cast<std::size_t>(pieceRow[v]) * width);
  }
  this->Surface.completePiece(pieceRows, components);
}

std::vector<double> GatheredSurface::fromRoot(const std::vector<double>& values) const
{
  const Communicator& group = this->Surface.group();
  std::vector<std::vector<double>> out(static_cast<std::size_t>(group.size()));
  if (group.rank() == 0)
  {
    std::fill(out.begin(), out.end(), values);
  }
  return group.allToAll(out)[0];
}

} // namespace lps
