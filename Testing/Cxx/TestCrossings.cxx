// SPDX-License-Identifier: BSD-3-Clause
// No new crossings on inputs that cross themselves: CAD parts made of overlapping primitives and a
// VTK boolean union, tessellated coarsely (Testing/Data/cad_*.stl, written by
// Benchmarks/cad_cases.py, seeds 4, 10 and 3), remeshed at 30 and 35 degrees; and crumpled sheets
// (crumpledSheet(): a gently bent grid whose middle is shaken by a few times its spacing, folding
// through itself hundreds of times, as the dragon's scan does in one spot). Checked here with the
// fuzz target's own predicates (Testing/Fuzz/FuzzChecks.h, which share nothing with the core): the
// output has at most as many properly crossing face pairs as the welded input has touching pairs,
// and its distance to the input, sampled both ways, is within the bound; the topology is kept.
//
//   TestCrossings DATA_DIR
#include "TestFilterHelpers.h"
#include "TestHarness.h"

#include "FuzzChecks.h"

#include "vtkSTLReader.h"

#include "vtkCellArray.h"
#include "vtkMath.h"
#include "vtkPoints.h"

#include <cmath>
#include <map>
#include <random>

namespace
{
using namespace ebrtest;

// Points welded by coordinates, triangles (the filter's view of a soup), as the fuzz checks take them.
void soupOf(vtkPolyData* pd, std::vector<fuzz::Vec3>& P, fuzz::Tris& T)
{
  std::map<std::array<double, 3>, int> id;
  std::vector<int> idOf(pd->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    std::array<double, 3> x;
    pd->GetPoint(i, x.data());
    auto it = id.emplace(x, static_cast<int>(P.size()));
    if (it.second)
      P.emplace_back(x[0], x[1], x[2]);
    idOf[i] = it.first->second;
  }
  vtkNew<vtkIdList> ids;
  auto polys = pd->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    const std::array<int, 3> t = { idOf[ids->GetId(0)], idOf[ids->GetId(1)], idOf[ids->GetId(2)] };
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
      T.push_back(t);
  }
}

// Remeshes `input` at theta (and at `absoluteBound`, where not 0) and checks the output.
int checkSurface(vtkPolyData* input, const std::string& path, double theta, double absoluteBound = 0)
{
  CHECK_MSG(input->GetNumberOfPolys() > 0, path);
  auto f = vtkSmartPointer<vtkErrorBoundedRemesh>::New();
  Log log;
  log.watch(f);
  f->SetMinimumAngle(theta);
  if (absoluteBound > 0)
  {
    f->SetHausdorffDistanceMode(vtkErrorBoundedRemesh::ABSOLUTE_DISTANCE);
    f->SetMaximumHausdorffDistance(absoluteBound);
  }
  f->SetInputData(input);
  f->Update();
  CHECK_MSG(log.Errors.empty(), path + ": " + (log.Errors.empty() ? "" : log.Errors[0]));
  vtkPolyData* out = f->GetOutput();
  CHECK_MSG(out->GetNumberOfPolys() > 0, path);

  std::vector<fuzz::Vec3> inP, outP;
  fuzz::Tris inT, outT;
  soupOf(input, inP, inT);
  soupOf(out, outP, outT);
  const double diag = diagonalOf(input);
  const int touching = fuzz::touchingPairs(inP, inT, 1e-6 * diag, false);
  const int crossing = fuzz::crossingPairs(outP, outT);
  std::printf("%s at %g: %d touching pairs in, %d crossing pairs out (%d in), min angle %.2f\n", path.c_str(),
    theta, touching, crossing, fuzz::crossingPairs(inP, inT), f->GetAchievedMinimumAngle());
  CHECK_MSG(touching > 0, path + ": the case does not cross itself");
  CHECK_MSG(crossing <= touching,
    path + ": " + std::to_string(crossing) + " crossing pairs out of " + std::to_string(touching) + " touching in");

  const double delta = boundOf(f, input);
  const double d1 = sampledDistance(out, input, 6), d2 = sampledDistance(input, out, 6);
  CHECK_MSG(d1 <= delta * (1 + 1e-9) && d2 <= delta * (1 + 1e-9),
    path + ": sampled distance " + std::to_string(d1 / delta) + " / " + std::to_string(d2 / delta));
  const fuzz::Topology ti = fuzz::analyze(inT), to = fuzz::analyze(outT);
  CHECK_MSG(ti.euler() == to.euler() && ti.components == to.components && ti.boundaryLoops == to.boundaryLoops,
    path + ": topology changed");
  // (no fold-over test: where parts overlap, the input face nearest to an output face may be one of
  // the other part, and these soups' orientations are made consistent by the filter first)
  return 0;
}

