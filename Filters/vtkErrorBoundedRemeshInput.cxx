// SPDX-License-Identifier: BSD-3-Clause
//
// The input side of vtkErrorBoundedRemesh (steps 1 to 3 of its RequestData): the surface
// triangles of the input, cleaned, in a local frame, and the surface the locator is built on.
#include "vtkErrorBoundedRemeshSteps.h"

#include "vtkErrorBoundedRemesh.h"

namespace ebrvtk
{
// ---- 1. convert the input ----------------------------------------------------------------------

// Calls visit(cell, n, ids) for each cell of `cells`: its cell id (counted from `firstId`), its
// number of points and their ids.
template <class Visit>
void forEachCell(vtkCellArray* cells, vtkIdType firstId, Visit&& visit)
{
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  vtkIdType cell = firstId;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    visit(cell, n, ids);
  }
}

// True if the cell array's offsets describe its connectivity: the first 0, none decreasing, the
// last the connectivity's size. A reader can make it otherwise (VTK's legacy reader with a binary
// file of version 5.1 whose OFFSETS lie, found by the file-level fuzzer): its cells would then be
// read outside their arrays.
// (read through the typed arrays' GetValue: vtkDataArray::GetTuple1 goes through a scratch tuple of
// the array's own, which two filters reading one input from two threads would share)
template <class Array>
bool offsetsAreConsistent(Array* offsets, Array* connectivity)
{
  if (!offsets || !connectivity)
    return false;
  const vtkIdType n = offsets->GetNumberOfValues();
  if (n == 0)
    return connectivity->GetNumberOfValues() == 0;
  vtkIdType previous = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const vtkIdType o = static_cast<vtkIdType>(offsets->GetValue(i));
    if ((i == 0 && o != 0) || o < previous)
      return false;
    previous = o;
  }
  return previous == connectivity->GetNumberOfValues();
}

bool cellArrayIsConsistent(vtkCellArray* cells)
{
  if (!cells)
    return true;
  return cells->IsStorage64Bit()
    ? offsetsAreConsistent(cells->GetOffsetsArray64(), cells->GetConnectivityArray64())
    : offsetsAreConsistent(cells->GetOffsetsArray32(), cells->GetConnectivityArray32());
}

// Marks in `used` the points that the polygons and strips name. Every point a polygon or strip
// names must exist and, being surface, be finite: checked before any triangulation sees the
// coordinates. Polygons and strips with fewer than three points are dropped like vertex and line
// cells, so their ids are not read. False, with an error, where a cell names a point that does not
// exist or the cells make more triangles than the core can index.
bool markSurfacePoints(vtkErrorBoundedRemesh* self, vtkPolyData* input, std::vector<char>& used)
{
  const vtkIdType np = input->GetNumberOfPoints();
  used.assign(static_cast<size_t>(np), 0);
  vtkIdType badIds = 0, badIdExample = -1, triangles = 0;
  for (vtkCellArray* cells : { input->GetPolys(), input->GetStrips() })
  {
    forEachCell(cells, 0, [&](vtkIdType, vtkIdType n, const vtkIdType* ids) {
      triangles += n >= 3 ? n - 2 : 0;
      for (vtkIdType k = 0; n >= 3 && k < n; ++k)
        if (ids[k] < 0 || ids[k] >= np || ids[k] > VTK_INT_MAX)
        {
          if (badIds++ == 0)
            badIdExample = ids[k];
        }
        else
          used[ids[k]] = 1;
    });
  }
  if (badIds > 0)
  {
    vtkErrorWithObjectMacro(self, << badIds
                                  << " cell corner(s) name points that do not exist, e.g. point "
                                  << badIdExample << " (the input has " << np << " points).");
    return false;
  }
  if (triangles > VTK_INT_MAX)
  {
    vtkErrorWithObjectMacro(self, << "The input's polygons and strips make " << triangles
                                  << " triangles; the filter handles at most " << VTK_INT_MAX
                                  << ".");
    return false;
  }
  return true;
}

