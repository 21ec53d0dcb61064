// SPDX-License-Identifier: BSD-3-Clause
//
// vtkErrorBoundedRemesh: a thin adapter around the VTK-free core in Core/ (namespace ebr).
// RequestData runs these steps, each a function of the anonymous namespace below:
//  1. convertInput: check the parameters, collect the surface triangles (polygons and strips
//     triangulated, vertices and lines dropped; each triangle remembers its input cell and input
//     point ids) and check that the points they use are finite.
//  2. cleanSurface: weld points with identical coordinates, drop triangles that repeat a point or
//     repeat another triangle, with warnings.
//  3. setUpLocalFrame: the error bound in world units; recentre on the surface's bounding box, on
//     each axis where that is exact (the core then works in local coordinates, so a surface far
//     from the origin keeps its precision, and points the core does not move come back bit for
//     bit). Then a vtkStaticCellLocator on the triangles (locatorSurface, LocatorQuery), built
//     once, answers every closest-point query.
//  4. runCore: run ebr::remesh() with the options mapped from the properties (coreOptions);
//     progress and abort are forwarded.
//  5. writeGeometry: write the remeshed triangles (centre added back); measureAngles: their angles
//     as written.
//  6. carryInputArrays: carry the input's arrays over (closest point on the input);
//     writeQualityArrays: the MinimumAngle and ApproximationError cell arrays.
//  7. writeSummary: the run summary as field data; then the results of the run (the getters).
// The input is only read (no InitTraversal on its cell arrays), so it is never modified.
#include "vtkErrorBoundedRemesh.h"

#include "ebrGeometry.h"
#include "ebrRemesher.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkVersionMacros.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkErrorBoundedRemesh);

namespace
{
// Closest points on the input triangles through one vtkStaticCellLocator. A radius search around the
// bound is tried first (cheap); past it, the global search. The locator is built by prepare(), which
// the core runs beside the building of its own structures (14 ms of the elephant's 12k triangles).
class LocatorQuery : public ebr::ClosestPointQuery
{
public:
  LocatorQuery(vtkPolyData* surface, double radius)
    : Radius(radius)
  {
    this->Locator->SetDataSet(surface);
    // Small bins: the candidate query (FindCellsWithinBounds, a box of the size of the bound)
    // inserts every cell of its bins with a linear uniqueness check, so fewer cells per bin make it
    // cheaper. Measured on the elephant and the bunny (same outputs): the default of 10 cells per
    // bin -> 2 was 8-15% less time; 2 -> 1 a third fewer instructions in that query; 1 -> 4 bins per
    // cell (set here, the divisions in proportion to the extents like the automatic ones, at most
    // 4 bins per cell in all) another 3% of the whole run (callgrind).
    this->Locator->SetNumberOfCellsPerNode(1);
    double b[6];
    surface->GetBounds(b);
    const double ext[3] = { b[1] - b[0], b[3] - b[2], b[5] - b[4] };
    const double big = std::max({ ext[0], ext[1], ext[2] });
    const double cells = static_cast<double>(surface->GetNumberOfCells());
    if (big > 0 && std::isfinite(big) && cells > 0)
    {
      const double maxBins = 4.0 * cells;
      double vol = 1; // (of a box at least 1e-3 of its longest side thick: a flat axis gets one division)
      for (int i = 0; i < 3; ++i)
        vol *= std::max(ext[i], 1e-3 * big);
      double d[3];
      for (int i = 0; i < 3; ++i)
        d[i] = std::max(1.0, std::ceil(ext[i] / std::cbrt(vol / maxBins)));
      while (d[0] * d[1] * d[2] > maxBins && std::max({ d[0], d[1], d[2] }) > 1)
      {
        const int i = d[0] >= d[1] && d[0] >= d[2] ? 0 : (d[1] >= d[2] ? 1 : 2);
        d[i] = std::max(1.0, std::floor(0.9 * d[i]));
      }
      int div[3] = { static_cast<int>(d[0]), static_cast<int>(d[1]), static_cast<int>(d[2]) };
      this->Locator->AutomaticOff();
      this->Locator->SetDivisions(div);
    }
  }
  /// Builds the locator (once). The core calls it beside the building of its own structures.
  void prepare() const override
  {
    if (!this->Built)
    {
      this->Locator->BuildLocator();
      this->Built = true;
    }
  }
  void closest(const ebr::Vec3& p, int& triangle, double& dist2) const override
  {
    double x[3] = { p[0], p[1], p[2] }, cp[3];
    vtkIdType cell = -1;
    int sub;
    if (this->Locator->FindClosestPointWithinRadius(
          x, this->Radius, cp, this->Cell, cell, sub, dist2) == 0 ||
      cell < 0)
    {
      this->Locator->FindClosestPoint(x, cp, this->Cell, cell, sub, dist2);
    }
    triangle = static_cast<int>(cell);
  }
  bool closestWithin(const ebr::Vec3& p, double radius, int& triangle, double& dist2) const override
  {
    double x[3] = { p[0], p[1], p[2] }, cp[3];
    vtkIdType cell = -1;
    int sub;
    triangle = -1;
    if (this->Locator->FindClosestPointWithinRadius(x, radius, cp, this->Cell, cell, sub, dist2) == 0 ||
      cell < 0)
      return false;
    triangle = static_cast<int>(cell);
    return true;
  }
  bool trianglesNear(const ebr::Vec3& p, double radius, std::vector<int>& ids) const override
  {
    // every triangle within radius of p meets the cube around p, so its bounding box does
    double box[6] = { p[0] - radius, p[0] + radius, p[1] - radius, p[1] + radius, p[2] - radius,
      p[2] + radius };
    this->Ids->Reset();
    this->Locator->FindCellsWithinBounds(box, this->Ids);
    ids.resize(static_cast<size_t>(this->Ids->GetNumberOfIds()));
    for (vtkIdType i = 0; i < this->Ids->GetNumberOfIds(); ++i)
      ids[static_cast<size_t>(i)] = static_cast<int>(this->Ids->GetId(i));
    return true;
  }
  /// Closest point cp on the surface to x, and the triangle it lies on (after prepare()). Used for
  /// the output's vertices and centroids, which are within the bound of the input: the radius
  /// search (4 x the bound) finds them; the global search is the fallback.
  vtkIdType nearest(const double p[3], double cp[3]) const
  {
    double x[3] = { p[0], p[1], p[2] }; // (the radius search takes a non-const point)
    vtkIdType cell = -1;
    int sub;
    double dist2;
    if (this->Locator->FindClosestPointWithinRadius(
          x, this->Radius, cp, this->Cell, cell, sub, dist2) == 0 ||
      cell < 0)
    {
      this->Locator->FindClosestPoint(x, cp, this->Cell, cell, sub, dist2);
    }
    return cell;
  }

private:
  vtkNew<vtkStaticCellLocator> Locator;
  vtkNew<vtkGenericCell> Cell;
  vtkNew<vtkIdList> Ids;
  double Radius;
  mutable bool Built = false;
};

void addFieldValue(vtkFieldData* fd, const char* name, double v)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, v);
  fd->AddArray(a);
}

