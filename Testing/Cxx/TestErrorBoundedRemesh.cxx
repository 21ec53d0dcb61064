// SPDX-License-Identifier: BSD-3-Clause
// Tests of vtkErrorBoundedRemesh through VTK only. Every guarantee is checked independently of the
// filter's own bookkeeping: angles with vtkMeshQuality, the two-sided distance by dense sampling
// against locators built here, topology with vtkFeatureEdges / vtkPolyDataConnectivityFilter.
//
//   TestErrorBoundedRemesh guarantees FILE [THETA]
//   TestErrorBoundedRemesh deterministic FILE
//   TestErrorBoundedRemesh badinput DATA_DIR
#include "TestFilterHelpers.h"
#include "TestHarness.h"

#include "vtkErrorBoundedRemesh.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFeatureEdges.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkMeshQuality.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkStaticCellLocator.h"
#include "vtkStripper.h"
#include "vtkTriangle.h"
#include "vtkVersionMacros.h"
#include "vtkXMLPolyDataReader.h"

#include <cmath>
#include <limits>
#include <set>
#include <string>

namespace
{
using namespace ebrtest;

// ------------------------------------------------------------------------------------------------
int guarantees(const std::string& path, double theta)
{
  auto input = readMesh(path);
  CHECK(input->GetNumberOfPolys() > 0);
  vtkNew<vtkPolyData> before;
  before->DeepCopy(input);
  const vtkMTimeType mtime = input->GetMTime();

  vtkNew<vtkErrorBoundedRemesh> f;
  Log log;
  log.watch(f);
  f->SetInputData(input);
  f->SetMinimumAngle(theta);
  f->SetMaximumHausdorffDistance(0.002);
  f->Update();
  CHECK_MSG(log.Errors.empty(), log.Errors.empty() ? "" : log.Errors[0]);
  vtkPolyData* out = f->GetOutput();
  CHECK(out->GetNumberOfPolys() > 0);
  const double delta = 0.002 * diagonalOf(input);
  CHECK(std::abs(f->GetAbsoluteErrorBound() - delta) <= 1e-12 * delta);
  CHECK(std::abs(field(out, "HausdorffDistanceBound") - delta) <= 1e-12 * delta);

  // input untouched
  CHECK(samePolyData(input, before));
  CHECK(input->GetMTime() == mtime);

  // angles by vtkMeshQuality
  vtkNew<vtkMeshQuality> q;
  q->SetInputData(out);
  q->SetTriangleQualityMeasureToMinAngle();
  q->Update();
  auto quality = q->GetOutput()->GetCellData()->GetArray("Quality");
  auto angles = out->GetCellData()->GetArray(vtkErrorBoundedRemesh::MinimumAngleArrayName());
  auto errors = out->GetCellData()->GetArray(vtkErrorBoundedRemesh::ApproximationErrorArrayName());
  CHECK(quality && angles && errors);
  double qmin = 180;
  bool arraysAgree = true;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    qmin = std::min(qmin, quality->GetTuple1(c));
    arraysAgree &= std::abs(quality->GetTuple1(c) - angles->GetTuple1(c)) < 1e-6;
    arraysAgree &= errors->GetTuple1(c) <= delta * (1 + 1e-12) && errors->GetTuple1(c) >= 0;
  }
  CHECK(arraysAgree);
  CHECK_MSG(f->GetReachedMinimumAngle(), path + " did not reach " + std::to_string(theta));
  if (f->GetReachedMinimumAngle())
    CHECK_MSG(qmin >= theta - 1e-6, std::to_string(qmin));
  CHECK(std::abs(qmin - f->GetAchievedMinimumAngle()) < 1e-6);

  // two-sided distance by dense sampling, own locators
  const double d1 = sampledDistance(out, input, 8);
  const double d2 = sampledDistance(input, out, 3);
  std::printf("%s: V %lld -> %lld, min angle %.3f, sampled error %.4g%% / %.4g%% of diag, certified %.4g%%\n",
    path.c_str(), static_cast<long long>(input->GetNumberOfPoints()),
    static_cast<long long>(out->GetNumberOfPoints()), qmin, 100 * d1 / diagonalOf(input),
    100 * d2 / diagonalOf(input), 100 * f->GetAchievedMaximumError() / diagonalOf(input));
  CHECK_MSG(d1 <= delta * (1 + 1e-9), std::to_string(d1 / delta));
  CHECK_MSG(d2 <= delta * (1 + 1e-9), std::to_string(d2 / delta));
  CHECK(f->GetAchievedMaximumError() >= std::max(d1, d2) * (1 - 1e-9));
  CHECK(f->GetAchievedMaximumError() <= delta * (1 + 1e-12));