// Copies into `points` the coordinates of the points marked in `used` (the others stay at the
// origin, whatever their coordinates). False, with an error, where one of them is not finite.
bool copySurfacePoints(vtkErrorBoundedRemesh* self, vtkPolyData* input,
  const std::vector<char>& used, std::vector<ebr::Vec3>& points)
{
  const vtkIdType np = input->GetNumberOfPoints();
  points.assign(static_cast<size_t>(np), ebr::Vec3::Zero());
  vtkIdType badPoints = 0, badExample = -1;
  for (vtkIdType i = 0; i < np; ++i)
  {
    if (!used[i])
      continue; // not surface: ignored, whatever its coordinates
    double x[3];
    input->GetPoint(i, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      if (badPoints++ == 0)
        badExample = i;
    }
    points[i] = ebr::Vec3(x[0], x[1], x[2]);
  }
  if (badPoints > 0)
  {
    vtkErrorWithObjectMacro(
      self, << badPoints << " point(s) of the surface have NaN or infinite coordinates, e.g. point "
            << badExample << "; remove or fix them before remeshing.");
    return false;
  }
  return true;
}

// Adds the input's polygons to `surface`: triangles as they are, larger polygons triangulated by
// vtkPolygon (a fan where that fails). Counts the polygons triangulated and those dropped for
// having fewer than three points.
void addPolygons(vtkPolyData* input, Surface& surface, vtkIdType& triangulated, vtkIdType& tooShort)
{
  vtkNew<vtkIdList> local;
  vtkNew<vtkPolygon> polygon;
  // cell ids of vtkPolyData: vertices, lines, polygons, strips, in that order
  const vtkIdType firstId = input->GetNumberOfVerts() + input->GetNumberOfLines();
  forEachCell(input->GetPolys(), firstId, [&](vtkIdType cell, vtkIdType n, const vtkIdType* ids) {
    if (n < 3)
    {
      ++tooShort;
      return;
    }
    if (n == 3)
    {
      surface.add(cell, ids[0], ids[1], ids[2]);
      return;
    }
    ++triangulated;
    // The polygon's points come from the checked copy, not from input->GetPoints():
    // vtkCell::Initialize reads them with vtkPoints::GetPoint(id), which writes into the
    // array's one scratch tuple, a data race when two filters read one input in two threads.
    polygon->PointIds->SetNumberOfIds(n);
    polygon->Points->SetNumberOfPoints(n);
    for (vtkIdType k = 0; k < n; ++k)
    {
      polygon->PointIds->SetId(k, ids[k]);
      polygon->Points->SetPoint(k, surface.Points[ids[k]].data());
    }
    local->Reset();
    if (!polygon->Triangulate(local) || local->GetNumberOfIds() < 3)
    {
      // fall back to a fan; bad shapes are the angle pass's business
      for (vtkIdType k = 1; k + 1 < n; ++k)
        surface.add(cell, ids[0], ids[k], ids[k + 1]);
      return;
    }
    for (vtkIdType k = 0; k + 2 < local->GetNumberOfIds(); k += 3)
      surface.add(cell, ids[local->GetId(k)], ids[local->GetId(k + 1)], ids[local->GetId(k + 2)]);
  });
}

// Adds the triangles of the input's strips to `surface`; counts the strips dropped for having
// fewer than three points.
void addStrips(vtkPolyData* input, Surface& surface, vtkIdType& tooShort)
{
  const vtkIdType firstId =
    input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfPolys();
  forEachCell(input->GetStrips(), firstId, [&](vtkIdType cell, vtkIdType n, const vtkIdType* ids) {
    if (n < 3)
    {
      ++tooShort;
      return;
    }
    // every other triangle of a strip turns the other way round
    for (vtkIdType k = 0; k + 2 < n; ++k)
      if (k % 2 == 0)
        surface.add(cell, ids[k], ids[k + 1], ids[k + 2]);
      else
        surface.add(cell, ids[k + 1], ids[k], ids[k + 2]);
  });
}

// Triangulates the input's polygons and strips into `surface`, with a warning for the cells
// dropped for having fewer than three points.
void triangulateCells(vtkErrorBoundedRemesh* self, vtkPolyData* input, Surface& surface)
{
  surface.Tris.reserve(static_cast<size_t>(input->GetNumberOfPolys()));
  vtkIdType polygons = 0, shortPolys = 0, shortStrips = 0;
  addPolygons(input, surface, polygons, shortPolys);
  addStrips(input, surface, shortStrips);
  if (shortPolys > 0 || shortStrips > 0)
  {
    vtkWarningWithObjectMacro(self, << "Dropped " << shortPolys << " polygon cell(s) and "
                                    << shortStrips
                                    << " triangle strip cell(s) with fewer than three points.");
  }
  const vtkIdType nStrips = input->GetNumberOfStrips();
  if (polygons > 0 || nStrips > 0)
  {
    vtkDebugWithObjectMacro(
      self, << "Triangulated " << polygons << " polygon(s) and " << nStrips << " strip(s).");
  }
}

