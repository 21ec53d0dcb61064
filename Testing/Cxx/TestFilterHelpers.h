// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the filter tests: a message log, mesh reading, and checks that do not rely on the
// filter's own bookkeeping (sampled distances with locators built here, topology with VTK filters).
#ifndef TestFilterHelpers_h
#define TestFilterHelpers_h

#include "vtkErrorBoundedRemesh.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFeatureEdges.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkStaticCellLocator.h"
#include "vtkTriangle.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace ebrtest
{
struct Log
{
  std::vector<std::string> Errors, Warnings;
  static void cb(vtkObject*, unsigned long ev, void* cd, void* calldata)
  {
    auto* l = static_cast<Log*>(cd);
    (ev == vtkCommand::ErrorEvent ? l->Errors : l->Warnings)
      .push_back(calldata ? static_cast<const char*>(calldata) : "");
  }
  void watch(vtkObject* o)
  {
    vtkNew<vtkCallbackCommand> c;
    c->SetCallback(&Log::cb);
    c->SetClientData(this);
    o->AddObserver(vtkCommand::ErrorEvent, c);
    o->AddObserver(vtkCommand::WarningEvent, c);
  }
  bool mentions(const std::vector<std::string>& v, const char* s) const
  {
    for (const auto& m : v)
      if (m.find(s) != std::string::npos)
        return true;
    return false;
  }
};

inline vtkSmartPointer<vtkPolyData> readMesh(const std::string& path)
{
  vtkSmartPointer<vtkPolyData> pd;
  if (path.size() > 4 && path.substr(path.size() - 4) == ".ply")
  {
    vtkNew<vtkPLYReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    pd = r->GetOutput();
  }
  else
  {
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    pd = r->GetOutput();
  }
  return pd;
}

// Bounding-box diagonal of the points the surface uses (those of polygons and strips with at least
// three points; isolated points and vertex or line cells left out), computed here: the filter's
// relative bound is a fraction of it.
inline double diagonalOf(vtkPolyData* pd)
{
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  bool any = false;
  vtkNew<vtkIdList> ids;
  for (vtkCellArray* cells : { pd->GetPolys(), pd->GetStrips() })
    for (cells->InitTraversal(); cells->GetNextCell(ids);)
      for (vtkIdType k = 0; ids->GetNumberOfIds() >= 3 && k < ids->GetNumberOfIds(); ++k)
      {
        double x[3];
        pd->GetPoint(ids->GetId(k), x);
        any = true;
        for (int j = 0; j < 3; ++j)
        {
          lo[j] = std::min(lo[j], x[j]);
          hi[j] = std::max(hi[j], x[j]);
        }
      }
  if (!any)
    return 0;
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
    (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

// The bound delta a run of f on `surface` must keep, from f's settings (not from its results):
// MaximumHausdorffDistance itself, or that fraction of the surface's diagonal (diagonalOf).
inline double boundOf(vtkErrorBoundedRemesh* f, vtkPolyData* surface)
{
  return f->GetHausdorffDistanceMode() == vtkErrorBoundedRemesh::ABSOLUTE_DISTANCE
    ? f->GetMaximumHausdorffDistance()
    : f->GetMaximumHausdorffDistance() * diagonalOf(surface);
}

// max over dense barycentric samples of A's triangles of the distance to B (own locator on B)
inline double sampledDistance(vtkPolyData* a, vtkPolyData* b, int n)
{
  vtkNew<vtkStaticCellLocator> loc;
  loc->SetDataSet(b);
  loc->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  vtkNew<vtkIdList> ids;
  double worst = 0;
  auto polys = a->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    double p[3][3];
    for (int k = 0; k < 3; ++k)
      a->GetPoint(ids->GetId(k), p[k]);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
      {
        double u = double(i) / n, v = double(j) / n, x[3], cp[3], d2;
        for (int k = 0; k < 3; ++k)
          x[k] = (1 - u - v) * p[0][k] + u * p[1][k] + v * p[2][k];
        vtkIdType cid;
        int sub;
        loc->FindClosestPoint(x, cp, cell, cid, sub, d2);
        worst = std::max(worst, std::sqrt(d2));
      }
  }
  return worst;
}

struct Topology
{
  long long Euler = 0;
  int Components = 0, BoundaryLoops = 0, NonManifoldEdges = 0;
};

inline Topology topologyOf(vtkPolyData* pd)
{
  Topology t;
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  std::set<vtkIdType> verts;
  vtkNew<vtkIdList> ids;
  auto polys = pd->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % ids->GetNumberOfIds());
      edges.insert({ std::min(a, b), std::max(a, b) });
      verts.insert(a);
    }
  t.Euler = static_cast<long long>(verts.size()) - static_cast<long long>(edges.size()) +
    pd->GetNumberOfPolys();
  vtkNew<vtkPolyDataConnectivityFilter> conn;
  conn->SetInputData(pd);
  conn->SetExtractionModeToAllRegions();
  conn->Update();
  t.Components = conn->GetNumberOfExtractedRegions();
  vtkNew<vtkFeatureEdges> fe;
  fe->SetInputData(pd);
  fe->BoundaryEdgesOn();
  fe->FeatureEdgesOff();
  fe->ManifoldEdgesOff();
  fe->NonManifoldEdgesOff();
  fe->Update();
  if (fe->GetOutput()->GetNumberOfLines() > 0)
  {
    vtkNew<vtkPolyDataConnectivityFilter> bc;
    bc->SetInputConnection(fe->GetOutputPort());
    bc->SetExtractionModeToAllRegions();
    bc->Update();
    t.BoundaryLoops = bc->GetNumberOfExtractedRegions();
  }
  vtkNew<vtkFeatureEdges> nm;
  nm->SetInputData(pd);
  nm->BoundaryEdgesOff();
  nm->FeatureEdgesOff();
  nm->ManifoldEdgesOff();
  nm->NonManifoldEdgesOn();
  nm->Update();
  t.NonManifoldEdges = static_cast<int>(nm->GetOutput()->GetNumberOfLines());
  return t;
}