int checkFile(const std::string& path, double theta)
{
  vtkNew<vtkSTLReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  return checkSurface(r->GetOutput(), path, theta);
}

// An n x n grid on the unit square, bent by 0.05 sin(3x) cos(2y), whose points within 0.25 of the
// centre are moved by normal deviates of `amplitude` times the spacing (0.6 of it across the sheet,
// all of it off it): a crumpled patch that folds through itself, in one open sheet.
vtkSmartPointer<vtkPolyData> crumpledSheet(unsigned seed, int n, double amplitude)
{
  std::mt19937 rng(seed);
  auto normal = [&] { // (Box-Muller on the generator's own numbers: the same on every library)
    const double u = (rng() + 0.5) / 4294967296.0, v = (rng() + 0.5) / 4294967296.0;
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * vtkMath::Pi() * v);
  };
  const double h = 1.0 / (n - 1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      double p[3] = { i * h, j * h, 0 };
      if (std::hypot(p[0] - 0.5, p[1] - 0.5) < 0.25)
      {
        const double dx = normal(), dy = normal(), dz = normal();
        p[0] += 0.6 * amplitude * h * dx;
        p[1] += 0.6 * amplitude * h * dy;
        p[2] += amplitude * h * dz;
      }
      p[2] += 0.05 * std::sin(3 * p[0]) * std::cos(2 * p[1]);
      points->InsertNextPoint(p);
    }
  vtkNew<vtkCellArray> tris;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i)
    {
      const vtkIdType a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      const vtkIdType t1[3] = { a, b, (i + j) % 2 ? d : c }, t2[3] = { (i + j) % 2 ? a : b, d, c };
      tris->InsertNextCell(3, t1);
      tris->InsertNextCell(3, t2);
    }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(tris);
  return pd;
}

std::string DataDir;
} // namespace

TEST_CASE(OverlappingPartsGainNoCrossing)
{
  for (double theta : { 30.0, 35.0 })
  {
    checkFile(DataDir + "/cad_overlapping_parts.stl", theta);
    checkFile(DataDir + "/cad_overlapping_parts2.stl", theta);
  }
}

TEST_CASE(BooleanUnionGainsNoCrossing)
{
  checkFile(DataDir + "/cad_boolean_union.stl", 30);
}

TEST_CASE(CrumpledSheetsGainNoCrossing)
{
  // (21 x 21 points; the bound is 0.6 of the spacing; the shaking 1.5 and 4 spacings: hundreds to
  // a thousand crossing pairs in)
  const int n = 21;
  for (unsigned seed : { 1u, 2u })
    for (double amplitude : { 1.5, 4.0 })
    {
      auto sheet = crumpledSheet(seed, n, amplitude);
      char label[64];
      std::snprintf(label, sizeof(label), "crumpled sheet %u, shaken by %g spacings", seed, amplitude);
      checkSurface(sheet, label, 30, 0.6 / (n - 1));
    }
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: TestCrossings DATA_DIR [FILTER]\n");
    return 2;
  }
  DataDir = argv[1];
  return testing_ebr::runAll(argc - 1, argv + 1);
}