// The segments of the input's line cells (CreasesFromInputLines), as point id pairs. False, with an
// error, where a line names a point the input does not have.
bool readCreaseLines(vtkErrorBoundedRemesh* self, vtkPolyData* input, Surface& surface)
{
  const vtkIdType np = input->GetNumberOfPoints();
  vtkCellArray* lines = input->GetLines();
  if (!lines)
    return true;
  vtkSmartPointer<vtkCellArrayIterator> it = vtk::TakeSmartPointer(lines->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
      if (ids[k] < 0 || ids[k] >= np)
      {
        vtkErrorWithObjectMacro(self, << "Line cell " << it->GetCurrentCellId() << " names point " << ids[k]
                                      << ", but the input has " << np
                                      << " points (CreasesFromInputLines reads the lines as creases).");
        return false;
      }
    for (vtkIdType k = 0; k + 1 < n; ++k)
      if (ids[k] != ids[k + 1])
        surface.CreaseEdges.push_back({ static_cast<int>(ids[k]), static_cast<int>(ids[k + 1]) });
  }
  std::vector<char> listed(surface.Used.size(), 0);
  for (const auto& e : surface.CreaseEdges)
    for (int v : e)
      if (!surface.Used[v] && !listed[v])
      {
        listed[v] = 1;
        double x[3];
        input->GetPoint(v, x);
        surface.LineOnlyPoints.emplace_back(v, ebr::Vec3(x[0], x[1], x[2]));
      }
  return true;
}

// Step 1: the input's surface, in `surface`: the angle properties checked, vertex cells dropped
// (with a warning), line cells read as creases (creasesFromLines) or dropped, polygons and strips
// triangulated, the points they use checked and copied. False, with an error, where the input
// cannot be remeshed.
bool convertInput(vtkErrorBoundedRemesh* self, vtkPolyData* input, double minimumAngle,
  double simplificationAngleGuard, bool creasesFromLines, Surface& surface)
{
  if (!std::isfinite(minimumAngle) || !std::isfinite(simplificationAngleGuard))
  {
    vtkErrorWithObjectMacro(self, << "MinimumAngle (" << minimumAngle
                                  << ") and SimplificationAngleGuard (" << simplificationAngleGuard
                                  << ") must be numbers in [0, 59] degrees.");
    return false;
  }
  {
    const char* const names[] = { "vertex", "line", "polygon", "strip" };
    vtkCellArray* arrays[] = { input->GetVerts(), input->GetLines(), input->GetPolys(), input->GetStrips() };
    for (int k = 0; k < 4; ++k)
      if (!cellArrayIsConsistent(arrays[k]))
      {
        vtkErrorWithObjectMacro(self, << "The input's " << names[k]
                                      << " cells are corrupt: their offsets do not describe their connectivity"
                                         " (not increasing from 0 to its size).");
        return false;
      }
  }
  const vtkIdType np = input->GetNumberOfPoints();
  const vtkIdType nVerts = input->GetNumberOfVerts(),
                  nLines = creasesFromLines ? 0 : input->GetNumberOfLines();
  if (nVerts > 0 || nLines > 0)
  {
    vtkWarningWithObjectMacro(self, << "Dropped " << nVerts << " vertex cell(s) and " << nLines
                                    << " line cell(s): only surfaces are remeshed.");
  }
  // The core indexes points and triangles with int: larger inputs are refused before any cast.
  if (np > VTK_INT_MAX)
  {
    vtkErrorWithObjectMacro(self, << "The input has " << np
                                  << " points; the filter handles at most " << VTK_INT_MAX << ".");
    return false;
  }
  if (!markSurfacePoints(self, input, surface.Used) ||
    !copySurfacePoints(self, input, surface.Used, surface.Points))
    return false;
  if (creasesFromLines && !readCreaseLines(self, input, surface))
    return false;
  triangulateCells(self, input, surface);
  return true;
}

// ---- 2. clean ----------------------------------------------------------------------------------