inline double field(vtkPolyData* pd, const char* name)
{
  auto a = pd->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : std::nan("");
}

inline bool samePolyData(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() || a->GetNumberOfPolys() != b->GetNumberOfPolys())
    return false;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
      return false;
  }
  vtkNew<vtkIdList> x, y;
  auto pa = a->GetPolys();
  auto pb = b->GetPolys();
  pa->InitTraversal();
  pb->InitTraversal();
  while (pa->GetNextCell(x))
  {
    if (!pb->GetNextCell(y) || x->GetNumberOfIds() != y->GetNumberOfIds())
      return false;
    for (vtkIdType k = 0; k < x->GetNumberOfIds(); ++k)
      if (x->GetId(k) != y->GetId(k))
        return false;
  }
  return true;
}

// Runs a filter with default settings on pd, its errors and warnings collected in log.
inline vtkSmartPointer<vtkErrorBoundedRemesh> runLogged(vtkPolyData* pd, Log& log)
{
  auto f = vtkSmartPointer<vtkErrorBoundedRemesh>::New();
  log.watch(f);
  f->SetInputData(pd);
  f->Update();
  return f;
}

inline vtkSmartPointer<vtkPolyData> sphere(int res)
{
  vtkNew<vtkSphereSource> s;
  s->SetThetaResolution(res);
  s->SetPhiResolution(res);
  s->Update();
  vtkSmartPointer<vtkPolyData> pd = vtkSmartPointer<vtkPolyData>::New();
  pd->DeepCopy(s->GetOutput());
  return pd;
}

// Output faces that point against the reference triangle nearest to their centroid (fold-overs, or
// an orientation other than the reference's).
inline int foldedFaces(vtkPolyData* out, vtkPolyData* input)
{
  vtkNew<vtkStaticCellLocator> loc;
  loc->SetDataSet(input);
  loc->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  vtkNew<vtkIdList> ids, iids;
  int folded = 0;
  auto polys = out->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    double p[3][3], c[3] = { 0, 0, 0 }, n[3], m[3], cp[3], d2;
    for (int k = 0; k < 3; ++k)
    {
      out->GetPoint(ids->GetId(k), p[k]);
      for (int j = 0; j < 3; ++j)
        c[j] += p[k][j] / 3.0;
    }
    vtkTriangle::ComputeNormal(p[0], p[1], p[2], n);
    vtkIdType cid;
    int sub;
    loc->FindClosestPoint(c, cp, cell, cid, sub, d2);
    input->GetCellPoints(cid, iids);
    double a[3], b[3], e[3];
    input->GetPoint(iids->GetId(0), a);
    input->GetPoint(iids->GetId(1), b);
    input->GetPoint(iids->GetId(2), e);
    vtkTriangle::ComputeNormal(a, b, e, m);
    if (vtkMath::Dot(n, m) <= 0)
      ++folded;
  }
  return folded;
}
} // namespace ebrtest

#endif
