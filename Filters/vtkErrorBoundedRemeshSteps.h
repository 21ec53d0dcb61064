// SPDX-License-Identifier: BSD-3-Clause
// The steps of vtkErrorBoundedRemesh::RequestData (private to the module): what the input side
// (vtkErrorBoundedRemeshInput.cxx: convert, clean, local frame, locator) and the output side
// (vtkErrorBoundedRemeshOutput.cxx: geometry, arrays, summary) share with the class's own file,
// which runs the core between them.
#ifndef vtkErrorBoundedRemeshSteps_h
#define vtkErrorBoundedRemeshSteps_h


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

class vtkErrorBoundedRemesh;

namespace ebrvtk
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
  std::vector<std::array<int, 2>> CreaseEdges; ///< CreasesFromInputLines: line segments, in the core's ids
  /// the points of those lines that no triangle uses, and their coordinates (welding may name a
  /// triangle's point of the same coordinates for them)
  std::vector<std::pair<int, ebr::Vec3>> LineOnlyPoints;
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

// ---- 4. the core -------------------------------------------------------------------------------

// The properties that become the core's options, as RequestData reads them before the run (in the
// order of ebr::Options).
struct CoreProperties
{
  double MinimumAngle;
  bool InitialSimplification;
  double SimplificationAngleGuard;
  bool AllowFlips;
  bool RefuseNonManifoldInput;
  bool Coarsening;
  bool FinalRelocation;
  int MaximumNumberOfVertices;
  vtkIdType MaximumNumberOfIterations;
  int CertificationDepth;
  int NumberOfThreads;
  double FeatureAngle;
};

// The core's options: the properties, and the error bound in world units.

struct OutputAngles
{
  std::vector<double> Face; ///< one a triangle
  double Minimum = 180;     ///< of all the triangles; 0 without triangles
  int Below = 0;            ///< how many triangles fall below MinimumAngle
};

// The angles of the triangles as written: far from the origin (relative to its size), rounding
// the points to world coordinates can move an angle by more than the core's 1e-9 degrees; a
// warning tells where that alone takes faces below `minimumAngle`.

// ---- 1.-3. the input side (vtkErrorBoundedRemeshInput.cxx)
bool convertInput(vtkErrorBoundedRemesh* self, vtkPolyData* input, double minimumAngle,
  double simplificationAngleGuard, bool creasesFromLines, Surface& surface);
vtkIdType cleanSurface(vtkErrorBoundedRemesh* self, bool weld, Surface& surface);
bool setUpLocalFrame(vtkErrorBoundedRemesh* self, double maximumDistance, int mode,
  Surface& surface, LocalFrame& frame);
vtkSmartPointer<vtkPolyData> locatorSurface(const Surface& surface);

// ---- 5.-7. the output side (vtkErrorBoundedRemeshOutput.cxx)
void writeGeometry(const ebr::Result& result, const ebr::Vec3& centre, vtkPolyData* output);
void writeFeatureLines(const ebr::Result& result, vtkPolyData* surface, vtkPolyData* lines);
OutputAngles measureAngles(vtkErrorBoundedRemesh* self, const ebr::Result& result,
  const ebr::Vec3& centre, double minimumAngle);
void warnArraysNotCarriedAfterAbort(vtkErrorBoundedRemesh* self, vtkPolyData* input);
void carryInputArrays(vtkErrorBoundedRemesh* self, vtkPolyData* input, vtkPolyData* output,
  const Surface& surface, const ebr::Result& result, const LocatorQuery& query, bool aborted);
void writeQualityArrays(const OutputAngles& angles, const ebr::Result& result, vtkPolyData* output);
void writeSummary(double minimumAngleTarget, double errorBound, vtkIdType welded,
  const OutputAngles& angles, const ebr::Stats& s, size_t featureEdgesOut, vtkPolyData* output);
} // namespace ebrvtk

#endif
