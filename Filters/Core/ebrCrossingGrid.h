// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebrCrossingGrid.h
 * @brief A uniform hash grid of the remesh faces' bounding boxes: the candidates of the no-crossing
 *        constraint (ebrCrossings.cxx). It answers which faces may meet a box, never an order, so
 *        an unordered map is fine here.
 *
 * Invariant (validate()): a live face is listed in exactly the cells its box covers, once each, and
 * a removed face in none. Every face whose box meets a query box is then in one of the cells of
 * cellsOfBox(query), whatever the cell size (the grid's answers do not depend on it).
 */
#ifndef ebrCrossingGrid_h
#define ebrCrossingGrid_h

#include "ebrMesh.h"

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace ebr
{
namespace detail
{
class CrossingGrid
{
public:
  /// The cell keys are taken relative to `origin`; `extent` (the input's largest box side) bounds
  /// the cell from below at extent / 8192, so that a degenerate mean edge cannot make 2^63 cells.
  void setFrame(const Vec3& origin, double extent)
  {
    Origin = origin;
    Extent = extent;
  }
  /// The cell is about two mean edge lengths of the mesh now: the simplification coarsens the
  /// remesh tens of times, and a fixed cell is too fine at its end or too coarse at its start.
  /// Every live face is inserted anew.
  void rebuild(const Mesh& mesh);
  /// Lists face f in the cells of its box (f must not be listed already).
  void insert(const Mesh& mesh, int f);
  /// Removes face f from every cell it is listed in (nothing if it is not).
  void remove(int f);
  /// Keys of the cells the box [lo, hi] covers that may hold a face (a box of more cells than are
  /// occupied gets the occupied ones in it).
  void cellsOfBox(const Vec3& lo, const Vec3& hi, std::vector<uint64_t>& keys) const;
  /// The faces listed in a cell, or null for an empty cell.
  const std::vector<int>* cell(uint64_t key) const
  {
    auto it = Cells.find(key);
    return it == Cells.end() ? nullptr : &it->second;
  }
  /// Live faces at the last rebuild (the collapse passes rebuild when half of them are gone).
  int facesAtRebuild() const { return FacesAtRebuild; }
  double cellSize() const { return H; }
  /// Checks the invariant above against the mesh; empty when it holds, else what is wrong.
  std::string validate(const Mesh& mesh) const;

private:
  // (query false: every cell the box covers, as a face's insertion needs)
  void cellsOfBox(const Vec3& lo, const Vec3& hi, std::vector<uint64_t>& keys, bool query) const;
  void cellsOfTriangle(const Vec3& a, const Vec3& b, const Vec3& c, std::vector<uint64_t>& keys) const;
  double H = 1;
  Vec3 Origin = Vec3::Zero();
  double Extent = 1;
  int FacesAtRebuild = 0;
  std::unordered_map<uint64_t, std::vector<int>> Cells;
  std::vector<std::vector<uint64_t>> FaceCells; // per face, the cells it is listed in
};
} // namespace detail
} // namespace ebr

#endif
