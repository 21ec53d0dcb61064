// SPDX-License-Identifier: BSD-3-Clause
//
// The hash grid of the remesh faces' boxes (the no-crossing constraint's candidates).
#include "ebrCrossingGrid.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ebr
{
namespace detail
{
void CrossingGrid::cellsOfBox(const Vec3& lo, const Vec3& hi, std::vector<uint64_t>& keys) const
{
  cellsOfBox(lo, hi, keys, true);
}

void CrossingGrid::cellsOfBox(const Vec3& lo, const Vec3& hi, std::vector<uint64_t>& keys, bool query) const
{
  keys.clear();
  int i0[3], i1[3];
  for (int k = 0; k < 3; ++k)
  {
    // (clamped: a cell index beyond an int would be undefined, and the keys wrap at 2^21 anyway)
    const double a = std::floor((lo[k] - Origin[k]) / H), b = std::floor((hi[k] - Origin[k]) / H);
    i0[k] = static_cast<int>(std::max(-1073741824.0, std::min(a, 1073741824.0)));
    i1[k] = static_cast<int>(std::max(-1073741824.0, std::min(b, 1073741824.0)));
  }
  constexpr uint32_t Mask = 0x1fffff; // (21 bits an axis: indices wrap, cells alias, never miss)
  double cells = 1;
  for (int k = 0; k < 3; ++k)
    cells *= static_cast<double>(i1[k]) - static_cast<double>(i0[k]) + 1;
  if (query && cells > 64.0 && cells > static_cast<double>(Cells.size()))
  {
    // A box wider than the occupied cells (a contact tolerance of rounding far from the origin, found
    // by the fuzzer: a box of 10^8 cells around a surface of a few): the occupied cells in it, found
    // by their wrapped indices, in key order.
    for (const auto& c : Cells)
    {
      bool in = true;
      for (int k = 0; k < 3 && in; ++k)
      {
        const uint32_t at = static_cast<uint32_t>(c.first >> (42 - 21 * k)) & Mask;
        const double span = static_cast<double>(i1[k]) - static_cast<double>(i0[k]);
        in = span >= Mask || ((at - static_cast<uint32_t>(i0[k])) & Mask) <= static_cast<uint32_t>(span);
      }
      if (in)
        keys.push_back(c.first);
    }
    std::sort(keys.begin(), keys.end());
    return;
  }
  for (int x = i0[0]; x <= i1[0]; ++x)
    for (int y = i0[1]; y <= i1[1]; ++y)
      for (int z = i0[2]; z <= i1[2]; ++z)
        keys.push_back((static_cast<uint64_t>(static_cast<uint32_t>(x) & Mask) << 42) |
          (static_cast<uint64_t>(static_cast<uint32_t>(y) & Mask) << 21) |
          static_cast<uint64_t>(static_cast<uint32_t>(z) & Mask));
}

void CrossingGrid::cellsOfTriangle(const Vec3& a, const Vec3& b, const Vec3& c, std::vector<uint64_t>& keys) const
{
  cellsOfBox(a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c), keys, false);
}

// Rebuilt when a collapse pass has halved the face count and at the start of the angle pass
// (which may double it).
void CrossingGrid::rebuild(const Mesh& mesh)
{
  double sum = 0;
  long long n = 0;
  for (int f = 0; f < mesh.faceCapacity(); ++f)
    if (!mesh.isDeletedFace(f))
    {
      auto fv = mesh.faceVertices(f);
      for (int k = 0; k < 3; ++k)
        sum += (mesh.position(fv[(k + 1) % 3]) - mesh.position(fv[k])).norm();
      n += 3;
    }
  const double mean = n > 0 ? sum / static_cast<double>(n) : Extent;
  H = std::max({ 2.0 * mean, Extent / 8192.0, 1e-300 });
  Cells.clear();
  FaceCells.resize(mesh.faceCapacity());
  for (int f = 0; f < mesh.faceCapacity(); ++f)
  {
    FaceCells[f].clear();
    if (!mesh.isDeletedFace(f))
      insert(mesh, f);
  }
  FacesAtRebuild = mesh.numFaces();
}

void CrossingGrid::insert(const Mesh& mesh, int f)
{
  if (static_cast<int>(FaceCells.size()) <= f)
    FaceCells.resize(mesh.faceCapacity());
  auto fv = mesh.faceVertices(f);
  cellsOfTriangle(mesh.position(fv[0]), mesh.position(fv[1]), mesh.position(fv[2]), FaceCells[f]);
  for (uint64_t k : FaceCells[f])
    Cells[k].push_back(f);
}

void CrossingGrid::remove(int f)
{
  if (f >= static_cast<int>(FaceCells.size()))
    return;
  for (uint64_t k : FaceCells[f])
  {
    auto& cell = Cells[k];
    auto it = std::find(cell.begin(), cell.end(), f);
    if (it != cell.end())
    {
      *it = cell.back();
      cell.pop_back();
    }
  }
  FaceCells[f].clear();
}

std::string CrossingGrid::validate(const Mesh& mesh) const
{
  std::ostringstream err;
  std::vector<uint64_t> keys;
  size_t listed = 0;
  for (int f = 0; f < mesh.faceCapacity(); ++f)
  {
    const bool live = !mesh.isDeletedFace(f);
    const std::vector<uint64_t> none;
    const auto& mine = f < static_cast<int>(FaceCells.size()) ? FaceCells[f] : none;
    if (!live)
    {
      if (!mine.empty())
        err << "removed face " << f << " is still listed in " << mine.size() << " cell(s); ";
      continue;
    }
    auto fv = mesh.faceVertices(f);
    cellsOfTriangle(mesh.position(fv[0]), mesh.position(fv[1]), mesh.position(fv[2]), keys);
    if (keys != mine)
      err << "face " << f << " is listed in other cells than its box covers (moved without an update); ";
    for (uint64_t k : keys)
    {
      const std::vector<int>* c = cell(k);
      const long n = c ? static_cast<long>(std::count(c->begin(), c->end(), f)) : 0;
      if (n != 1)
        err << "face " << f << " is in a cell of its box " << n << " times; ";
    }
    listed += keys.size();
  }
  size_t entries = 0;
  for (const auto& kv : Cells)
    entries += kv.second.size();
  if (entries != listed)
    err << "the cells hold " << entries << " entries for " << listed << " listings of live faces; ";
  return err.str();
}
} // namespace detail
} // namespace ebr