// Welds the points with identical coordinates: each triangle names the lowest id of its points'
// copies, the other copies are no longer used. Returns how many points were welded away.
vtkIdType weldDuplicatePoints(Surface& surface)
{
  const std::vector<ebr::Vec3>& pts = surface.Points;
  const vtkIdType np = static_cast<vtkIdType>(pts.size());
  std::vector<int> order;
  for (vtkIdType i = 0; i < np; ++i)
    if (surface.Used[i])
      order.push_back(static_cast<int>(i));
  // (lexicographic by coordinates; the weld sorts by it, ties by id, and the lines' points search it)
  auto before = [](const ebr::Vec3& p, const ebr::Vec3& q) {
    return p[0] != q[0] ? p[0] < q[0] : (p[1] != q[1] ? p[1] < q[1] : p[2] < q[2]);
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return before(pts[a], pts[b]) || (pts[a] == pts[b] && a < b);
  });
  std::vector<int> rep(static_cast<size_t>(np));
  std::iota(rep.begin(), rep.end(), 0);
  vtkIdType welded = 0;
  for (size_t i = 1; i < order.size(); ++i)
    if (pts[order[i]] == pts[order[i - 1]])
    {
      rep[order[i]] = rep[order[i - 1]];
      surface.Used[order[i]] = 0;
      ++welded;
    }
  for (auto& t : surface.Tris)
    for (int& v : t)
      v = rep[v];
  // a line's point that no triangle uses names the triangles' point of its coordinates, if any
  std::vector<int> lineRep(rep);
  for (const auto& [v, x] : surface.LineOnlyPoints)
  {
    const auto at =
      std::lower_bound(order.begin(), order.end(), x, [&](int a, const ebr::Vec3& q) { return before(pts[a], q); });
    if (at != order.end() && pts[*at] == x)
      lineRep[v] = rep[*at];
  }
  for (auto& e : surface.CreaseEdges)
    for (int& v : e)
      v = lineRep[v];
  return welded;
}

// Drops the triangles that repeat a point (no area) and those with the same three points as an
// earlier triangle, with a warning for each kind.
void dropDegenerateTriangles(vtkErrorBoundedRemesh* self, Surface& surface, vtkIdType welded)
{
  std::vector<char> keep(surface.Tris.size(), 1);
  size_t repeated = 0, duplicates = 0;
  std::vector<std::pair<std::array<int, 3>, size_t>> keys;
  keys.reserve(surface.Tris.size());
  for (size_t i = 0; i < surface.Tris.size(); ++i)
  {
    auto t = surface.Tris[i];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    {
      keep[i] = 0;
      ++repeated;
      continue;
    }
    std::sort(t.begin(), t.end());
    keys.emplace_back(t, i);
  }
  std::sort(keys.begin(), keys.end());
  for (size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first)
    {
      keep[keys[i].second] = 0; // the earliest of equal triangles stays
      ++duplicates;
    }
  surface.keep(keep);
  if (repeated > 0)
  {
    vtkWarningWithObjectMacro(
      self, << "Dropped " << repeated << " triangle(s) that repeat a point (no area"
            << (welded > 0 ? ", after welding duplicate points" : "") << ").");
  }
  if (duplicates > 0)
  {
    vtkWarningWithObjectMacro(
      self, << "Dropped " << duplicates
            << " duplicate triangle(s): the same three points as an earlier triangle.");
  }
}

// Step 2: welds exact duplicate points (the lowest id kept) where `weld`, then drops the triangles
// that repeat a point or a triangle, and marks the points the remaining triangles use. Returns
// how many points were welded.
vtkIdType cleanSurface(vtkErrorBoundedRemesh* self, bool weld, Surface& surface)
{
  const vtkIdType welded = weld ? weldDuplicatePoints(surface) : 0;
  dropDegenerateTriangles(self, surface, welded);
  std::fill(surface.Used.begin(), surface.Used.end(), 0);
  for (const auto& t : surface.Tris)
    for (int v : t)
      surface.Used[v] = 1;
  return welded;
}