  // topology kept, output 2-manifold
  Topology ti = topologyOf(input), to = topologyOf(out);
  CHECK(ti.Euler == to.Euler);
  CHECK(ti.Components == to.Components);
  CHECK(ti.BoundaryLoops == to.BoundaryLoops);
  CHECK(to.NonManifoldEdges == 0);

  // no fold-over: each output face faces the same way as the input face nearest to its centroid
  const int folded = foldedFaces(out, input);
  CHECK_MSG(folded == 0, std::to_string(folded) + " faces point against the input");
  return 0;
}

int deterministic(const std::string& path)
{
  auto input = readMesh(path);
  vtkNew<vtkErrorBoundedRemesh> a, b;
  a->SetInputData(input);
  b->SetInputData(input);
  a->Update();
  b->Update();
  CHECK(a->GetOutput()->GetNumberOfPolys() > 0);
  CHECK(samePolyData(a->GetOutput(), b->GetOutput()));
  // and a third run of the same instance after a parameter round trip
  a->SetMinimumAngle(31);
  a->Update();
  a->SetMinimumAngle(30);
  a->Update();
  CHECK(samePolyData(a->GetOutput(), b->GetOutput()));
  return 0;
}

int badinput(const std::string&)
{
  // non-manifold edge: three triangles on one edge
  {
    vtkNew<vtkPolyData> pd;
    vtkNew<vtkPoints> pts;
    pts->InsertNextPoint(0, 0, 0);
    pts->InsertNextPoint(1, 0, 0);
    pts->InsertNextPoint(0, 1, 0);
    pts->InsertNextPoint(0, -1, 0);
    pts->InsertNextPoint(0, 0, 1);
    vtkNew<vtkCellArray> polys;
    const vtkIdType t[3][3] = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } };
    for (auto& c : t)
      polys->InsertNextCell(3, c);
    pd->SetPoints(pts);
    pd->SetPolys(polys);
    // refused on request
    Log log;
    auto f = vtkSmartPointer<vtkErrorBoundedRemesh>::New();
    log.watch(f);
    f->RefuseNonManifoldInputOn();
    f->SetInputData(pd);
    f->Update();
    CHECK(log.mentions(log.Errors, "non-manifold edge"));
    CHECK(log.mentions(log.Errors, "points 0 and 1"));
    CHECK(f->GetOutput()->GetNumberOfCells() == 0);
    // remeshed by default: the edge stays, with its three faces (TestNonManifold has larger cases)
    Log log2;
    auto g = runLogged(pd, log2);
    CHECK(log2.Errors.empty());
    CHECK(log2.mentions(log2.Warnings, "1 edge(s) with more than two faces"));
    CHECK(topologyOf(g->GetOutput()).NonManifoldEdges == 1);
    CHECK(field(g->GetOutput(), "NonManifoldEdges") == 1);
  }
  // NaN coordinates
  {
    auto pd = sphere(12);
    pd->GetPoints()->SetPoint(5, std::nan(""), 0, 0);
    Log log;
    auto f = runLogged(pd, log);
    CHECK(log.mentions(log.Errors, "NaN or infinite"));
    CHECK(log.mentions(log.Errors, "point 5"));
    CHECK(f->GetOutput()->GetNumberOfCells() == 0);
  }
  // empty input: empty output, no error
  {
    vtkNew<vtkPolyData> pd;
    Log log;
    auto f = runLogged(pd, log);
    CHECK(log.Errors.empty());
    CHECK(f->GetOutput()->GetNumberOfCells() == 0);
  }
  // quads are triangulated
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetResolution(5, 3);
    plane->Update();
    vtkNew<vtkErrorBoundedRemesh> f;
    Log log;
    log.watch(f);
    f->SetInputConnection(plane->GetOutputPort());
    f->Update();
    CHECK(log.Errors.empty());
    vtkPolyData* out = f->GetOutput();
    CHECK(out->GetNumberOfPolys() > 0);
    CHECK(out->GetPolys()->IsHomogeneous() == 3);
    CHECK(topologyOf(out).BoundaryLoops == 1);
  }
  // triangle strips are decomposed
  {
    vtkNew<vtkSphereSource> s;
    s->SetThetaResolution(16);
    s->SetPhiResolution(10);
    vtkNew<vtkStripper> strip;
    strip->SetInputConnection(s->GetOutputPort());
    strip->Update();
    CHECK(strip->GetOutput()->GetNumberOfStrips() > 0);
    vtkNew<vtkErrorBoundedRemesh> f;
    Log log;
    log.watch(f);
    f->SetInputConnection(strip->GetOutputPort());
    f->Update();
    CHECK(log.Errors.empty());
    CHECK(f->GetOutput()->GetNumberOfPolys() > 0);
    CHECK(topologyOf(f->GetOutput()).Euler == 2);
    CHECK(f->GetReachedMinimumAngle());
  }
  // vertices and lines are dropped with a warning; a triangle repeating a point too
  {
    auto pd = sphere(10);
    vtkNew<vtkCellArray> verts, lines;
    const vtkIdType v[1] = { 0 };
    const vtkIdType l[2] = { 0, 1 };
    verts->InsertNextCell(1, v);
    lines->InsertNextCell(2, l);
    pd->SetVerts(verts);
    pd->SetLines(lines);
    const vtkIdType deg[3] = { 3, 3, 4 };
    pd->GetPolys()->InsertNextCell(3, deg);
    pd->GetPolys()->Modified();
    pd->BuildCells();
    Log log;
    auto f = runLogged(pd, log);
    CHECK(log.Errors.empty());
    CHECK(log.mentions(log.Warnings, "vertex cell"));
    CHECK(log.mentions(log.Warnings, "repeat a point"));
    CHECK(f->GetOutput()->GetNumberOfPolys() > 0);
    CHECK(f->GetOutput()->GetNumberOfVerts() == 0 && f->GetOutput()->GetNumberOfLines() == 0);
  }
  // absolute error mode, clamped parameters, non-positive bound
  {
    auto pd = sphere(14);
    vtkNew<vtkErrorBoundedRemesh> f;
    Log log;
    log.watch(f);
    f->SetInputData(pd);
    f->SetHausdorffDistanceModeToAbsolute();
    f->SetMaximumHausdorffDistance(0.004);
    f->Update();
    CHECK(log.Errors.empty());
    CHECK(std::abs(field(f->GetOutput(), "HausdorffDistanceBound") - 0.004) < 1e-15);
    CHECK(f->GetAchievedMaximumError() <= 0.004);
    f->SetMinimumAngle(80);
    CHECK(f->GetMinimumAngle() == 59.0);
    f->SetMinimumAngle(30);
    f->SetMaximumHausdorffDistance(0.0);
    f->Update();
    CHECK(log.mentions(log.Errors, "must be positive"));
  }
  // abort from a progress observer: returns promptly with a valid (possibly partial) mesh
  {
    auto pd = sphere(40);
    vtkNew<vtkErrorBoundedRemesh> f;
    f->SetInputData(pd);
    vtkNew<vtkCallbackCommand> cb;
    cb->SetCallback([](vtkObject* caller, unsigned long, void*, void*) {
      vtkAlgorithm::SafeDownCast(caller)->SetAbortExecute(1);
    });
    f->AddObserver(vtkCommand::ProgressEvent, cb);
    f->Update();
    vtkPolyData* out = f->GetOutput();
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
    CHECK(out->GetNumberOfCells() == 0); // VTK's executive empties an aborted filter's output
#else
    CHECK(topologyOf(out).NonManifoldEdges == 0);
    if (out->GetNumberOfPolys() > 0)
      CHECK(topologyOf(out).Euler == 2);
#endif
  }
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: %s guarantees FILE [THETA] | deterministic FILE | badinput DIR\n", argv[0]);
    return 2;
  }
  const std::string mode = argv[1], arg = argv[2];
  testing_ebr::AddTest t(mode.c_str(), [&]() {
    if (mode == "guarantees")
      guarantees(arg, argc > 3 ? std::atof(argv[3]) : 30.0);
    else if (mode == "deterministic")
      deterministic(arg);
    else if (mode == "badinput")
      badinput(arg);
    else
      CHECK_MSG(false, "unknown mode " + mode);
  });
  char* noFilter[] = { argv[0] };
  return testing_ebr::runAll(1, noFilter);
}
