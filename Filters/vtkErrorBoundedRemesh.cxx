// SPDX-License-Identifier: BSD-3-Clause
//
// vtkErrorBoundedRemesh: a thin adapter around the VTK-free core in Core/ (namespace ebr).
//  1. Validate the input: finite coordinates; collect triangles (polygons and strips triangulated,
//     vertices and lines dropped, triangles that repeat a point dropped), with warnings.
//  2. Build a vtkStaticCellLocator once on those triangles; it answers every closest-point query.
//  3. Run ebr::remesh() with the options mapped from the properties; progress and abort are forwarded.
//  4. Write the remeshed triangles, the MinimumAngle and ApproximationError cell arrays and the run
//     summary as field data.
#include "vtkErrorBoundedRemesh.h"

#include "ebrRemesher.h"

#include "vtkCellArray.h"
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
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkStaticCellLocator.h"
#include "vtkTriangleStrip.h"
#include "vtkVersionMacros.h"

#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkErrorBoundedRemesh);

namespace
{
// Closest points on the input triangles through one vtkStaticCellLocator. A radius search around the
// bound is tried first (cheap); past it, the global search.
class LocatorQuery : public ebr::ClosestPointQuery
{
public:
  LocatorQuery(vtkPolyData* surface, double radius)
    : Radius(radius)
  {
    this->Locator->SetDataSet(surface);
    this->Locator->BuildLocator();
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

private:
  vtkNew<vtkStaticCellLocator> Locator;
  vtkNew<vtkGenericCell> Cell;
  double Radius;
};

void addFieldValue(vtkFieldData* fd, const char* name, double v)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, v);
  fd->AddArray(a);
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