// The surface handed to the core: the input's points (by input point id; in local coordinates from
// step 3 on, those no triangle uses at the origin), which of them the triangles use, the triangles
// in the core's point ids (after welding), and for each the input cell it comes from and its input
// point ids (before welding), for carrying the arrays.
struct Surface
{
  std::vector<ebr::Vec3> Points;
  std::vector<char> Used;
  std::vector<std::array<int, 3>> Tris;
  std::vector<std::array<vtkIdType, 3>> InputIds;
  std::vector<vtkIdType> InputCell;
  void add(vtkIdType cell, vtkIdType a, vtkIdType b, vtkIdType c)
  {
    this->Tris.push_back({ static_cast<int>(a), static_cast<int>(b), static_cast<int>(c) });
    this->InputIds.push_back({ a, b, c });
    this->InputCell.push_back(cell);
  }
  // keeps the triangles whose flag is set, in order
  void keep(const std::vector<char>& flag)
  {
    size_t w = 0;
    for (size_t i = 0; i < this->Tris.size(); ++i)
      if (flag[i])
      {
        this->Tris[w] = this->Tris[i];
        this->InputIds[w] = this->InputIds[i];
        this->InputCell[w] = this->InputCell[i];
        ++w;
      }
    this->Tris.resize(w);
    this->InputIds.resize(w);
    this->InputCell.resize(w);
  }
};

