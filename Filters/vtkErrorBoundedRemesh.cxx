// SPDX-License-Identifier: BSD-3-Clause
//
// vtkErrorBoundedRemesh: a thin adapter around the VTK-free core in Core/ (namespace ebr).
//  1. Check the parameters, collect the surface triangles (polygons and strips triangulated,
//     vertices and lines dropped; each triangle remembers its input cell and input point ids) and
//     check that the points they use are finite.
//  2. Clean: weld points with identical coordinates, drop triangles that repeat a point or repeat
//     another triangle, with warnings.
//  3. Recentre on the surface's bounding box, on each axis where that is exact (the core then works in
//     local coordinates, so a surface far from the origin keeps its precision, and points the core
//     does not move come back bit for bit) and build a vtkStaticCellLocator once on the triangles;
//     it answers every closest-point query.
//  4. Run ebr::remesh() with the options mapped from the properties; progress and abort are forwarded.
//  5. Write the remeshed triangles (centre added back), carry the input's arrays over (closest point
//     on the input), write the MinimumAngle and ApproximationError cell arrays and the run summary.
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

// The surface handed to the core: triangles in the core's point ids (after welding), and for each the
// input cell it comes from and its input point ids (before welding), for carrying the arrays.
struct Surface
{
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

// Copies into `out` the arrays of `in` that can be carried (shared, not copied), with their attribute
// roles. Arrays named in `reserved` are the filter's own (listed in `replaced`); the others that
// cannot be carried are listed, with the reason, in `skipped`: wrong length, not interpolable, ghost
// flags, an attribute role `target` (the output's attributes) does not copy or interpolate (VTK's
// flags, e.g. global ids), or the name of an array already carried (adding a second one by name
// would replace it; the first that can be carried is). Unnamed arrays are carried.
void selectArrays(vtkDataSetAttributes* in, vtkIdType tuples, bool interpolated,
  const std::set<std::string>& reserved, vtkDataSetAttributes* target, vtkDataSetAttributes* out,
  std::vector<std::string>& skipped, std::vector<std::string>& replaced)
{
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

  // 1. parameters, surface triangles, finite coordinates
  if (!std::isfinite(this->MinimumAngle) || !std::isfinite(this->SimplificationAngleGuard))
  {
    vtkErrorMacro(<< "MinimumAngle (" << this->MinimumAngle << ") and SimplificationAngleGuard ("
                  << this->SimplificationAngleGuard << ") must be numbers in [0, 59] degrees.");
    return 0;
  }
  const vtkIdType np = input->GetNumberOfPoints();
  const vtkIdType nVerts = input->GetNumberOfVerts(), nLines = input->GetNumberOfLines();
  const vtkIdType nPolys = input->GetNumberOfPolys(), nStrips = input->GetNumberOfStrips();
  if (nVerts > 0 || nLines > 0)
  {
    vtkWarningMacro(<< "Dropped " << nVerts << " vertex cell(s) and " << nLines
                    << " line cell(s): only surfaces are remeshed.");
  }
  // The core indexes points and triangles with int: larger inputs are refused before any cast.
  if (np > VTK_INT_MAX)
  {
    vtkErrorMacro(<< "The input has " << np << " points; the filter handles at most " << VTK_INT_MAX
                  << ".");
    return 0;
  }
  // Every point a polygon or strip names must exist and, being surface, be finite: checked before
  // any triangulation sees the coordinates. Polygons and strips with fewer than three points are
  // dropped like vertex and line cells, so their ids are not read.
  std::vector<char> used(static_cast<size_t>(np), 0);
  {
    vtkIdType badIds = 0, badIdExample = -1, triangles = 0;
    for (vtkCellArray* cells : { input->GetPolys(), input->GetStrips() })
    {
      auto it = vtk::TakeSmartPointer(cells->NewIterator());
      for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
      {
        vtkIdType n;
        const vtkIdType* ids;
        it->GetCurrentCell(n, ids);
        triangles += n >= 3 ? n - 2 : 0;
        for (vtkIdType k = 0; n >= 3 && k < n; ++k)
          if (ids[k] < 0 || ids[k] >= np || ids[k] > VTK_INT_MAX)
          {
            if (badIds++ == 0)
              badIdExample = ids[k];
          }
          else
            used[ids[k]] = 1;
      }
    }
    if (badIds > 0)
    {
      vtkErrorMacro(<< badIds << " cell corner(s) name points that do not exist, e.g. point "
                    << badIdExample << " (the input has " << np << " points).");
      return 0;
    }
    if (triangles > VTK_INT_MAX)
    {
      vtkErrorMacro(<< "The input's polygons and strips make " << triangles
                    << " triangles; the filter handles at most " << VTK_INT_MAX << ".");
      return 0;
    }
  }
  std::vector<ebr::Vec3> pts(static_cast<size_t>(np), ebr::Vec3::Zero());
  {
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
      pts[i] = ebr::Vec3(x[0], x[1], x[2]);
    }
    if (badPoints > 0)
    {
      vtkErrorMacro(<< badPoints << " point(s) of the surface have NaN or infinite coordinates, e.g. point "
                    << badExample << "; remove or fix them before remeshing.");
      return 0;
    }
  }
  Surface surf;
  surf.Tris.reserve(static_cast<size_t>(nPolys));
  vtkIdType polygons = 0, shortPolys = 0, shortStrips = 0;
  {
    // cell ids of vtkPolyData: vertices, lines, polygons, strips, in that order
    vtkNew<vtkIdList> local;
    vtkNew<vtkPolygon> polygon;
    auto it = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
    vtkIdType cell = nVerts + nLines;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      if (n < 3)
      {
        ++shortPolys;
        continue;
      }
      if (n == 3)
      {
        surf.add(cell, ids[0], ids[1], ids[2]);
        continue;
      }
      ++polygons;
      // The polygon's points come from the checked copy, not from input->GetPoints():
      // vtkCell::Initialize reads them with vtkPoints::GetPoint(id), which writes into the
      // array's one scratch tuple, a data race when two filters read one input in two threads.
      polygon->PointIds->SetNumberOfIds(n);
      polygon->Points->SetNumberOfPoints(n);
      for (vtkIdType k = 0; k < n; ++k)
      {
        polygon->PointIds->SetId(k, ids[k]);
        polygon->Points->SetPoint(k, pts[ids[k]].data());
      }
      local->Reset();
      if (!polygon->Triangulate(local) || local->GetNumberOfIds() < 3)
      {
        // fall back to a fan; bad shapes are the angle pass's business
        for (vtkIdType k = 1; k + 1 < n; ++k)
          surf.add(cell, ids[0], ids[k], ids[k + 1]);
        continue;
      }
      for (vtkIdType k = 0; k + 2 < local->GetNumberOfIds(); k += 3)
        surf.add(cell, ids[local->GetId(k)], ids[local->GetId(k + 1)], ids[local->GetId(k + 2)]);
    }
    auto st = vtk::TakeSmartPointer(input->GetStrips()->NewIterator());
    cell = nVerts + nLines + nPolys;
    for (st->GoToFirstCell(); !st->IsDoneWithTraversal(); st->GoToNextCell(), ++cell)
    {
      vtkIdType n;
      const vtkIdType* ids;
      st->GetCurrentCell(n, ids);
      if (n < 3)
      {
        ++shortStrips;
        continue;
      }
      // every other triangle of a strip turns the other way round
      for (vtkIdType k = 0; k + 2 < n; ++k)
        if (k % 2 == 0)
          surf.add(cell, ids[k], ids[k + 1], ids[k + 2]);
        else
          surf.add(cell, ids[k + 1], ids[k], ids[k + 2]);
    }
  }
  if (shortPolys > 0 || shortStrips > 0)
  {
    vtkWarningMacro(<< "Dropped " << shortPolys << " polygon cell(s) and " << shortStrips
                    << " triangle strip cell(s) with fewer than three points.");
  }
  if (polygons > 0 || nStrips > 0)
  {
    vtkDebugMacro(<< "Triangulated " << polygons << " polygon(s) and " << nStrips << " strip(s).");
  }

  // 2. weld exact duplicates (lowest id kept), then drop triangles that repeat a point or a triangle
  vtkIdType welded = 0;
  if (this->WeldDuplicatePoints)
  {
    std::vector<int> order;
    for (vtkIdType i = 0; i < np; ++i)
      if (used[i])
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
    for (size_t i = 1; i < order.size(); ++i)
      if (pts[order[i]] == pts[order[i - 1]])
      {
        rep[order[i]] = rep[order[i - 1]];
        used[order[i]] = 0;
        ++welded;
      }
    for (auto& t : surf.Tris)
      for (int& v : t)
        v = rep[v];
  }
  {
    std::vector<char> keep(surf.Tris.size(), 1);
    size_t repeated = 0, duplicates = 0;
    std::vector<std::pair<std::array<int, 3>, size_t>> keys;
    keys.reserve(surf.Tris.size());
    for (size_t i = 0; i < surf.Tris.size(); ++i)
    {
      auto t = surf.Tris[i];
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
    surf.keep(keep);
    if (repeated > 0)
    {
      vtkWarningMacro(<< "Dropped " << repeated << " triangle(s) that repeat a point (no area"
                      << (welded > 0 ? ", after welding duplicate points" : "") << ").");
    }
    if (duplicates > 0)
    {
      vtkWarningMacro(<< "Dropped " << duplicates
                      << " duplicate triangle(s): the same three points as an earlier triangle.");
    }
  }
  if (surf.Tris.empty())
  {
    // empty input: empty output, no error
    this->ReachedMinimumAngle = true;
    return 1;
  }
  std::fill(used.begin(), used.end(), 0);
  for (const auto& t : surf.Tris)
    for (int v : t)
      used[v] = 1;

  // 3. bounding box, bound, local coordinates, locator
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkIdType i = 0; i < np; ++i)
    if (used[i])
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], pts[i][k]);
        hi[k] = std::max(hi[k], pts[i][k]);
      }
  const double diag =
    std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
      (hi[2] - lo[2]) * (hi[2] - lo[2]));
  if (!(diag > 0))
  {
    vtkErrorMacro(<< "All points of the surface coincide (" << surf.Tris.size()
                  << " triangle(s) without extent); there is nothing to remesh.");
    return 0;
  }
  if (!std::isfinite(diag))
  {
    vtkErrorMacro(<< "The surface is too large for double precision: its bounding-box diagonal "
                     "overflows (coordinates up to "
                  << std::max({ -lo[0], -lo[1], -lo[2], hi[0], hi[1], hi[2] }) << ").");
    return 0;
  }
  const double delta = this->HausdorffDistanceMode == ABSOLUTE_DISTANCE
    ? this->MaximumHausdorffDistance
    : this->MaximumHausdorffDistance * diag;
  if (!(delta > 0) || !std::isfinite(delta))
  {
    vtkErrorMacro(<< "The error bound must be positive and finite (MaximumHausdorffDistance = "
                  << this->MaximumHausdorffDistance << ", "
                  << (this->HausdorffDistanceMode == ABSOLUTE_DISTANCE ? "absolute"
                                                                       : "relative to the diagonal")
                  << ", bounding-box diagonal " << diag << ").");
    return 0;
  }
  this->AbsoluteErrorBound = delta;
  // Local coordinates p - c, c added back on output. Each axis is shifted only where the surface's
  // coordinates on it are within a factor two of each other (0 < lo and hi <= 2 lo, or the mirror
  // for negative ones), by the centre c = lo/2 + hi/2 of the box: c lies in [lo, hi] (rounding is
  // monotone), so c/2 <= p <= 2c for every p and p - c is exact (Sterbenz); then (p - c) + c is p
  // again, and a point the core does not move comes back bit for bit. Elsewhere c = 0 (exact too):
  // the axis spans 0, or hi > 2 lo, so every |p| is below twice the extent and a shift would not
  // gain more than one bit. A surface far from the origin for its size is recentred. The test and
  // the halving are exact under a power-of-two scaling of the input, so c scales with it.
  ebr::Vec3 centre = ebr::Vec3::Zero();
  for (int k = 0; k < 3; ++k)
  {
    const bool positive = lo[k] > 0 && hi[k] <= 2 * lo[k];
    const bool negative = hi[k] < 0 && lo[k] >= 2 * hi[k];
    const double c = 0.5 * lo[k] + 0.5 * hi[k];
    if ((positive || negative) && lo[k] <= c && c <= hi[k]) // (the halves could underflow)
      centre[k] = c;
  }
  for (vtkIdType i = 0; i < np; ++i)
    pts[i] = used[i] ? ebr::Vec3(pts[i] - centre) : ebr::Vec3::Zero();
  vtkNew<vtkPolyData> surface;
  {
    vtkNew<vtkCellArray> cells;
    cells->AllocateExact(
      static_cast<vtkIdType>(surf.Tris.size()), 3 * static_cast<vtkIdType>(surf.Tris.size()));
    for (const auto& t : surf.Tris)
    {
      const vtkIdType c[3] = { t[0], t[1], t[2] };
      cells->InsertNextCell(3, c);
    }
    vtkNew<vtkPoints> p;
    p->SetDataTypeToDouble();
    p->SetNumberOfPoints(np);
    for (vtkIdType i = 0; i < np; ++i)
      p->SetPoint(i, pts[i].data());
    surface->SetPoints(p);
    surface->SetPolys(cells);
  }
  LocatorQuery query(surface, 4.0 * delta);

  // 4. the core
  ebr::Options opt;
  opt.minAngle = this->MinimumAngle;
  opt.maxError = delta;
  opt.initialSimplification = this->InitialSimplification;
  opt.simplificationAngleGuard = this->SimplificationAngleGuard;
  opt.allowFlips = this->AllowFlips;
  opt.coarsening = this->Coarsening;
  opt.finalRelocation = this->FinalRelocation;
  opt.maxVertices = this->MaximumNumberOfVertices;
  // the core's default cap, 4 x (input vertices) + 1000, would overflow an int past 536 million
  if (opt.maxVertices == 0 && std::count(used.begin(), used.end(), 1) > (VTK_INT_MAX - 1000) / 4)
    opt.maxVertices = VTK_INT_MAX;
  opt.maxOperations = static_cast<long long>(this->MaximumNumberOfIterations);
  opt.certifyDepth = this->CertificationDepth;
  opt.threads = this->NumberOfThreads;
  bool aborted = false; // the core stops exactly when this callback says so
  opt.progress = [this, &aborted](double f) {
    this->UpdateProgress(f);
    aborted = aborted || abortRequested(this);
    return !aborted;
  };
  ebr::Result res = ebr::remesh(pts, surf.Tris, query, opt);
  if (!res.ok)
  {
    std::ostringstream hint;
    if (welded > 0 && res.message.find("non-manifold") != std::string::npos)
      hint << " (after welding " << welded
           << " duplicate point(s); WeldDuplicatePoints off keeps coincident points apart)";
    vtkErrorMacro(<< "Cannot remesh this input: " << res.message << hint.str() << ".");
    return 0;
  }
  for (const auto& w : res.warnings)
  {
    vtkWarningMacro(<< withPropertyNames(w) << ".");
  }
  query.prepare(); // (the output's closest points need the locator; the core built it, if it ran)

  // 5. output: points (centre added back), triangles, carried arrays, own arrays, summary
  const vtkIdType nOutPts = static_cast<vtkIdType>(res.points.size());
  const vtkIdType nOutTris = static_cast<vtkIdType>(res.triangles.size());
  vtkNew<vtkPoints> outPts;
  outPts->SetDataTypeToDouble();
  outPts->SetNumberOfPoints(nOutPts);
  for (vtkIdType i = 0; i < nOutPts; ++i)
  {
    const ebr::Vec3 x = res.points[i] + centre;
    outPts->SetPoint(i, x.data());
  }
  vtkNew<vtkCellArray> outCells;
  outCells->AllocateExact(nOutTris, 3 * nOutTris);
  for (const auto& t : res.triangles)
  {
    const vtkIdType c[3] = { t[0], t[1], t[2] };
    outCells->InsertNextCell(3, c);
  }
  output->SetPoints(outPts);
  output->SetPolys(outCells);
  // The angles of the triangles as returned: far from the origin (relative to its size), rounding
  // the points to world coordinates can move an angle by more than the core's 1e-9 degrees.
  std::vector<double> faceAngle(static_cast<size_t>(nOutTris));
  double minimumAngle = 180, roundingDeficit = 0;
  int below = 0, belowByRounding = 0;
  for (vtkIdType i = 0; i < nOutTris; ++i)
  {
    const auto& t = res.triangles[i];
    const double a = ebr::minAngle(
      res.points[t[0]] + centre, res.points[t[1]] + centre, res.points[t[2]] + centre);
    faceAngle[i] = a;
    minimumAngle = std::min(minimumAngle, a);
    if (a < this->MinimumAngle - 1e-9)
    {
      ++below;
      if (res.faceMinAngle[i] >= this->MinimumAngle - 1e-9)
      {
        ++belowByRounding;
        roundingDeficit = std::max(roundingDeficit, this->MinimumAngle - a);
      }
    }
  }
  if (nOutTris == 0)
    minimumAngle = 0;
  if (belowByRounding > 0)
  {
    vtkWarningMacro(<< belowByRounding << " face(s) fall below " << this->MinimumAngle
                    << " degrees, by at most " << roundingDeficit
                    << ", only by rounding the output points to world coordinates (the surface "
                       "lies far from the origin for its size).");
  }

  const char* summaryNames[] = { "MinimumAngleTarget", "HausdorffDistanceBound",
    "AchievedMinimumAngle", "AchievedMaximumError", "InputMinimumAngle", "InputVertices",
    "OutputVertices", "WeldedPoints", "SimplificationCollapses", "Collapses", "Relocations", "Splits",
    "Flips", "CoarseningCollapses", "FacesBelowMinimumAngle", "ElapsedSeconds", "Threads" };
  // After an abort, point and cell data are not carried: that is a closest-point query per output
  // point and cell (about 20 ms on genus2's 5k faces, seconds on a million), and the user asked
  // to stop. Field data is copied (no work).
  const bool carryAttributes = !aborted;
  if (this->PassInputArrays && aborted &&
    (input->GetPointData()->GetNumberOfArrays() > 0 || input->GetCellData()->GetNumberOfArrays() > 0))
  {
    vtkWarningMacro(<< "Aborted: the input's point and cell arrays are not carried to the output.");
  }
  if (this->PassInputArrays)
  {
    std::vector<std::string> skipped, replaced;
    // point data: interpolated at the closest point on the input triangle, in its input point ids
    vtkNew<vtkPointData> fromPD;
    if (carryAttributes)
      selectArrays(
        input->GetPointData(), np, true, {}, output->GetPointData(), fromPD, skipped, replaced);
    if (fromPD->GetNumberOfArrays() > 0)
    {
      vtkPointData* outPD = output->GetPointData();
      outPD->InterpolateAllocate(fromPD, nOutPts);
      vtkNew<vtkIdList> ids;
      ids->SetNumberOfIds(3);
      for (vtkIdType i = 0; i < nOutPts; ++i)
      {
        double x[3] = { res.points[i][0], res.points[i][1], res.points[i][2] }, cp[3], w[3];
        const vtkIdType t = query.nearest(x, cp);
        const auto& tri = surf.Tris[t];
        triangleWeights(cp, pts[tri[0]].data(), pts[tri[1]].data(), pts[tri[2]].data(), w);
        for (int k = 0; k < 3; ++k)
          ids->SetId(k, surf.InputIds[t][k]);
        outPD->InterpolatePoint(fromPD, i, ids, w);
      }
      notAllocated(fromPD, outPD, "point", skipped);
    }
    // cell data: copied from the input cell whose triangle is closest to the centroid
    vtkNew<vtkCellData> fromCD;
    if (carryAttributes)
      selectArrays(input->GetCellData(), input->GetNumberOfCells(), false,
        { MinimumAngleArrayName(), ApproximationErrorArrayName() }, output->GetCellData(), fromCD,
        skipped, replaced);
    if (fromCD->GetNumberOfArrays() > 0)
    {
      vtkCellData* outCD = output->GetCellData();
      outCD->CopyAllocate(fromCD, nOutTris);
      for (vtkIdType c = 0; c < nOutTris; ++c)
      {
        const auto& t = res.triangles[c];
        const ebr::Vec3 g = (res.points[t[0]] + res.points[t[1]] + res.points[t[2]]) / 3.0;
        double x[3] = { g[0], g[1], g[2] }, cp[3];
        outCD->CopyData(fromCD, surf.InputCell[query.nearest(x, cp)], c);
      }
      notAllocated(fromCD, outCD, "cell", skipped);
    }
    // field data: copied, the summary replaces arrays of the same name
    const std::set<std::string> summary(std::begin(summaryNames), std::end(summaryNames));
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
    if (!skipped.empty())
    {
      vtkWarningMacro(<< "Input arrays not carried to the output: " << joined(skipped) << ".");
    }
    if (!replaced.empty())
    {
      vtkWarningMacro(<< "Input arrays replaced by the filter's own of the same name: "
                      << joined(replaced) << ".");
    }
  }

  vtkNew<vtkDoubleArray> angles, errors;
  angles->SetName(MinimumAngleArrayName());
  errors->SetName(ApproximationErrorArrayName());
  angles->SetNumberOfTuples(nOutTris);
  errors->SetNumberOfTuples(nOutTris);
  for (vtkIdType i = 0; i < nOutTris; ++i)
  {
    angles->SetValue(i, faceAngle[i]);
    errors->SetValue(i, res.faceError[i]);
  }
  output->GetCellData()->AddArray(angles);
  output->GetCellData()->AddArray(errors);
  output->GetCellData()->SetActiveScalars(MinimumAngleArrayName());

  const ebr::Stats& s = res.stats;
  const double values[] = { this->MinimumAngle, delta, minimumAngle, s.maxError, s.inputMinAngle,
    static_cast<double>(s.inputVertices), static_cast<double>(s.outputVertices),
    static_cast<double>(welded), static_cast<double>(s.simplifyCollapses),
    static_cast<double>(s.collapses), static_cast<double>(s.relocations + s.finalRelocations),
    static_cast<double>(s.splits), static_cast<double>(s.flips),
    static_cast<double>(s.coarseningCollapses), static_cast<double>(below), s.seconds,
    static_cast<double>(s.threads) };
  static_assert(sizeof(values) / sizeof(values[0]) == sizeof(summaryNames) / sizeof(summaryNames[0]),
    "one value per summary name");
  for (size_t i = 0; i < sizeof(values) / sizeof(values[0]); ++i)
    addFieldValue(output->GetFieldData(), summaryNames[i], values[i]);

  this->AchievedMinimumAngle = minimumAngle;
  this->AchievedMaximumError = s.maxError;
  this->ReachedMinimumAngle = below == 0;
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