  // 1. input validation and triangles
  const vtkIdType np = input->GetNumberOfPoints();
  std::vector<ebr::Vec3> pts(static_cast<size_t>(np));
  vtkIdType badPoints = 0, badExample = -1;
  for (vtkIdType i = 0; i < np; ++i)
  {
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
    vtkErrorMacro(<< badPoints << " point(s) have NaN or infinite coordinates, e.g. point "
                  << badExample << "; remove or fix them before remeshing.");
    return 0;
  }
  if (input->GetNumberOfVerts() > 0 || input->GetNumberOfLines() > 0)
  {
    vtkWarningMacro(<< "Dropped " << input->GetNumberOfVerts() << " vertex cell(s) and "
                    << input->GetNumberOfLines() << " line cell(s): only surfaces are remeshed.");
  }
  std::vector<std::array<int, 3>> tris;
  tris.reserve(static_cast<size_t>(input->GetNumberOfPolys()));
  vtkIdType polygons = 0;
  {
    vtkNew<vtkIdList> ids, local;
    vtkNew<vtkPolygon> polygon;
    auto polys = input->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(ids);)
    {
      const vtkIdType n = ids->GetNumberOfIds();
      if (n < 3)
        continue;
      if (n == 3)
      {
        tris.push_back({ static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
          static_cast<int>(ids->GetId(2)) });
        continue;
      }
      ++polygons;
      polygon->Initialize(static_cast<int>(n), ids->GetPointer(0), input->GetPoints());
      local->Reset();
      if (!polygon->Triangulate(local) || local->GetNumberOfIds() < 3)
      {
        // fall back to a fan; bad shapes are the angle pass's business
        for (vtkIdType k = 1; k + 1 < n; ++k)
          tris.push_back({ static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(k)),
            static_cast<int>(ids->GetId(k + 1)) });
        continue;
      }
      for (vtkIdType k = 0; k + 2 < local->GetNumberOfIds(); k += 3)
        tris.push_back({ static_cast<int>(ids->GetId(local->GetId(k))),
          static_cast<int>(ids->GetId(local->GetId(k + 1))),
          static_cast<int>(ids->GetId(local->GetId(k + 2))) });
    }
    if (input->GetNumberOfStrips() > 0)
    {
      vtkNew<vtkCellArray> stripTris;
      auto strips = input->GetStrips();
      for (strips->InitTraversal(); strips->GetNextCell(ids);)
        vtkTriangleStrip::DecomposeStrip(
          static_cast<int>(ids->GetNumberOfIds()), ids->GetPointer(0), stripTris);
      for (stripTris->InitTraversal(); stripTris->GetNextCell(ids);)
        tris.push_back({ static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
          static_cast<int>(ids->GetId(2)) });
    }
  }
  if (polygons > 0 || input->GetNumberOfStrips() > 0)
  {
    vtkDebugMacro(<< "Triangulated " << polygons << " polygon(s) and " << input->GetNumberOfStrips()
                  << " strip(s).");
  }
  const int repeated = ebr::dropRepeatedVertexFaces(tris);
  if (repeated > 0)
  {
    vtkWarningMacro(<< "Dropped " << repeated << " triangle(s) that repeat a point (no area).");
  }
  if (tris.empty())
  {
    // empty input: empty output, no error
    this->ReachedMinimumAngle = true;
    return 1;
  }

  // bounding box of the points the triangles use
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (const auto& t : tris)
    for (int v : t)
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], pts[v][k]);
        hi[k] = std::max(hi[k], pts[v][k]);
      }
  const double diag =
    std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
      (hi[2] - lo[2]) * (hi[2] - lo[2]));
  const double delta = this->HausdorffDistanceMode == ABSOLUTE_DISTANCE
    ? this->MaximumHausdorffDistance
    : this->MaximumHausdorffDistance * diag;
  if (!(delta > 0) || !std::isfinite(delta))
  {
    vtkErrorMacro(<< "The error bound must be positive (MaximumHausdorffDistance = "
                  << this->MaximumHausdorffDistance << ", bounding-box diagonal " << diag << ").");
    return 0;
  }
  this->AbsoluteErrorBound = delta;

  // 2. the locator on the input triangles, in the order the core sees them
  vtkNew<vtkPolyData> surface;
  {
    vtkNew<vtkCellArray> cells;
    cells->AllocateExact(static_cast<vtkIdType>(tris.size()), 3 * static_cast<vtkIdType>(tris.size()));
    for (const auto& t : tris)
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

  // 3. the core
  ebr::Options opt;
  opt.minAngle = this->MinimumAngle;
  opt.maxError = delta;
  opt.initialSimplification = this->InitialSimplification;
  opt.simplificationAngleGuard = this->SimplificationAngleGuard;
  opt.allowFlips = this->AllowFlips;
  opt.finalRelocation = this->FinalRelocation;
  opt.maxVertices = this->MaximumNumberOfVertices;
  opt.maxOperations = static_cast<long long>(this->MaximumNumberOfIterations);
  opt.certifyDepth = this->CertificationDepth;
  opt.progress = [this](double f) {
    this->UpdateProgress(f);
    return !abortRequested(this);
  };
  ebr::Result res = ebr::remesh(pts, tris, query, opt);
  if (!res.ok)
  {
    vtkErrorMacro(<< "Cannot remesh this input: " << res.message << ".");
    return 0;
  }
  for (const auto& w : res.warnings)
  {
    vtkWarningMacro(<< w << ".");
  }

  // 4. output
  vtkNew<vtkPoints> outPts;
  outPts->SetDataTypeToDouble();
  outPts->SetNumberOfPoints(static_cast<vtkIdType>(res.points.size()));
  for (size_t i = 0; i < res.points.size(); ++i)
    outPts->SetPoint(static_cast<vtkIdType>(i), res.points[i].data());
  vtkNew<vtkCellArray> outCells;
  outCells->AllocateExact(
    static_cast<vtkIdType>(res.triangles.size()), 3 * static_cast<vtkIdType>(res.triangles.size()));
  for (const auto& t : res.triangles)
  {
    const vtkIdType c[3] = { t[0], t[1], t[2] };
    outCells->InsertNextCell(3, c);
  }
  output->SetPoints(outPts);
  output->SetPolys(outCells);
  vtkNew<vtkDoubleArray> angles, errors;
  angles->SetName(MinimumAngleArrayName());
  errors->SetName(ApproximationErrorArrayName());
  angles->SetNumberOfTuples(static_cast<vtkIdType>(res.triangles.size()));
  errors->SetNumberOfTuples(static_cast<vtkIdType>(res.triangles.size()));
  for (size_t i = 0; i < res.triangles.size(); ++i)
  {
    angles->SetValue(static_cast<vtkIdType>(i), res.faceMinAngle[i]);
    errors->SetValue(static_cast<vtkIdType>(i), res.faceError[i]);
  }
  output->GetCellData()->AddArray(angles);
  output->GetCellData()->AddArray(errors);
  output->GetCellData()->SetActiveScalars(MinimumAngleArrayName());

  const ebr::Stats& s = res.stats;
  vtkFieldData* fd = output->GetFieldData();
  addFieldValue(fd, "MinimumAngleTarget", this->MinimumAngle);
  addFieldValue(fd, "HausdorffDistanceBound", delta);
  addFieldValue(fd, "AchievedMinimumAngle", s.outputMinAngle);
  addFieldValue(fd, "AchievedMaximumError", s.maxError);
  addFieldValue(fd, "InputMinimumAngle", s.inputMinAngle);
  addFieldValue(fd, "InputVertices", s.inputVertices);
  addFieldValue(fd, "OutputVertices", s.outputVertices);
  addFieldValue(fd, "SimplificationCollapses", static_cast<double>(s.simplifyCollapses));
  addFieldValue(fd, "Collapses", static_cast<double>(s.collapses));
  addFieldValue(fd, "Relocations", static_cast<double>(s.relocations + s.finalRelocations));
  addFieldValue(fd, "Splits", static_cast<double>(s.splits));
  addFieldValue(fd, "Flips", static_cast<double>(s.flips));
  addFieldValue(fd, "FacesBelowMinimumAngle", s.facesBelowMinAngle);
  addFieldValue(fd, "ElapsedSeconds", s.seconds);

  this->AchievedMinimumAngle = s.outputMinAngle;
  this->AchievedMaximumError = s.maxError;
  this->ReachedMinimumAngle = s.reachedMinAngle;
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
  os << indent << "SimplificationAngleGuard: " << this->SimplificationAngleGuard << "\n";
  os << indent << "AllowFlips: " << this->AllowFlips << "\n";
  os << indent << "FinalRelocation: " << this->FinalRelocation << "\n";
  os << indent << "MaximumNumberOfVertices: " << this->MaximumNumberOfVertices << "\n";
  os << indent << "MaximumNumberOfIterations: " << this->MaximumNumberOfIterations << "\n";
  os << indent << "CertificationDepth: " << this->CertificationDepth << "\n";
  os << indent << "AchievedMinimumAngle: " << this->AchievedMinimumAngle << "\n";
  os << indent << "AchievedMaximumError: " << this->AchievedMaximumError << "\n";
  os << indent << "AbsoluteErrorBound: " << this->AbsoluteErrorBound << "\n";
  os << indent << "ReachedMinimumAngle: " << this->ReachedMinimumAngle << "\n";
}