bool absoluteErrorBound(vtkErrorBoundedRemesh* self, double maximumDistance, int mode,
  const double lo[3], const double hi[3], size_t triangles, double& bound)
{
  const double diag =
    std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
      (hi[2] - lo[2]) * (hi[2] - lo[2]));
  if (!(diag > 0))
  {
    vtkErrorWithObjectMacro(self, << "All points of the surface coincide (" << triangles
                                  << " triangle(s) without extent); there is nothing to remesh.");
    return false;
  }
  if (!std::isfinite(diag))
  {
    vtkErrorWithObjectMacro(
      self, << "The surface is too large for double precision: its bounding-box diagonal "
               "overflows (coordinates up to "
            << std::max({ -lo[0], -lo[1], -lo[2], hi[0], hi[1], hi[2] }) << ").");
    return false;
  }
  const bool absolute = mode == vtkErrorBoundedRemesh::ABSOLUTE_DISTANCE;
  bound = absolute ? maximumDistance : maximumDistance * diag;
  if (!(bound > 0) || !std::isfinite(bound))
  {
    vtkErrorWithObjectMacro(
      self, << "The error bound must be positive and finite (MaximumHausdorffDistance = "
            << maximumDistance << ", " << (absolute ? "absolute" : "relative to the diagonal")
            << ", bounding-box diagonal " << diag << ").");
    return false;
  }
  return true;
}

// The centre c of the local coordinates p - c (added back on output), from the box [lo, hi] of the
// surface's points. Each axis is shifted only where the surface's coordinates on it are within a
// factor two of each other (0 < lo and hi <= 2 lo, or the mirror for negative ones), by the centre
// c = lo/2 + hi/2 of the box: c lies in [lo, hi] (rounding is monotone), so c/2 <= p <= 2c for
// every p and p - c is exact (Sterbenz); then (p - c) + c is p again, and a point the core does not
// move comes back bit for bit. Elsewhere c = 0 (exact too): the axis spans 0, or hi > 2 lo, so
// every |p| is below twice the extent and a shift would not gain more than one bit. A surface far
// from the origin for its size is recentred. The test and the halving are exact under a
// power-of-two scaling of the input, so c scales with it.
ebr::Vec3 exactCentre(const double lo[3], const double hi[3])
{
  ebr::Vec3 centre = ebr::Vec3::Zero();
  for (int k = 0; k < 3; ++k)
  {
    const bool positive = lo[k] > 0 && hi[k] <= 2 * lo[k];
    const bool negative = hi[k] < 0 && lo[k] >= 2 * hi[k];
    const double c = 0.5 * lo[k] + 0.5 * hi[k];
    if ((positive || negative) && lo[k] <= c && c <= hi[k]) // (the halves could underflow)
      centre[k] = c;
  }
  return centre;
}

// Step 3: the bounding box of the points the triangles use, the error bound (`maximumDistance`
// read by `mode`, the HausdorffDistanceMode), and the surface's points moved to local coordinates
// (the unused ones to the origin). False, with an error, where the box or the bound cannot be used.
bool setUpLocalFrame(vtkErrorBoundedRemesh* self, double maximumDistance, int mode,
  Surface& surface, LocalFrame& frame)
{
  std::vector<ebr::Vec3>& pts = surface.Points;
  const size_t np = pts.size();
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (size_t i = 0; i < np; ++i)
    if (surface.Used[i])
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], pts[i][k]);
        hi[k] = std::max(hi[k], pts[i][k]);
      }
  if (!absoluteErrorBound(
        self, maximumDistance, mode, lo, hi, surface.Tris.size(), frame.ErrorBound))
    return false;
  frame.Centre = exactCentre(lo, hi);
  for (size_t i = 0; i < np; ++i)
    pts[i] = surface.Used[i] ? ebr::Vec3(pts[i] - frame.Centre) : ebr::Vec3::Zero();
  return true;
}

// The surface's triangles, in local coordinates, as the vtkPolyData the locator is built on.
vtkSmartPointer<vtkPolyData> locatorSurface(const Surface& surface)
{
  const vtkIdType np = static_cast<vtkIdType>(surface.Points.size());
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(
    static_cast<vtkIdType>(surface.Tris.size()), 3 * static_cast<vtkIdType>(surface.Tris.size()));
  for (const auto& t : surface.Tris)
  {
    const vtkIdType c[3] = { t[0], t[1], t[2] };
    cells->InsertNextCell(3, c);
  }
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  p->SetNumberOfPoints(np);
  for (vtkIdType i = 0; i < np; ++i)
    p->SetPoint(i, surface.Points[i].data());
  polyData->SetPoints(p);
  polyData->SetPolys(cells);
  return polyData;
}
} // namespace ebrvtk
