// SPDX-License-Identifier: BSD-3-Clause
//
// The hash grid of the remesh faces' boxes (the no-crossing constraint's candidates).
#include "ebrDriver.h"


namespace ebr
{
namespace detail
{
void Remesher::gridCells(const Vec3& a, const Vec3& b, const Vec3& c, std::vector<uint64_t>& keys) const
{
  keys.clear();
  const Vec3 lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
  int i0[3], i1[3];
  for (int k = 0; k < 3; ++k)
  {
    i0[k] = static_cast<int>(std::floor((lo[k] - GridO[k]) / GridH));
    i1[k] = static_cast<int>(std::floor((hi[k] - GridO[k]) / GridH));
  }
  for (int x = i0[0]; x <= i1[0]; ++x)
    for (int y = i0[1]; y <= i1[1]; ++y)
      for (int z = i0[2]; z <= i1[2]; ++z)
        keys.push_back((static_cast<uint64_t>(static_cast<uint32_t>(x) & 0x1fffff) << 42) |
          (static_cast<uint64_t>(static_cast<uint32_t>(y) & 0x1fffff) << 21) |
          static_cast<uint64_t>(static_cast<uint32_t>(z) & 0x1fffff));
}

// The crossing grid's cell is about two mean edge lengths of the current remesh: the simplification
// coarsens the remesh tens of times, and a fixed cell is too fine at its end or too coarse at its
// start. Rebuilt when a collapse pass has halved the face count and at the start of the angle pass
// (which may double it); the grid's answers do not depend on it.
void Remesher::gridRebuild()
{
  double sum = 0;
  long long n = 0;
  for (int f = 0; f < M.faceCapacity(); ++f)
    if (!M.isDeletedFace(f))
    {
      auto fv = M.faceVertices(f);
      for (int k = 0; k < 3; ++k)
        sum += (M.position(fv[(k + 1) % 3]) - M.position(fv[k])).norm();
      n += 3;
    }
  const double mean = n > 0 ? sum / static_cast<double>(n) : GridExtent;
  GridH = std::max({ 2.0 * mean, GridExtent / 8192.0, 1e-300 });
  Grid.clear();
  GridKeys.resize(M.faceCapacity());
  for (int f = 0; f < M.faceCapacity(); ++f)
  {
    GridKeys[f].clear();
    if (!M.isDeletedFace(f))
      gridInsert(f);
  }
  GridFaces = M.numFaces();
}

void Remesher::gridInsert(int f)
{
  if (static_cast<int>(GridKeys.size()) <= f)
    GridKeys.resize(M.faceCapacity());
  auto fv = M.faceVertices(f);
  gridCells(M.position(fv[0]), M.position(fv[1]), M.position(fv[2]), GridKeys[f]);
  for (uint64_t k : GridKeys[f])
    Grid[k].push_back(f);
}

void Remesher::gridRemove(int f)
{
  if (f >= static_cast<int>(GridKeys.size()))
    return;
  for (uint64_t k : GridKeys[f])
  {
    auto& cell = Grid[k];
    auto it = std::find(cell.begin(), cell.end(), f);
    if (it != cell.end())
    {
      *it = cell.back();
      cell.pop_back();
    }
  }
  GridKeys[f].clear();
}

// True if one of the faces a proposal replaces already crosses face g (`proper`: the new triangle
// crosses g) or meets it (else: the new triangle only touches g, or comes within tol): the
// intersection is then the input's own (an input that intersects itself), not one the operator
} // namespace detail
} // namespace ebr