// Barycentric weights of p (a point on or very near triangle a, b, c), clamped to the triangle. A
// triangle without area gets the weights of the closest point on its longest edge.
void triangleWeights(
  const double p[3], const double a[3], const double b[3], const double c[3], double w[3])
{
  double e0[3], e1[3], d[3];
  for (int k = 0; k < 3; ++k)
  {
    e0[k] = b[k] - a[k];
    e1[k] = c[k] - a[k];
    d[k] = p[k] - a[k];
  }
  auto dot = [](const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  const double d00 = dot(e0, e0), d01 = dot(e0, e1), d11 = dot(e1, e1);
  const double den = d00 * d11 - d01 * d01; // |e0 x e1|^2
  if (den > 1e-12 * d00 * d11)
  {
    const double d20 = dot(d, e0), d21 = dot(d, e1);
    w[1] = std::max(0.0, (d11 * d20 - d01 * d21) / den);
    w[2] = std::max(0.0, (d00 * d21 - d01 * d20) / den);
    w[0] = std::max(0.0, 1.0 - w[1] - w[2]);
    const double sum = w[0] + w[1] + w[2];
    for (int k = 0; k < 3; ++k)
      w[k] /= sum;
    return;
  }
  const double* q[3] = { a, b, c };
  int i = 0;
  double longest = -1;
  for (int k = 0; k < 3; ++k)
  {
    double e[3] = { q[(k + 1) % 3][0] - q[k][0], q[(k + 1) % 3][1] - q[k][1], q[(k + 1) % 3][2] - q[k][2] };
    if (dot(e, e) > longest)
    {
      longest = dot(e, e);
      i = k;
    }
  }
  const int j = (i + 1) % 3;
  double e[3] = { q[j][0] - q[i][0], q[j][1] - q[i][1], q[j][2] - q[i][2] };
  double f[3] = { p[0] - q[i][0], p[1] - q[i][1], p[2] - q[i][2] };
  const double t = longest > 0 ? std::clamp(dot(f, e) / longest, 0.0, 1.0) : 0.0;
  w[i] = 1.0 - t;
  w[j] = t;
  w[3 - i - j] = 0.0;
}

// How an array is named in the warnings: by its name, or by its index when it has none.
std::string arrayLabel(const char* kind, int index, vtkAbstractArray* a)
{
  return a->GetName() ? std::string(kind) + " array " + a->GetName()
                      : std::string("unnamed ") + kind + " array #" + std::to_string(index);
}

// How the arrays of `in` reach the output: point data interpolated, cell data copied.
enum class Carry
{
  InterpolatedPointData,
  CopiedCellData
};

// Copies into `out` the arrays of `in` that can be carried (shared, not copied), with their attribute
// roles. Arrays named in `reserved` are the filter's own (listed in `replaced`); the others that
// cannot be carried are listed, with the reason, in `skipped`: wrong length, not interpolable, ghost
// flags, an attribute role `target` (the output's attributes) does not copy or interpolate (VTK's
// flags, e.g. global ids), or the name of an array already carried (adding a second one by name
// would replace it; the first that can be carried is). Unnamed arrays are carried.
void selectArrays(vtkDataSetAttributes* in, vtkIdType tuples, Carry carry,
  const std::set<std::string>& reserved, vtkDataSetAttributes* target, vtkDataSetAttributes* out,
  std::vector<std::string>& skipped, std::vector<std::string>& replaced)
{
  const bool interpolated = carry == Carry::InterpolatedPointData;
  const char* kind = interpolated ? "point" : "cell";
  const int ctype = interpolated ? vtkDataSetAttributes::INTERPOLATE : vtkDataSetAttributes::COPYTUPLE;
  std::set<std::string> carried;
  for (int i = 0; i < in->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = in->GetAbstractArray(i);
    if (!a)
      continue;
    const std::string label = arrayLabel(kind, i, a);
    if (a->GetName() && reserved.count(a->GetName()))
    {
      replaced.push_back(label);
      continue;
    }
    std::ostringstream why;
    std::vector<int> roles;
    for (int role = 0; role < vtkDataSetAttributes::NUM_ATTRIBUTES; ++role)
      if (in->GetAbstractAttribute(role) == a)
        roles.push_back(role);
    if (a->GetName() && carried.count(a->GetName()))
      why << "an earlier array with that name is carried";
    else if (a->GetNumberOfTuples() != tuples)
      why << a->GetNumberOfTuples() << " tuples for " << tuples << " " << kind << "s";
    else if (interpolated && !vtkDataArray::SafeDownCast(a))
      why << "a " << a->GetClassName() << " cannot be interpolated";
    else if (a->GetName() && a->GetName() == std::string(vtkDataSetAttributes::GhostArrayName()))
      why << "ghost flags do not survive remeshing";
    else
      for (int role : roles)
        if (!target->GetCopyAttribute(role, ctype))
        {
          why << "VTK does not carry " << vtkDataSetAttributes::GetAttributeTypeAsString(role)
              << " attributes";
          break;
        }
    if (!why.str().empty())
    {
      skipped.push_back(label + " (" + why.str() + ")");
      continue;
    }
    const int at = out->AddArray(a);
    for (int role : roles)
      out->SetActiveAttribute(at, role);
    if (a->GetName())
      carried.insert(a->GetName());
  }
}

// Names the arrays of `from` that `to` did not allocate: a safety net behind selectArrays, which
// leaves out what VTK's flags say it does not carry (unnamed arrays cannot be looked up here).
void notAllocated(vtkDataSetAttributes* from, vtkDataSetAttributes* to, const char* kind,
  std::vector<std::string>& skipped)
{
  for (int i = 0; i < from->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = from->GetAbstractArray(i);
    if (!a || !a->GetName() || to->GetAbstractArray(a->GetName()))
      continue;
    const int role = from->IsArrayAnAttribute(i);
    skipped.push_back(std::string(kind) + " array " + a->GetName() + " (VTK does not carry " +
      (role >= 0 ? std::string(vtkDataSetAttributes::GetAttributeTypeAsString(role)) + " attributes"
                 : std::string("it")) +
      ")");
  }
}

std::string joined(const std::vector<std::string>& v)
{
  std::string s;
  for (size_t i = 0; i < v.size(); ++i)
    s += (i ? ", " : "") + v[i];
  return s;
}

// The core names its caps after its options; the user knows them as properties.
std::string withPropertyNames(std::string w)
{
  const std::pair<const char*, const char*> names[] = { { "Options::maxVertices",
                                                          "MaximumNumberOfVertices" },
    { "Options::maxOperations", "MaximumNumberOfIterations" } };
  for (const auto& n : names)
  {
    const auto at = w.find(n.first);
    if (at != std::string::npos)
      w.replace(at, std::string(n.first).size(), n.second);
  }
  return w;
}

bool abortRequested(vtkAlgorithm* self)
{
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
  return self->CheckAbort();
#else
  return self->GetAbortExecute() != 0;
#endif
}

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

// Step 1: the input's surface, in `surface`: the angle properties checked, vertex and line cells
// dropped (with a warning), polygons and strips triangulated, the points they use checked and
// copied. False, with an error, where the input cannot be remeshed.
bool convertInput(vtkErrorBoundedRemesh* self, vtkPolyData* input, double minimumAngle,
  double simplificationAngleGuard, Surface& surface)
{
  if (!std::isfinite(minimumAngle) || !std::isfinite(simplificationAngleGuard))
  {
    vtkErrorWithObjectMacro(self, << "MinimumAngle (" << minimumAngle
                                  << ") and SimplificationAngleGuard (" << simplificationAngleGuard
                                  << ") must be numbers in [0, 59] degrees.");
    return false;
  }
  const vtkIdType np = input->GetNumberOfPoints();
  const vtkIdType nVerts = input->GetNumberOfVerts(), nLines = input->GetNumberOfLines();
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
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const ebr::Vec3 &p = pts[a], &q = pts[b];
    if (p[0] != q[0])
      return p[0] < q[0];
    if (p[1] != q[1])
      return p[1] < q[1];
    if (p[2] != q[2])
      return p[2] < q[2];
    return a < b;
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

// ---- 3. local frame and locator ----------------------------------------------------------------

// Where the core works: its error bound, in world units, and the centre subtracted from the
// surface's points (added back on output).
struct LocalFrame
{
  double ErrorBound = 0;
  ebr::Vec3 Centre = ebr::Vec3::Zero();
};

// The error bound in world units: `maximumDistance` as it is (ABSOLUTE_DISTANCE) or times the
// diagonal of the box [lo, hi] around the surface's `triangles`. False, with an error, where the
// box has no extent or a diagonal beyond double precision, or the bound is not positive and finite.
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

// ---- 4. the core -------------------------------------------------------------------------------

// The properties that become the core's options, as RequestData reads them before the run (in the
// order of ebr::Options).
struct CoreProperties
{
  double MinimumAngle;
  bool InitialSimplification;
  double SimplificationAngleGuard;
  bool AllowFlips;
  bool Coarsening;
  bool FinalRelocation;
  int MaximumNumberOfVertices;
  vtkIdType MaximumNumberOfIterations;
  int CertificationDepth;
  int NumberOfThreads;
};

// The core's options: the properties, and the error bound in world units.
ebr::Options coreOptions(const CoreProperties& p, double errorBound, const Surface& surface)
{
  ebr::Options opt;
  opt.minAngle = p.MinimumAngle;
  opt.maxError = errorBound;
  opt.initialSimplification = p.InitialSimplification;
  opt.simplificationAngleGuard = p.SimplificationAngleGuard;
  opt.allowFlips = p.AllowFlips;
  opt.coarsening = p.Coarsening;
  opt.finalRelocation = p.FinalRelocation;
  opt.maxVertices = p.MaximumNumberOfVertices;
  // the core's default cap, 4 x (input vertices) + 1000, would overflow an int past 536 million
  if (opt.maxVertices == 0 &&
    std::count(surface.Used.begin(), surface.Used.end(), 1) > (VTK_INT_MAX - 1000) / 4)
    opt.maxVertices = VTK_INT_MAX;
  opt.maxOperations = static_cast<long long>(p.MaximumNumberOfIterations);
  opt.certifyDepth = p.CertificationDepth;
  opt.threads = p.NumberOfThreads;
  return opt;
}

// Step 4: runs ebr::remesh() on the surface with progress and abort forwarded (`aborted` tells
// whether the user stopped it), and passes the core's warnings on, named after the properties.
// False, with an error, where the core refuses the surface.
bool runCore(vtkErrorBoundedRemesh* self, ebr::Options options, const Surface& surface,
  vtkIdType welded, const LocatorQuery& query, ebr::Result& result, bool& aborted)
{
  aborted = false; // the core stops exactly when this callback says so
  options.progress = [self, &aborted](double f) {
    self->UpdateProgress(f);
    aborted = aborted || abortRequested(self);
    return !aborted;
  };
  result = ebr::remesh(surface.Points, surface.Tris, query, options);
  if (!result.ok)
  {
    std::ostringstream hint;
    if (welded > 0 && result.message.find("non-manifold") != std::string::npos)
      hint << " (after welding " << welded
           << " duplicate point(s); WeldDuplicatePoints off keeps coincident points apart)";
    vtkErrorWithObjectMacro(
      self, << "Cannot remesh this input: " << result.message << hint.str() << ".");
    return false;
  }
  for (const auto& w : result.warnings)
  {
    vtkWarningWithObjectMacro(self, << withPropertyNames(w) << ".");
  }
  query.prepare(); // (the output's closest points need the locator; the core built it, if it ran)
  return true;
}

// ---- 5. output geometry ------------------------------------------------------------------------

// Step 5: the remeshed points (centre added back) and triangles, as the output's geometry.
void writeGeometry(const ebr::Result& result, const ebr::Vec3& centre, vtkPolyData* output)
{
  const vtkIdType nOutPts = static_cast<vtkIdType>(result.points.size());
  const vtkIdType nOutTris = static_cast<vtkIdType>(result.triangles.size());
  vtkNew<vtkPoints> outPts;
  outPts->SetDataTypeToDouble();
  outPts->SetNumberOfPoints(nOutPts);
  for (vtkIdType i = 0; i < nOutPts; ++i)
  {
    const ebr::Vec3 x = result.points[i] + centre;
    outPts->SetPoint(i, x.data());
  }
  vtkNew<vtkCellArray> outCells;
  outCells->AllocateExact(nOutTris, 3 * nOutTris);
  for (const auto& t : result.triangles)
  {
    const vtkIdType c[3] = { t[0], t[1], t[2] };
    outCells->InsertNextCell(3, c);
  }
  output->SetPoints(outPts);
  output->SetPolys(outCells);
}

// The smallest angle of each output triangle, in degrees, and over all of them.
struct OutputAngles
{
  std::vector<double> Face; ///< one a triangle
  double Minimum = 180;     ///< of all the triangles; 0 without triangles
  int Below = 0;            ///< how many triangles fall below MinimumAngle
};

// The angles of the triangles as written: far from the origin (relative to its size), rounding
// the points to world coordinates can move an angle by more than the core's 1e-9 degrees; a
// warning tells where that alone takes faces below `minimumAngle`.
OutputAngles measureAngles(vtkErrorBoundedRemesh* self, const ebr::Result& result,
  const ebr::Vec3& centre, double minimumAngle)
{
  const vtkIdType nOutTris = static_cast<vtkIdType>(result.triangles.size());
  OutputAngles angles;
  angles.Face.resize(static_cast<size_t>(nOutTris));
  double roundingDeficit = 0;
  int belowByRounding = 0;
  for (vtkIdType i = 0; i < nOutTris; ++i)
  {
    const auto& t = result.triangles[i];
    const double a = ebr::minAngle(
      result.points[t[0]] + centre, result.points[t[1]] + centre, result.points[t[2]] + centre);
    angles.Face[i] = a;
    angles.Minimum = std::min(angles.Minimum, a);
    if (a < minimumAngle - 1e-9)
    {
      ++angles.Below;
      if (result.faceMinAngle[i] >= minimumAngle - 1e-9)
      {
        ++belowByRounding;
        roundingDeficit = std::max(roundingDeficit, minimumAngle - a);
      }
    }
  }
  if (nOutTris == 0)
    angles.Minimum = 0;
  if (belowByRounding > 0)
  {
    vtkWarningWithObjectMacro(
      self, << belowByRounding << " face(s) fall below " << minimumAngle << " degrees, by at most "
            << roundingDeficit
            << ", only by rounding the output points to world coordinates (the surface "
               "lies far from the origin for its size).");
  }
  return angles;
}

// ---- 6. per-point and per-cell arrays ----------------------------------------------------------

// The names of the run summary's field data arrays (step 7); the input's field data arrays of
// these names are replaced.
const char* const SummaryNames[] = { "MinimumAngleTarget", "HausdorffDistanceBound",
  "AchievedMinimumAngle", "AchievedMaximumError", "InputMinimumAngle", "InputVertices",
  "OutputVertices", "WeldedPoints", "SimplificationCollapses", "Collapses", "Relocations", "Splits",
  "Flips", "CoarseningCollapses", "FacesBelowMinimumAngle", "ElapsedSeconds", "Threads" };

// After an abort, point and cell data are not carried: that is a closest-point query per output
// point and cell (about 20 ms on genus2's 5k faces, seconds on a million), and the user asked
// to stop. Field data is copied (no work). This warns where the input has point or cell arrays.
void warnArraysNotCarriedAfterAbort(vtkErrorBoundedRemesh* self, vtkPolyData* input)
{
  if (input->GetPointData()->GetNumberOfArrays() > 0 ||
    input->GetCellData()->GetNumberOfArrays() > 0)
  {
    vtkWarningWithObjectMacro(
      self, << "Aborted: the input's point and cell arrays are not carried to the output.");
  }
}

// Point data: interpolated at each output point's closest point on the input triangle, in the
// triangle's input point ids; none after an abort.
void carryPointData(vtkPolyData* input, vtkPolyData* output, const Surface& surface,
  const ebr::Result& result, const LocatorQuery& query, bool aborted,
  std::vector<std::string>& skipped, std::vector<std::string>& replaced)
{
  vtkNew<vtkPointData> fromPD;
  if (!aborted)
    selectArrays(input->GetPointData(), input->GetNumberOfPoints(), Carry::InterpolatedPointData,
      {}, output->GetPointData(), fromPD, skipped, replaced);
  if (fromPD->GetNumberOfArrays() == 0)
    return;
  const vtkIdType nOutPts = static_cast<vtkIdType>(result.points.size());
  const std::vector<ebr::Vec3>& pts = surface.Points;
  vtkPointData* outPD = output->GetPointData();
  outPD->InterpolateAllocate(fromPD, nOutPts);
  vtkNew<vtkIdList> ids;
  ids->SetNumberOfIds(3);
  for (vtkIdType i = 0; i < nOutPts; ++i)
  {
    double x[3] = { result.points[i][0], result.points[i][1], result.points[i][2] }, cp[3], w[3];
    const vtkIdType t = query.nearest(x, cp);
    const auto& tri = surface.Tris[t];
    triangleWeights(cp, pts[tri[0]].data(), pts[tri[1]].data(), pts[tri[2]].data(), w);
    for (int k = 0; k < 3; ++k)
      ids->SetId(k, surface.InputIds[t][k]);
    outPD->InterpolatePoint(fromPD, i, ids, w);
  }
  notAllocated(fromPD, outPD, "point", skipped);
}

// Cell data: copied from the input cell whose triangle is closest to each output cell's centroid;
// none after an abort.
void carryCellData(vtkPolyData* input, vtkPolyData* output, const Surface& surface,
  const ebr::Result& result, const LocatorQuery& query, bool aborted,
  std::vector<std::string>& skipped, std::vector<std::string>& replaced)
{
  vtkNew<vtkCellData> fromCD;
  if (!aborted)
    selectArrays(input->GetCellData(), input->GetNumberOfCells(), Carry::CopiedCellData,
      { vtkErrorBoundedRemesh::MinimumAngleArrayName(),
        vtkErrorBoundedRemesh::ApproximationErrorArrayName() },
      output->GetCellData(), fromCD, skipped, replaced);
  if (fromCD->GetNumberOfArrays() == 0)
    return;
  const vtkIdType nOutTris = static_cast<vtkIdType>(result.triangles.size());
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyAllocate(fromCD, nOutTris);
  for (vtkIdType c = 0; c < nOutTris; ++c)
  {
    const auto& t = result.triangles[c];
    const ebr::Vec3 g = (result.points[t[0]] + result.points[t[1]] + result.points[t[2]]) / 3.0;
    double x[3] = { g[0], g[1], g[2] }, cp[3];
    outCD->CopyData(fromCD, surface.InputCell[query.nearest(x, cp)], c);
  }
  notAllocated(fromCD, outCD, "cell", skipped);
}

// Field data: copied; the run summary replaces the arrays of its names.
void copyFieldData(vtkPolyData* input, vtkPolyData* output, std::vector<std::string>& skipped,
  std::vector<std::string>& replaced)
{
  const std::set<std::string> summary(std::begin(SummaryNames), std::end(SummaryNames));
  vtkFieldData* inFD = input->GetFieldData();
  std::set<std::string> fieldNames;
  for (int i = 0; inFD && i < inFD->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = inFD->GetAbstractArray(i);
    if (!a)
      continue;
    if (a->GetName() && summary.count(a->GetName()))
      replaced.push_back(arrayLabel("field", i, a));
    else if (a->GetName() && !fieldNames.insert(a->GetName()).second)
      skipped.push_back(
        arrayLabel("field", i, a) + " (an earlier array with that name is carried)");
    else
      output->GetFieldData()->AddArray(a);
  }
}

// Step 6, the input's part (PassInputArrays): its point and cell data carried (not after an
// abort) and its field data copied, with warnings naming the arrays not carried and those the
// filter's own replace.
void carryInputArrays(vtkErrorBoundedRemesh* self, vtkPolyData* input, vtkPolyData* output,
  const Surface& surface, const ebr::Result& result, const LocatorQuery& query, bool aborted)
{
  std::vector<std::string> skipped, replaced;
  carryPointData(input, output, surface, result, query, aborted, skipped, replaced);
  carryCellData(input, output, surface, result, query, aborted, skipped, replaced);
  copyFieldData(input, output, skipped, replaced);
  if (!skipped.empty())
  {
    vtkWarningWithObjectMacro(
      self, << "Input arrays not carried to the output: " << joined(skipped) << ".");
  }
  if (!replaced.empty())
  {
    vtkWarningWithObjectMacro(self,
      << "Input arrays replaced by the filter's own of the same name: " << joined(replaced) << ".");
  }
}

// Step 6, the filter's part: the MinimumAngle (active scalars) and ApproximationError cell arrays.
void writeQualityArrays(const OutputAngles& angles, const ebr::Result& result, vtkPolyData* output)
{
  const vtkIdType nOutTris = static_cast<vtkIdType>(result.triangles.size());
  vtkNew<vtkDoubleArray> minimumAngles, errors;
  minimumAngles->SetName(vtkErrorBoundedRemesh::MinimumAngleArrayName());
  errors->SetName(vtkErrorBoundedRemesh::ApproximationErrorArrayName());
  minimumAngles->SetNumberOfTuples(nOutTris);
  errors->SetNumberOfTuples(nOutTris);
  for (vtkIdType i = 0; i < nOutTris; ++i)
  {
    minimumAngles->SetValue(i, angles.Face[i]);
    errors->SetValue(i, result.faceError[i]);
  }
  output->GetCellData()->AddArray(minimumAngles);
  output->GetCellData()->AddArray(errors);
  output->GetCellData()->SetActiveScalars(vtkErrorBoundedRemesh::MinimumAngleArrayName());
}

// ---- 7. field data -----------------------------------------------------------------------------

// Step 7: the run summary, one field data array of one value for each of SummaryNames.
void writeSummary(double minimumAngleTarget, double errorBound, vtkIdType welded,
  const OutputAngles& angles, const ebr::Stats& s, vtkPolyData* output)
{
  const double values[] = { minimumAngleTarget, errorBound, angles.Minimum, s.maxError,
    s.inputMinAngle, static_cast<double>(s.inputVertices), static_cast<double>(s.outputVertices),
    static_cast<double>(welded), static_cast<double>(s.simplifyCollapses),
    static_cast<double>(s.collapses), static_cast<double>(s.relocations + s.finalRelocations),
    static_cast<double>(s.splits), static_cast<double>(s.flips),
    static_cast<double>(s.coarseningCollapses), static_cast<double>(angles.Below), s.seconds,
    static_cast<double>(s.threads) };
  static_assert(
    sizeof(values) / sizeof(values[0]) == sizeof(SummaryNames) / sizeof(SummaryNames[0]),
    "one value per summary name");
  for (size_t i = 0; i < sizeof(values) / sizeof(values[0]); ++i)
    addFieldValue(output->GetFieldData(), SummaryNames[i], values[i]);
}
} // namespace

//------------------------------------------------------------------------------
vtkErrorBoundedRemesh::vtkErrorBoundedRemesh() = default;

//------------------------------------------------------------------------------
int vtkErrorBoundedRemesh::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->AchievedMinimumAngle = 0;
  this->AchievedMaximumError = 0;
  this->AbsoluteErrorBound = 0;
  this->ReachedMinimumAngle = false;
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }
  output->Initialize();

  // 1. convert the input: its surface triangles and the points they use
  Surface surface;
  if (!convertInput(this, input, this->MinimumAngle, this->SimplificationAngleGuard, surface))
    return 0;
  // 2. clean: weld duplicate points, drop triangles that repeat a point or a triangle
  const vtkIdType welded = cleanSurface(this, this->WeldDuplicatePoints, surface);
  if (surface.Tris.empty())
  {
    // empty input: empty output, no error
    this->ReachedMinimumAngle = true;
    return 1;
  }
  // 3. the error bound, local coordinates, the locator
  LocalFrame frame;
  if (!setUpLocalFrame(
        this, this->MaximumHausdorffDistance, this->HausdorffDistanceMode, surface, frame))
    return 0;
  this->AbsoluteErrorBound = frame.ErrorBound;
  const vtkSmartPointer<vtkPolyData> triangles = locatorSurface(surface);
  LocatorQuery query(triangles, 4.0 * frame.ErrorBound);
  // 4. run the core
  const CoreProperties properties{ this->MinimumAngle, this->InitialSimplification,
    this->SimplificationAngleGuard, this->AllowFlips, this->Coarsening, this->FinalRelocation,
    this->MaximumNumberOfVertices, this->MaximumNumberOfIterations, this->CertificationDepth,
    this->NumberOfThreads };
  ebr::Result result;
  bool aborted = false;
  if (!runCore(this, coreOptions(properties, frame.ErrorBound, surface), surface, welded, query,
        result, aborted))
    return 0;
  // 5. output geometry, and its angles as written
  writeGeometry(result, frame.Centre, output);
  const OutputAngles angles = measureAngles(this, result, frame.Centre, this->MinimumAngle);
  // 6. per-point and per-cell arrays: the input's, then the filter's own
  if (this->PassInputArrays && aborted)
    warnArraysNotCarriedAfterAbort(this, input);
  if (this->PassInputArrays)
    carryInputArrays(this, input, output, surface, result, query, aborted);
  writeQualityArrays(angles, result, output);
  // 7. field data: the run summary, and the results of the run
  writeSummary(this->MinimumAngle, frame.ErrorBound, welded, angles, result.stats, output);
  this->AchievedMinimumAngle = angles.Minimum;
  this->AchievedMaximumError = result.stats.maxError;
  this->ReachedMinimumAngle = angles.Below == 0;
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkErrorBoundedRemesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "MaximumHausdorffDistance: " << this->MaximumHausdorffDistance << "\n";
  os << indent << "HausdorffDistanceMode: "
     << (this->HausdorffDistanceMode == ABSOLUTE_DISTANCE ? "Absolute" : "RelativeToDiagonal") << "\n";
  os << indent << "InitialSimplification: " << this->InitialSimplification << "\n";
  os << indent << "WeldDuplicatePoints: " << this->WeldDuplicatePoints << "\n";
  os << indent << "PassInputArrays: " << this->PassInputArrays << "\n";
  os << indent << "SimplificationAngleGuard: " << this->SimplificationAngleGuard << "\n";
  os << indent << "AllowFlips: " << this->AllowFlips << "\n";
  os << indent << "Coarsening: " << this->Coarsening << "\n";
  os << indent << "FinalRelocation: " << this->FinalRelocation << "\n";
  os << indent << "MaximumNumberOfVertices: " << this->MaximumNumberOfVertices << "\n";
  os << indent << "MaximumNumberOfIterations: " << this->MaximumNumberOfIterations << "\n";
  os << indent << "CertificationDepth: " << this->CertificationDepth << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "AchievedMinimumAngle: " << this->AchievedMinimumAngle << "\n";
  os << indent << "AchievedMaximumError: " << this->AchievedMaximumError << "\n";
  os << indent << "AbsoluteErrorBound: " << this->AbsoluteErrorBound << "\n";
  os << indent << "ReachedMinimumAngle: " << this->ReachedMinimumAngle << "\n";
}
