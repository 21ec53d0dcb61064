// SPDX-License-Identifier: BSD-3-Clause
// Robustness tests of vtkErrorBoundedRemesh (issue 4: bad input, data preservation, faults). Each
// case builds its bad input here (or reads a mesh of Testing/Data), runs the filter with a message
// log, checks the policy of docs/ROBUSTNESS.md, and checks independently of the filter that what it
// returned is a valid mesh: triangles with finite points, no non-manifold edge (vtkFeatureEdges) or
// vertex (link of every vertex), the two-sided distance by dense sampling against locators built
// here, angles by vtkMeshQuality. Every run also checks that the input came back bit for bit.
//
//   TestRobustness [FILTER]   runs the cases whose name contains FILTER (BadInput, Equivariance,
//                             Arrays, Faults), all without one.
#include "TestFilterHelpers.h"
#include "TestHarness.h"

#include "vtkErrorBoundedRemesh.h"

#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkMeshQuality.h"
#include "vtkPlatonicSolidSource.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkTriangleFilter.h"
#include "vtkVersionMacros.h"

#include <atomic>
#include <chrono>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <thread>

#ifndef EBR_TEST_DATA_DIR
#error "EBR_TEST_DATA_DIR must name Testing/Data"
#endif

namespace
{
using namespace ebrtest;
using Clock = std::chrono::steady_clock;

const std::string DataDir = EBR_TEST_DATA_DIR;

double seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// ---- building inputs ---------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> makePolyData(
  const std::vector<std::array<double, 3>>& points, const std::vector<std::vector<vtkIdType>>& polys)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  for (const auto& x : points)
    p->InsertNextPoint(x.data());
  vtkNew<vtkCellArray> cells;
  for (const auto& c : polys)
    cells->InsertNextCell(static_cast<vtkIdType>(c.size()), c.data());
  pd->SetPoints(p);
  pd->SetPolys(cells);
  return pd;
}

// Adds the cell data array "InputCell": each cell's own id (checkCellIds reads it back).
void addCellIds(vtkPolyData* pd)
{
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("InputCell");
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
    ids->InsertNextValue(c);
  pd->GetCellData()->AddArray(ids);
}

std::vector<std::array<double, 3>> pointsOf(vtkPolyData* pd)
{
  std::vector<std::array<double, 3>> p(static_cast<size_t>(pd->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    pd->GetPoint(i, p[i].data());
  return p;
}

std::vector<std::vector<vtkIdType>> polysOf(vtkPolyData* pd)
{
  std::vector<std::vector<vtkIdType>> c;
  auto it = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    c.emplace_back(ids, ids + n);
  }
  return c;
}

// A sphere without its point data (vtkSphereSource adds normals).
vtkSmartPointer<vtkPolyData> bareSphere(int res)
{
  auto s = sphere(res);
  return makePolyData(pointsOf(s), polysOf(s));
}

vtkSmartPointer<vtkPolyData> bareMesh(const std::string& name)
{
  auto m = readMesh(DataDir + "/" + name);
  return makePolyData(pointsOf(m), polysOf(m));
}

// Every triangle with its own copies of its points, as an STL file read without merging.
vtkSmartPointer<vtkPolyData> soupOf(vtkPolyData* pd)
{
  const auto p = pointsOf(pd);
  std::vector<std::array<double, 3>> q;
  std::vector<std::vector<vtkIdType>> c;
  for (const auto& t : polysOf(pd))
  {
    c.emplace_back();
    for (vtkIdType v : t)
    {
      c.back().push_back(static_cast<vtkIdType>(q.size()));
      q.push_back(p[v]);
    }
  }
  return makePolyData(q, c);
}

// A torus of n x m quads (n a multiple of 8, m even), where in every eighth ring two neighbouring
// quads are one hexagon; a cell array InputCell holds each cell's id.
vtkSmartPointer<vtkPolyData> quadTorus(int n, int m)
{
  std::vector<std::array<double, 3>> p;
  std::vector<std::vector<vtkIdType>> c;
  const double R = 1.0, r = 0.4, pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
    {
      const double u = 2 * pi * i / n, v = 2 * pi * j / m;
      p.push_back({ (R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
        r * std::sin(v) });
    }
  auto id = [n, m](int i, int j) { return static_cast<vtkIdType>((i % n) * m + (j % m)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
      if (i % 8 == 0 && j % 2 == 0)
      {
        // two quads side by side as one hexagon (i, j) .. (i + 1, j + 2)
        c.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i + 1, j + 2), id(i, j + 2),
          id(i, j + 1) });
      }
      else if (i % 8 != 0)
        c.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
  auto pd = makePolyData(p, c);
  addCellIds(pd);
  return pd;
}

vtkSmartPointer<vtkPolyData> transformed(vtkPolyData* pd, double scale, const double shift[3])
{
  auto p = pointsOf(pd);
  for (auto& x : p)
    for (int k = 0; k < 3; ++k)
      x[k] = scale * x[k] + shift[k];
  return makePolyData(p, polysOf(pd));
}

// The surface of pd as triangles only (polygons and strips triangulated by VTK, vertices and lines
// left out): the reference for distances.
vtkSmartPointer<vtkPolyData> surfaceOf(vtkPolyData* pd)
{
  vtkNew<vtkTriangleFilter> t;
  t->SetInputData(pd);
  t->PassVertsOff();
  t->PassLinesOff();
  t->Update();
  auto s = vtkSmartPointer<vtkPolyData>::New();
  s->ShallowCopy(t->GetOutput());
  return s;
}

// ---- bitwise comparison --------------------------------------------------------------------------
bool sameArray(vtkAbstractArray* a, vtkAbstractArray* b)
{
  if (!a || !b)
    return a == b;
  if (std::string(a->GetClassName()) != b->GetClassName() ||
    std::string(a->GetName() ? a->GetName() : "") != (b->GetName() ? b->GetName() : "") ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents() ||
    a->GetNumberOfTuples() != b->GetNumberOfTuples())
    return false;
  const vtkIdType n = a->GetNumberOfValues();
  if (vtkDataArray::SafeDownCast(a))
    return n == 0 || std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
                       static_cast<size_t>(n) * static_cast<size_t>(a->GetDataTypeSize())) == 0;
  for (vtkIdType i = 0; i < n; ++i)
    if (a->GetVariantValue(i).ToString() != b->GetVariantValue(i).ToString())
      return false;
  return true;
}

bool sameFields(vtkFieldData* a, vtkFieldData* b)
{
  if (a->GetNumberOfArrays() != b->GetNumberOfArrays())
    return false;
  for (int i = 0; i < a->GetNumberOfArrays(); ++i)
    if (!sameArray(a->GetAbstractArray(i), b->GetAbstractArray(i)))
      return false;
  return true;
}

bool sameAttributes(vtkDataSetAttributes* a, vtkDataSetAttributes* b)
{
  if (!sameFields(a, b))
    return false;
  for (int r = 0; r < vtkDataSetAttributes::NUM_ATTRIBUTES; ++r)
  {
    auto x = a->GetAbstractAttribute(r), y = b->GetAbstractAttribute(r);
    if ((x == nullptr) != (y == nullptr) || (x && std::string(x->GetName() ? x->GetName() : "") !=
                                                  (y->GetName() ? y->GetName() : "")))
      return false;
  }
  return true;
}

bool sameCells(vtkCellArray* a, vtkCellArray* b)
{
  if (!a || !b)
    return (!a || a->GetNumberOfCells() == 0) && (!b || b->GetNumberOfCells() == 0);
  return sameArray(a->GetOffsetsArray(), b->GetOffsetsArray()) &&
    sameArray(a->GetConnectivityArray(), b->GetConnectivityArray());
}

// Points, the four cell arrays, point, cell and field data: equal bit for bit.
bool sameContent(vtkPolyData* a, vtkPolyData* b)
{
  const bool points = (!a->GetPoints() && !b->GetPoints()) ||
    (a->GetPoints() && b->GetPoints() && sameArray(a->GetPoints()->GetData(), b->GetPoints()->GetData()));
  return points && sameCells(a->GetVerts(), b->GetVerts()) && sameCells(a->GetLines(), b->GetLines()) &&
    sameCells(a->GetPolys(), b->GetPolys()) && sameCells(a->GetStrips(), b->GetStrips()) &&
    sameAttributes(a->GetPointData(), b->GetPointData()) &&
    sameAttributes(a->GetCellData(), b->GetCellData()) && sameFields(a->GetFieldData(), b->GetFieldData());
}

// A deep copy of pd that keeps every array (vtkPolyData::DeepCopy adds them by name, which drops an
// array whose name an earlier one has) with its position and attribute roles.
vtkSmartPointer<vtkPolyData> copyOf(vtkPolyData* pd)
{
  vtkNew<vtkPolyData> structure;
  structure->CopyStructure(pd);
  auto c = vtkSmartPointer<vtkPolyData>::New();
  c->DeepCopy(structure); // points and the four cell arrays
  auto copyArrays = [](vtkFieldData* from, vtkFieldData* to) {
    for (int i = 0; i < from->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* a = from->GetAbstractArray(i);
      auto d = vtk::TakeSmartPointer(a->NewInstance());
      d->DeepCopy(a);
      d->SetName(nullptr);
      to->AddArray(d); // unnamed: appended
      d->SetName(a->GetName());
    }
  };
  copyArrays(pd->GetFieldData(), c->GetFieldData());
  for (auto attributes : { std::make_pair<vtkDataSetAttributes*, vtkDataSetAttributes*>(
                             pd->GetPointData(), c->GetPointData()),
         std::make_pair<vtkDataSetAttributes*, vtkDataSetAttributes*>(
           pd->GetCellData(), c->GetCellData()) })
  {
    copyArrays(attributes.first, attributes.second);
    for (int role = 0; role < vtkDataSetAttributes::NUM_ATTRIBUTES; ++role)
      for (int i = 0; i < attributes.first->GetNumberOfArrays(); ++i)
        if (attributes.first->GetAbstractAttribute(role) == attributes.first->GetAbstractArray(i))
        {
          attributes.second->SetActiveAttribute(i, role);
          break;
        }
  }
  return c;
}

// ---- running -----------------------------------------------------------------------------------
// Runs a filter on pd (configured by `setup`), its messages in `log`, and checks that pd came back
// unchanged: same content bit for bit, same modification time.
vtkSmartPointer<vtkErrorBoundedRemesh> run(vtkPolyData* pd, Log& log,
  const std::function<void(vtkErrorBoundedRemesh*)>& setup = nullptr)
{
  auto before = copyOf(pd);
  const vtkMTimeType mtime = pd->GetMTime();
  auto f = vtkSmartPointer<vtkErrorBoundedRemesh>::New();
  log.watch(f);
  log.watch(f->GetExecutive()); // "returned failure" reports of the pipeline, expected on errors
  if (setup)
    setup(f);
  f->SetInputData(pd);
  f->Update();
  CHECK_MSG(sameContent(pd, before), "the filter modified its input");
  CHECK(pd->GetMTime() == mtime);
  return f;
}

std::string all(const std::vector<std::string>& v)
{
  std::string s;
  for (const auto& m : v)
    s += m + "\n";
  return s;
}

// Vertices whose triangles do not form one fan (their link is not one path or cycle).
int nonManifoldVertices(vtkPolyData* pd)
{
  std::vector<std::vector<std::pair<vtkIdType, vtkIdType>>> link(
    static_cast<size_t>(pd->GetNumberOfPoints()));
  for (const auto& t : polysOf(pd))
    for (int k = 0; k < 3; ++k)
      link[t[k]].emplace_back(t[(k + 1) % 3], t[(k + 2) % 3]);
  int bad = 0;
  for (const auto& l : link)
  {
    if (l.empty())
      continue;
    std::map<vtkIdType, std::vector<vtkIdType>> adj;
    for (const auto& e : l)
    {
      adj[e.first].push_back(e.second);
      adj[e.second].push_back(e.first);
    }
    bool ok = true;
    for (const auto& a : adj)
      ok &= a.second.size() <= 2;
    std::set<vtkIdType> seen{ adj.begin()->first };
    std::vector<vtkIdType> stack{ adj.begin()->first };
    while (!stack.empty())
    {
      const vtkIdType v = stack.back();
      stack.pop_back();
      for (vtkIdType u : adj[v])
        if (seen.insert(u).second)
          stack.push_back(u);
    }
    ok &= seen.size() == adj.size();
    bad += ok ? 0 : 1;
  }
  return bad;
}

double minimumAngleOf(vtkPolyData* pd)
{
  vtkNew<vtkMeshQuality> q;
  q->SetInputData(pd);
  q->SetTriangleQualityMeasureToMinAngle();
  q->Update();
  auto a = q->GetOutput()->GetCellData()->GetArray("Quality");
  double m = 180;
  for (vtkIdType c = 0; a && c < a->GetNumberOfTuples(); ++c)
    m = std::min(m, a->GetTuple1(c));
  return m;
}

// A valid remesh of `reference` (a triangle surface) within delta (computed by the caller, e.g. by
// boundOf, not taken from the filter): all triangles, finite points, 2-manifold, two-sided sampled
// distance within the bound, the filter's bound and achieved error consistent with it, the
// MinimumAngle array honest and the target reached where the filter says so. Returns the topology
// for further checks.
Topology checkValid(
  vtkErrorBoundedRemesh* f, vtkPolyData* reference, const std::string& what, double delta)
{
  vtkPolyData* out = f->GetOutput();
  CHECK_MSG(delta > 0 && std::abs(f->GetAbsoluteErrorBound() - delta) <= 1e-12 * delta,
    what + ": the filter's bound " + std::to_string(f->GetAbsoluteErrorBound()) + " for " +
      std::to_string(delta));
  CHECK_MSG(out->GetNumberOfPolys() > 0, what);
  CHECK_MSG(out->GetPolys()->IsHomogeneous() == 3, what);
  CHECK_MSG(out->GetNumberOfVerts() + out->GetNumberOfLines() + out->GetNumberOfStrips() == 0, what);
  bool finite = true;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    finite &= std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
  }
  CHECK_MSG(finite, what + ": NaN or infinite output points");
  const Topology t = topologyOf(out);
  CHECK_MSG(t.NonManifoldEdges == 0, what);
  CHECK_MSG(nonManifoldVertices(out) == 0, what);
  const double d1 = sampledDistance(out, reference, 6), d2 = sampledDistance(reference, out, 3);
  CHECK_MSG(d1 <= delta * (1 + 1e-9) && d2 <= delta * (1 + 1e-9),
    what + ": sampled distance " + std::to_string(d1 / delta) + " / " + std::to_string(d2 / delta) +
      " of the bound");
  CHECK_MSG(f->GetAchievedMaximumError() <= delta * (1 + 1e-12), what);
  const double qmin = minimumAngleOf(out);
  CHECK_MSG(std::abs(qmin - f->GetAchievedMinimumAngle()) < 1e-6, what);
  if (f->GetReachedMinimumAngle())
    CHECK_MSG(qmin >= f->GetMinimumAngle() - 1e-6, what + ": min angle " + std::to_string(qmin));
  auto angles = out->GetCellData()->GetArray(vtkErrorBoundedRemesh::MinimumAngleArrayName());
  CHECK_MSG(angles && angles->GetNumberOfTuples() == out->GetNumberOfPolys(), what);
  return t;
}

// Points and triangles of two outputs, bit for bit.
bool sameGeometry(vtkPolyData* a, vtkPolyData* b)
{
  return a->GetNumberOfPoints() == b->GetNumberOfPoints() && a->GetPoints() && b->GetPoints() &&
    sameArray(a->GetPoints()->GetData(), b->GetPoints()->GetData()) &&
    sameCells(a->GetPolys(), b->GetPolys());
}

// The points of a and b are equal in value, id by id (whatever their precision); the first few that
// differ are printed.
bool samePoints(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    std::fprintf(stderr, "  %lld points for %lld\n", static_cast<long long>(a->GetNumberOfPoints()),
      static_cast<long long>(b->GetNumberOfPoints()));
    return false;
  }
  int differ = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
    {
      if (differ++ < 3)
        std::fprintf(stderr, "  point %lld: (%.17g, %.17g, %.17g) for (%.17g, %.17g, %.17g)\n",
          static_cast<long long>(i), p[0], p[1], p[2], q[0], q[1], q[2]);
    }
  }
  return differ == 0;
}

// Distance from x to cell c of pd (any cell type), by the cell's own EvaluatePosition.
double distanceToCell(vtkPolyData* pd, vtkIdType c, const double x[3])
{
  vtkNew<vtkGenericCell> cell;
  pd->GetCell(c, cell);
  double closest[3], pcoords[3], d2;
  int sub;
  std::vector<double> weights(static_cast<size_t>(cell->GetNumberOfPoints()) + 3);
  cell->EvaluatePosition(x, closest, sub, pcoords, d2, weights.data());
  return std::sqrt(d2);
}

// Checks that the id carried in cell array `name` is that of an input cell nearest to each output
// cell's centroid (among the input's polygons and strips).
void checkCellIds(vtkPolyData* input, vtkPolyData* out, const char* name, const std::string& what)
{
  auto ids = out->GetCellData()->GetArray(name);
  CHECK_MSG(ids && ids->GetNumberOfTuples() == out->GetNumberOfCells(), what);
  if (!ids)
    return;
  const vtkIdType first = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const double tol = 1e-9 * diagonalOf(input);
  int wrong = 0;
  auto tris = polysOf(out);
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    double g[3] = { 0, 0, 0 };
    for (vtkIdType v : tris[c])
    {
      double x[3];
      out->GetPoint(v, x);
      for (int k = 0; k < 3; ++k)
        g[k] += x[k] / 3.0;
    }
    const vtkIdType got = static_cast<vtkIdType>(ids->GetTuple1(c));
    if (got < first || got >= input->GetNumberOfCells())
    {
      ++wrong;
      continue;
    }
    double best = std::numeric_limits<double>::infinity();
    for (vtkIdType i = first; i < input->GetNumberOfCells(); ++i)
      best = std::min(best, distanceToCell(input, i, g));
    wrong += distanceToCell(input, got, g) <= best + tol ? 0 : 1;
  }
  CHECK_MSG(wrong == 0, what + ": " + std::to_string(wrong) + " cells got the id of a cell not nearest");
}

// ================================================================================================
// Bad input
TEST_CASE(BadInputTriangleSoupIsWelded)
{
  auto ref = bareSphere(12);
  auto soup = soupOf(ref);
  Log log;
  auto f = run(soup, log);
  CHECK_MSG(log.Errors.empty(), all(log.Errors));
  const Topology t = checkValid(f, ref, "welded soup", boundOf(f, ref));
  CHECK(t.Components == 1 && t.BoundaryLoops == 0 && t.Euler == 2);
  CHECK(field(f->GetOutput(), "WeldedPoints") == soup->GetNumberOfPoints() - ref->GetNumberOfPoints());
  CHECK(f->GetReachedMinimumAngle());
  // without welding every triangle is a surface of its own: it stays one
  Log log2;
  auto g = run(soup, log2, [](vtkErrorBoundedRemesh* r) { r->WeldDuplicatePointsOff(); });
  CHECK(log2.Errors.empty());
  CHECK(topologyOf(g->GetOutput()).Components == ref->GetNumberOfPolys());
  CHECK(field(g->GetOutput(), "WeldedPoints") == 0);
}

TEST_CASE(BadInputDuplicateTrianglesAreDropped)
{
  auto ref = bareSphere(12);
  auto polys = polysOf(ref);
  polys.push_back(polys[5]);                                     // the same triangle again
  polys.push_back({ polys[7][0], polys[7][2], polys[7][1] });     // and one the other way round
  polys.push_back({ polys[9][1], polys[9][2], polys[9][0] });     // and one rotated
  auto pd = makePolyData(pointsOf(ref), polys);
  Log log;
  auto f = run(pd, log);
  CHECK_MSG(log.Errors.empty(), all(log.Errors));
  CHECK(log.mentions(log.Warnings, "Dropped 3 duplicate triangle"));
  const Topology t = checkValid(f, ref, "duplicates", boundOf(f, ref));
  CHECK(t.Euler == 2 && t.BoundaryLoops == 0);
  // two copies of one triangle (a closed "pillow" without volume) are one triangle
  Log log2;
  auto g = run(makePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, 0.9, 0 } }, { { 0, 1, 2 }, { 0, 2, 1 } }), log2);
  CHECK(log2.Errors.empty() && g->GetOutput()->GetNumberOfPolys() == 1);
}

TEST_CASE(BadInputNonManifoldVertex)
{
  // two tetrahedra sharing point 0 (the non-manifold edge is tested by TestErrorBoundedRemesh,
  // larger cases by TestNonManifold)
  const std::vector<std::array<double, 3>> p = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { -1, 0, 0 }, { 0, -1, 0 }, { 0, 0, -1 } };
  const std::vector<std::vector<vtkIdType>> t = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 },
    { 0, 4, 5 }, { 0, 6, 4 }, { 0, 5, 6 }, { 4, 6, 5 } };
  const auto refuse = [](vtkErrorBoundedRemesh* r) { r->RefuseNonManifoldInputOn(); };
  // remeshed by default: the pinch stays where it was
  {
    Log log0;
    auto f0 = run(makePolyData(p, t), log0);
    CHECK_MSG(log0.Errors.empty(), all(log0.Errors));
    CHECK(log0.mentions(log0.Warnings, "1 pinched point"));
    vtkPolyData* out = f0->GetOutput();
    CHECK(nonManifoldVertices(out) == 1 && topologyOf(out).NonManifoldEdges == 0);
    bool origin = false;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double x[3];
      out->GetPoint(i, x);
      origin = origin || (x[0] == 0 && x[1] == 0 && x[2] == 0);
    }
    CHECK(origin);
    CHECK(field(out, "NonManifoldPoints") == 1);
  }
  Log log;
  auto f = run(makePolyData(p, t), log, refuse);
  CHECK(log.mentions(log.Errors, "1 non-manifold vertex"));
  CHECK(log.mentions(log.Errors, "point 0"));
  CHECK(f->GetOutput()->GetNumberOfCells() == 0);
  // the same, but the second tetrahedron has its own copy of the shared point: welding makes the
  // pinch, and the message says how to keep the points apart
  auto q = p;
  q.push_back(p[0]);
  auto u = t;
  for (size_t i = 4; i < u.size(); ++i)
    for (auto& v : u[i])
      v = v == 0 ? 7 : v;
  Log log2;
  run(makePolyData(q, u), log2, refuse);
  CHECK(log2.mentions(log2.Errors, "non-manifold vertex"));
  CHECK(log2.mentions(log2.Errors, "WeldDuplicatePoints off"));
  Log log3;
  auto g = run(makePolyData(q, u), log3, [](vtkErrorBoundedRemesh* r) {
    r->WeldDuplicatePointsOff();
    r->RefuseNonManifoldInputOn();
  });
  CHECK_MSG(log3.Errors.empty(), all(log3.Errors));
  CHECK(topologyOf(g->GetOutput()).Components == 2);
}

TEST_CASE(BadInputDegenerateTriangles)
{
  auto ref = bareSphere(12);
  auto p = pointsOf(ref);
  // (a) a zero-area triangle with three distinct, collinear points: edge (a, b) of a face is split
  // at its midpoint m on one side only, and the sliver (b, m, a) closes the gap
  {
    auto q = p;
    auto t = polysOf(ref);
    const vtkIdType a = t[40][0], b = t[40][1], c = t[40][2];
    const vtkIdType m = static_cast<vtkIdType>(q.size());
    q.push_back({ 0.5 * (q[a][0] + q[b][0]), 0.5 * (q[a][1] + q[b][1]), 0.5 * (q[a][2] + q[b][2]) });
    t[40] = { a, m, c };
    t.push_back({ m, b, c });
    t.push_back({ b, m, a });
    Log log;
    auto f = run(makePolyData(q, t), log);
    CHECK_MSG(log.Errors.empty(), all(log.Errors));
    const Topology tp = checkValid(f, ref, "collinear sliver", boundOf(f, ref));
    CHECK(tp.Euler == 2 && tp.BoundaryLoops == 0);
    CHECK(f->GetReachedMinimumAngle());
  }
  // (b) zero-length edges: a copy of point a, kept apart (welding off), used by two triangles
  {
    auto q = p;
    auto t = polysOf(ref);
    const vtkIdType a = t[40][0], b = t[40][1], c = t[40][2];
    const vtkIdType m = static_cast<vtkIdType>(q.size());
    q.push_back(q[a]);
    t[40] = { m, b, c };
    t.push_back({ a, m, c });
    t.push_back({ a, b, m });
    auto pd = makePolyData(q, t);
    Log log;
    auto f = run(pd, log, [](vtkErrorBoundedRemesh* r) { r->WeldDuplicatePointsOff(); });
    CHECK_MSG(log.Errors.empty(), all(log.Errors));
    const Topology tp = checkValid(f, ref, "coincident points", boundOf(f, ref));
    CHECK(tp.Euler == 2);
    // with welding, the two extra triangles repeat a point and are dropped: the sphere is left
    Log log2;
    auto g = run(pd, log2);
    CHECK(log2.Errors.empty());
    CHECK(log2.mentions(log2.Warnings, "Dropped 2 triangle(s) that repeat a point"));
    checkValid(g, ref, "coincident points, welded", boundOf(g, ref));
  }
  // (c) a triangle whose three points coincide: dropped when welded (empty output), an error if not
  {
    auto pd = makePolyData({ { 1, 2, 3 }, { 1, 2, 3 }, { 1, 2, 3 } }, { { 0, 1, 2 } });
    Log log;
    auto f = run(pd, log);
    CHECK(log.Errors.empty());
    CHECK(log.mentions(log.Warnings, "repeat a point"));
    CHECK(f->GetOutput()->GetNumberOfCells() == 0);
    Log log2;
    run(pd, log2, [](vtkErrorBoundedRemesh* r) { r->WeldDuplicatePointsOff(); });
    CHECK(log2.mentions(log2.Errors, "coincide"));
  }
}

TEST_CASE(BadInputInconsistentOrientation)
{
  // every third face reversed, face 0 among them: the majority's orientation (outward) wins
  auto ref = bareSphere(12);
  auto t = polysOf(ref);
  for (size_t i = 0; i < t.size(); i += 3)
    std::swap(t[i][1], t[i][2]);
  Log log;
  auto f = run(makePolyData(pointsOf(ref), t), log);
  CHECK_MSG(log.Errors.empty(), all(log.Errors));
  CHECK(log.mentions(log.Warnings, "re-oriented"));
  checkValid(f, ref, "inconsistent orientation", boundOf(f, ref));
  CHECK_MSG(foldedFaces(f->GetOutput(), ref) == 0, "output faces point inwards");
}

TEST_CASE(BadInputIsolatedVerticesAreIgnored)
{
  auto ref = bareSphere(12);
  auto p = pointsOf(ref);
  p.insert(p.begin(), { 1e6, -1e6, 1e6 }); // far away: would change a relative bound
  p.push_back({ std::nan(""), 0, 0 });
  auto t = polysOf(ref);
  for (auto& c : t)
    for (auto& v : c)
      ++v;
  Log log;
  auto f = run(makePolyData(p, t), log);
  Log logRef;
  auto g = run(ref, logRef);
  CHECK_MSG(log.Errors.empty() && log.Warnings.empty(), all(log.Errors) + all(log.Warnings));
  CHECK(f->GetAbsoluteErrorBound() == g->GetAbsoluteErrorBound());
  CHECK(std::abs(f->GetAbsoluteErrorBound() - boundOf(f, ref)) <= 1e-12 * boundOf(f, ref));
  CHECK_MSG(sameGeometry(f->GetOutput(), g->GetOutput()), "isolated points changed the result");
}

TEST_CASE(BadInputMixedCells)
{
  // a unit cube: bottom a quad, top two triangles, front a triangle strip, right a quad, back and
  // left pentagons sharing point 8 on their common edge; plus a vertex cell and a line cell
  const std::vector<std::array<double, 3>> p = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 },
    { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 }, { 0, 1, 0.5 } };
  auto pd = makePolyData(p,
    { { 0, 3, 2, 1 }, { 4, 5, 6 }, { 4, 6, 7 }, { 1, 2, 6, 5 }, { 2, 3, 8, 7, 6 }, { 0, 4, 7, 8, 3 } });
  vtkNew<vtkCellArray> verts, lines, strips;
  const vtkIdType v[1] = { 0 }, l[2] = { 0, 6 }, s[4] = { 0, 1, 4, 5 };
  verts->InsertNextCell(1, v);
  lines->InsertNextCell(2, l);
  strips->InsertNextCell(4, s);
  pd->SetVerts(verts);
  pd->SetLines(lines);
  pd->SetStrips(strips);
  addCellIds(pd);
  Log log;
  auto f = run(pd, log);
  CHECK_MSG(log.Errors.empty(), all(log.Errors));
  CHECK(log.mentions(log.Warnings, "1 vertex cell(s) and 1 line cell(s)"));
  auto surface = surfaceOf(pd);
  const Topology t = checkValid(f, surface, "mixed cells", boundOf(f, surface));
  CHECK(t.Euler == 2 && t.BoundaryLoops == 0 && t.Components == 1);
  checkCellIds(pd, f->GetOutput(), "InputCell", "mixed cells");
}

TEST_CASE(BadInputCorruptCellArrayIsAnError)
{
  // offsets that do not describe the connectivity (VTK's legacy reader returns such arrays for a
  // binary version 5.1 file that lies, found by the file-level fuzzer): an error, no read outside
  for (int variant = 0; variant < 3; ++variant)
  {
    auto pd = makePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } }, {});
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    const vtkIdType conn[] = { 0, 1, 2, 1, 3, 2 };
    for (vtkIdType c : conn)
      connectivity->InsertNextValue(c);
    const vtkIdType good[] = { 0, 3, 6 };
    for (vtkIdType o : good)
      offsets->InsertNextValue(o);
    if (variant == 0)
      offsets->SetValue(2, 600000); // beyond the connectivity
    else if (variant == 1)
      offsets->SetValue(1, 7); // decreasing
    else
      offsets->SetValue(0, 2); // not from 0
    vtkNew<vtkCellArray> polys;
    polys->SetData(offsets, connectivity);
    pd->SetPolys(polys);
    Log log;
    auto f = run(pd, log);
    CHECK_MSG(log.mentions(log.Errors, "polygon cells are corrupt"), all(log.Errors));
    CHECK(f->GetOutput()->GetNumberOfCells() == 0);
  }
}

TEST_CASE(BadInputShortCellsAreDropped)
{
  // polygons and strips with fewer than three points are dropped with one warning, like vertex and
  // line cells: their ids are not read, so a bad id there is no error
  auto ref = bareSphere(12);
  const vtkIdType nt = ref->GetNumberOfPolys(), bad = 10 * ref->GetNumberOfPoints();
  auto polys = polysOf(ref);
  polys.insert(polys.begin(), { 0, bad }); // cell 0: two points, one of them not there
  polys.push_back({});                      // an empty polygon, cell nt + 1
  auto pd = makePolyData(pointsOf(ref), polys);
  vtkNew<vtkCellArray> strips;
  const vtkIdType s[2] = { 1, bad };
  strips->InsertNextCell(2, s); // cell nt + 2
  pd->SetStrips(strips);
  addCellIds(pd);
  Log log;
  auto f = run(pd, log);
  CHECK_MSG(log.Errors.empty(), all(log.Errors));
  CHECK_MSG(log.mentions(log.Warnings,
              "Dropped 2 polygon cell(s) and 1 triangle strip cell(s) with fewer than three points"),
    all(log.Warnings));
  const Topology t = checkValid(f, ref, "short cells", boundOf(f, ref));
  CHECK(t.Euler == 2 && t.Components == 1);
  // the sphere's triangles are cells 1 .. nt: the dropped cells keep their ids
  auto oc = f->GetOutput()->GetCellData()->GetArray("InputCell");
  CHECK(oc != nullptr);
  double lo = VTK_DOUBLE_MAX, hi = -VTK_DOUBLE_MAX;
  for (vtkIdType c = 0; oc && c < oc->GetNumberOfTuples(); ++c)
  {
    lo = std::min(lo, oc->GetTuple1(c));
    hi = std::max(hi, oc->GetTuple1(c));
  }
  CHECK_MSG(lo >= 1 && hi <= nt, std::to_string(lo) + " .. " + std::to_string(hi));
  // a bad id in a cell that is kept is still an error
  polys.front() = { 0, 1, bad };
  Log log2;
  auto g = run(makePolyData(pointsOf(ref), polys), log2);
  CHECK(log2.mentions(log2.Errors, ("do not exist, e.g. point " + std::to_string(bad)).c_str()));
  CHECK(g->GetOutput()->GetNumberOfCells() == 0);
}

TEST_CASE(BadInputNonFiniteCoordinates)
{
  // a NaN point of the surface is tested by TestErrorBoundedRemesh; here infinity, and a NaN point
  // no cell uses, which is ignored (BadInputIsolatedVerticesAreIgnored)
  auto pd = bareSphere(10);
  pd->GetPoints()->SetPoint(7, 0, std::numeric_limits<double>::infinity(), 0);
  pd->GetPoints()->SetPoint(9, 0, 0, -std::numeric_limits<double>::infinity());
  Log log;
  auto f = run(pd, log);
  CHECK(log.mentions(log.Errors, "2 point(s) of the surface have NaN or infinite coordinates"));
  CHECK(log.mentions(log.Errors, "point 7"));
  CHECK(f->GetOutput()->GetNumberOfCells() == 0);
}

TEST_CASE(BadInputParametersOutOfRange)
{
  auto pd = bareSphere(10);
  vtkNew<vtkErrorBoundedRemesh> r;
  r->SetMinimumAngle(-5);
  CHECK(r->GetMinimumAngle() == 0);
  r->SetMinimumAngle(75);
  CHECK(r->GetMinimumAngle() == 59);
  r->SetMaximumHausdorffDistance(-1);
  CHECK(r->GetMaximumHausdorffDistance() == 0);
  const double nan = std::nan("");
  struct Bad
  {
    std::function<void(vtkErrorBoundedRemesh*)> Set;
    const char* Says;
  };
  const Bad bad[] = {
    { [&](vtkErrorBoundedRemesh* f) { f->SetMinimumAngle(nan); }, "MinimumAngle (nan)" },
    { [&](vtkErrorBoundedRemesh* f) { f->SetMaximumHausdorffDistance(nan); }, "positive and finite" },
    { [](vtkErrorBoundedRemesh* f) { f->SetMaximumHausdorffDistance(-1); }, "positive and finite" },
    { [](vtkErrorBoundedRemesh* f) { f->SetMaximumHausdorffDistance(VTK_DOUBLE_MAX); },
      "positive and finite" }, // relative to a diagonal of 1.7e10: overflows to infinity
  };
  const double none[3] = { 0, 0, 0 };
  auto big = transformed(pd, 1e10, none);
  for (const auto& b : bad)
  {
    Log log;
    auto f = run(big, log, b.Set);
    CHECK_MSG(log.mentions(log.Errors, b.Says), b.Says + std::string(": ") + all(log.Errors));
    CHECK(f->GetOutput()->GetNumberOfCells() == 0);
  }
  // a bound far larger than the surface is accepted: the coarsest valid mesh of the same topology
  for (double d : { 10.0, 1e300 })
  {
    Log log;
    auto f = run(pd, log, [d](vtkErrorBoundedRemesh* r) { r->SetMaximumHausdorffDistance(d); });
    CHECK_MSG(log.Errors.empty(), all(log.Errors));
    const Topology t = checkValid(f, pd, "huge bound", boundOf(f, pd));
    CHECK(t.Euler == 2 && t.Components == 1);
  }
  // a tiny bound: the caps end the run, which stays valid
  {
    auto small = bareSphere(6);
    Log log;
    auto f = run(small, log,
      [](vtkErrorBoundedRemesh* r) { r->SetMaximumHausdorffDistance(1e-9); });
    CHECK_MSG(log.Errors.empty(), all(log.Errors));
    checkValid(f, small, "tiny bound", boundOf(f, small));
  }
}

TEST_CASE(BadInputSingleTriangle)
{
  {
    auto pd = makePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, std::sqrt(0.75), 0 } }, { { 0, 1, 2 } });
    Log log;
    auto f = run(pd, log);
    CHECK(log.Errors.empty() && log.Warnings.empty());
    CHECK(sameGeometry(f->GetOutput(), pd));
  }
  {
    // a needle: its 5.7-degree corners are corners of the surface and cannot be removed within the
    // bound; the filter says so and returns a valid mesh
    auto pd = makePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, 0.05, 0 } }, { { 0, 1, 2 } });
    Log log;
    auto f = run(pd, log);
    CHECK(log.Errors.empty());
    CHECK(!f->GetReachedMinimumAngle());
    CHECK(log.mentions(log.Warnings, "keep an angle below"));
    const Topology t = checkValid(f, pd, "needle", boundOf(f, pd));
    CHECK(t.Euler == 1 && t.BoundaryLoops == 1);
  }
}

TEST_CASE(BadInputEmptyOrWithoutSurface)
{
  // (an empty vtkPolyData is tested by TestErrorBoundedRemesh)
  {
    auto pd = makePolyData({ { 0, 0, 0 }, { 1, 0, 0 } }, {}); // points, no cells
    Log log;
    auto f = run(pd, log);
    CHECK(log.Errors.empty() && f->GetOutput()->GetNumberOfPoints() == 0);
  }
  {
    auto pd = makePolyData({ { 0, 0, 0 }, { 1, 0, 0 } }, {});
    vtkNew<vtkCellArray> lines;
    const vtkIdType l[2] = { 0, 1 };
    lines->InsertNextCell(2, l);
    pd->SetLines(lines);
    Log log;
    auto f = run(pd, log);
    CHECK(log.Errors.empty() && log.mentions(log.Warnings, "line cell"));
    CHECK(f->GetOutput()->GetNumberOfCells() == 0);
  }
  {
    // a cell naming a point that does not exist: an error, not a crash
    auto pd = makePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, { { 0, 1, 2 }, { 0, 2, 5 } });
    Log log;
    auto f = run(pd, log);
    CHECK(log.mentions(log.Errors, "do not exist, e.g. point 5"));
    CHECK(f->GetOutput()->GetNumberOfCells() == 0);
  }
}

TEST_CASE(BadInputPerfectMeshIsReturnedUnchanged)
{
  // icosahedron (all angles 60 degrees) with the default settings, simplification included
  vtkNew<vtkPlatonicSolidSource> ico;
  ico->SetSolidTypeToIcosahedron();
  ico->Update();
  auto pd = makePolyData(pointsOf(ico->GetOutput()), polysOf(ico->GetOutput()));
  vtkNew<vtkDoubleArray> val;
  val->SetName("Value");
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    val->InsertNextValue(std::sin(3.0 * i));
  pd->GetPointData()->AddArray(val);
  Log log;
  auto f = run(pd, log);
  CHECK(log.Errors.empty() && log.Warnings.empty());
  CHECK_MSG(sameGeometry(f->GetOutput(), pd), "the icosahedron changed");
  auto out = f->GetOutput()->GetPointData()->GetArray("Value");
  double worst = out ? 0 : 1;
  for (vtkIdType i = 0; out && i < pd->GetNumberOfPoints(); ++i)
    worst = std::max(worst, std::abs(out->GetTuple1(i) - val->GetValue(i)));
  CHECK_MSG(worst < 1e-12, std::to_string(worst));
  // the same icosahedron away from the origin, scaled: the adapter's recentring must give the
  // points back bit for bit. x spans [-0.74, 1.48] (across 0) and z [-8.0, -5.8] (within a
  // factor two); with the box centre subtracted and added back, 4 x coordinates came back changed.
  const double shift[3] = { 0.37, 1.1, -6.9 };
  auto moved = transformed(pd, 1.3, shift);
  Log logMoved;
  auto m = run(moved, logMoved);
  CHECK_MSG(logMoved.Errors.empty() && logMoved.Warnings.empty(),
    all(logMoved.Errors) + all(logMoved.Warnings));
  CHECK_MSG(samePoints(m->GetOutput(), moved), "the translated icosahedron changed");
  CHECK_MSG(sameGeometry(m->GetOutput(), moved), "the translated icosahedron changed");
  // an open patch of equilateral triangles
  std::vector<std::array<double, 3>> p;
  std::vector<std::vector<vtkIdType>> t;
  const int n = 6;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      p.push_back({ i + 0.5 * j, j * std::sqrt(0.75), 0.0 });
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      t.push_back({ a, b, c });
      t.push_back({ b, d, c });
    }
  auto patch = makePolyData(p, t);
  Log log2;
  auto g = run(patch, log2, [](vtkErrorBoundedRemesh* r) { r->SetMinimumAngle(59); });
  CHECK(log2.Errors.empty() && log2.Warnings.empty());
  CHECK_MSG(sameGeometry(g->GetOutput(), patch), "the equilateral patch changed");
  // the patch with x on [0.1, 1.0] (the box centre 0.55 did not give 0.1 back), y on [1.1, 1.62],
  // z = -2.9 for every point
  const double away[3] = { 0.1, 1.1, -2.9 };
  auto far = transformed(patch, 0.1, away);
  Log logFar;
  auto gf = run(far, logFar, [](vtkErrorBoundedRemesh* r) { r->SetMinimumAngle(59); });
  CHECK(logFar.Errors.empty() && logFar.Warnings.empty());
  CHECK_MSG(samePoints(gf->GetOutput(), far), "the translated patch changed");
  CHECK_MSG(sameGeometry(gf->GetOutput(), far), "the translated patch changed");
  // theta = 0, which every mesh meets (sphere_uv has needles at its poles), does not switch the
  // simplification off: it runs as asked; with it and the final relocation off, nothing changes
  auto uv = bareMesh("sphere_uv.vtp");
  Log log3;
  auto h = run(uv, log3, [](vtkErrorBoundedRemesh* r) { r->SetMinimumAngle(0); });
  CHECK(log3.Errors.empty());
  CHECK(field(h->GetOutput(), "SimplificationCollapses") > 0);
  CHECK(h->GetOutput()->GetNumberOfPoints() < uv->GetNumberOfPoints());
  checkValid(h, uv, "theta = 0", boundOf(h, uv));
  Log log4;
  auto h2 = run(uv, log4, [](vtkErrorBoundedRemesh* r) {
    r->SetMinimumAngle(0);
    r->InitialSimplificationOff();
    r->FinalRelocationOff();
  });
  CHECK(log4.Errors.empty() && log4.Warnings.empty());
  CHECK_MSG(sameGeometry(h2->GetOutput(), uv), "theta = 0 without the phases changed the mesh");
}

// ================================================================================================
// Equivariance: translating or uniformly scaling the input transforms the output
TEST_CASE(EquivarianceUnderTranslationAndScaling)
{
  auto base = bareMesh("sphere_uv.vtp");
  Log log;
  auto f0 = run(base, log);
  vtkPolyData* out0 = f0->GetOutput();
  const double delta0 = boundOf(f0, base);
  struct Case
  {
    double Scale;
    double Shift[3];
    bool Exact; // power of two, no shift: bit for bit
    const char* Name;
  };
  const Case cases[] = {
    { 8.0, { 0, 0, 0 }, true, "x 2^3" },
    { std::ldexp(1.0, -30), { 0, 0, 0 }, true, "x 2^-30" },
    { std::ldexp(1.0, 40), { 0, 0, 0 }, true, "x 2^40" },
    { 1.0, { 10, -3, 7 }, false, "+ (10, -3, 7)" },
    { 1.0, { 1e9, 1e9, -1e9 }, false, "+ 1e9" },
    { 1e-9, { 0, 0, 0 }, false, "x 1e-9" },
    { 1000.0, { 0, 0, 0 }, false, "x 1000" },
  };
  for (const auto& c : cases)
  {
    const std::string what = std::string("transformed ") + c.Name;
    auto moved = transformed(base, c.Scale, c.Shift);
    Log l;
    auto f = run(moved, l);
    CHECK_MSG(l.Errors.empty(), what);
    vtkPolyData* out = f->GetOutput();
    CHECK_MSG(std::abs(f->GetAbsoluteErrorBound() - c.Scale * delta0) <= 1e-6 * c.Scale * delta0, what);
    if (c.Exact)
    {
      const double zero[3] = { 0, 0, 0 };
      auto expected = transformed(out0, c.Scale, zero);
      CHECK_MSG(sameGeometry(out, expected), what + ": not the scaled output bit for bit");
      continue;
    }
    // the guarantees on the transformed run, a similar vertex count, and the back-transformed output
    // within twice the bound of the original output (both are within the bound of the input)
    checkValid(f, moved, what, boundOf(f, moved));
    CHECK_MSG(f->GetReachedMinimumAngle() == f0->GetReachedMinimumAngle(), what);
    const double n0 = static_cast<double>(out0->GetNumberOfPoints());
    CHECK_MSG(std::abs(out->GetNumberOfPoints() - n0) <= 0.05 * n0,
      what + ": " + std::to_string(out->GetNumberOfPoints()) + " vertices for " + std::to_string(n0));
    const double back[3] = { -c.Shift[0] / c.Scale, -c.Shift[1] / c.Scale, -c.Shift[2] / c.Scale };
    auto returned = transformed(out, 1.0 / c.Scale, back);
    const double d = std::max(sampledDistance(returned, out0, 4), sampledDistance(out0, returned, 4));
    CHECK_MSG(d <= 2 * delta0, what + ": " + std::to_string(d / delta0) + " bounds from the original");
    std::printf("%s: %lld vertices (untransformed %lld), distance to the original output %.3f bounds\n",
      what.c_str(), static_cast<long long>(out->GetNumberOfPoints()),
      static_cast<long long>(out0->GetNumberOfPoints()), d / delta0);
  }
}

// ================================================================================================
// Data preservation
double linear(const double x[3])
{
  return 2 * x[0] - 3 * x[1] + 0.5 * x[2] + 1;
}

TEST_CASE(ArraysPointDataInterpolated)
{
  // a linear function is reproduced at every output vertex within |gradient| x delta: the value at
  // the closest input point is exact, and the vertex is within delta of it. (Welded copies of a
  // point carry the same linear value, so the soup's ids are checked by the next case.)
  auto base = bareMesh("sphere_uv.vtp");
  for (bool soup : { false, true })
  {
    auto pd = soup ? soupOf(base) : base;
    const vtkIdType np = pd->GetNumberOfPoints();
    vtkNew<vtkDoubleArray> lin;
    lin->SetName("Linear");
    vtkNew<vtkFloatArray> vec;
    vec->SetName("Vector");
    vec->SetNumberOfComponents(3);
    vtkNew<vtkIntArray> ints;
    ints->SetName("Integer");
    for (vtkIdType i = 0; i < np; ++i)
    {
      double x[3];
      pd->GetPoint(i, x);
      lin->InsertNextValue(linear(x));
      vec->InsertNextTuple3(x[0], x[1] + x[2], 1 - x[0]);
      ints->InsertNextValue(static_cast<int>(std::lround(1000 * x[0])));
    }
    pd->GetPointData()->AddArray(lin);
    pd->GetPointData()->SetVectors(vec);
    pd->GetPointData()->AddArray(ints);
    Log log;
    auto f = run(pd, log);
    CHECK(log.Errors.empty() && log.Warnings.empty());
    vtkPolyData* out = f->GetOutput();
    const double delta = boundOf(f, pd);
    CHECK(std::abs(f->GetAbsoluteErrorBound() - delta) <= 1e-12 * delta);
    auto ol = out->GetPointData()->GetArray("Linear");
    auto ov = out->GetPointData()->GetVectors();
    auto oi = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("Integer"));
    CHECK(ol && ov && oi);
    if (!(ol && ov && oi))
      continue;
    CHECK(std::string(ov->GetName()) == "Vector" && ov->GetNumberOfComponents() == 3);
    double worstLin = 0, worstVec = 0, worstInt = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double x[3], v[3];
      out->GetPoint(i, x);
      worstLin = std::max(worstLin, std::abs(ol->GetTuple1(i) - linear(x)));
      ov->GetTuple(i, v);
      worstVec = std::max({ worstVec, std::abs(v[0] - x[0]), std::abs(v[1] - x[1] - x[2]),
        std::abs(v[2] - 1 + x[0]) });
      worstInt = std::max(worstInt, std::abs(oi->GetValue(i) - 1000 * x[0]));
    }
    const double gradient = std::sqrt(4 + 9 + 0.25);
    CHECK_MSG(worstLin <= gradient * delta * (1 + 1e-6), std::to_string(worstLin / delta));
    CHECK_MSG(worstVec <= std::sqrt(2.0) * delta * (1 + 1e-6) + 1e-6, std::to_string(worstVec / delta));
    CHECK_MSG(worstInt <= 1000 * delta + 1.0, std::to_string(worstInt)); // rounded twice
  }
}

TEST_CASE(ArraysPointDataOfASoupComeFromTheFaceFound)
{
  // A soup whose three copies of each corner carry the id of their own face: interpolated through
  // the input's own point ids, every output vertex gets exactly the id of one input triangle, and
  // that triangle is among the nearest to the vertex (by a locator built here). Read through the
  // welded ids, a vertex would get a blend of the ids of the faces that first used each corner.
  auto base = bareMesh("sphere_uv.vtp");
  auto pd = soupOf(base);
  const vtkIdType nt = pd->GetNumberOfPolys();
  vtkNew<vtkDoubleArray> face;
  face->SetName("Face");
  face->SetNumberOfTuples(pd->GetNumberOfPoints());
  const auto tris = polysOf(pd);
  for (vtkIdType t = 0; t < nt; ++t)
    for (vtkIdType v : tris[t])
      face->SetValue(v, static_cast<double>(t));
  pd->GetPointData()->AddArray(face);
  Log log;
  auto f = run(pd, log);
  CHECK_MSG(log.Errors.empty() && log.Warnings.empty(), all(log.Errors) + all(log.Warnings));
  vtkPolyData* out = f->GetOutput();
  CHECK(field(out, "WeldedPoints") > 0);
  auto of = out->GetPointData()->GetArray("Face");
  CHECK(of && of->GetNumberOfTuples() == out->GetNumberOfPoints());
  if (!of)
    return;
  vtkNew<vtkStaticCellLocator> loc;
  loc->SetDataSet(pd);
  loc->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  const double tol = 1e-9 * diagonalOf(pd);
  int notAnId = 0, notNearest = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3], cp[3], d2;
    out->GetPoint(i, x);
    const double v = of->GetTuple1(i);
    const double t = std::round(v);
    if (!(std::abs(v - t) <= 1e-9 * std::max(1.0, t)) || t < 0 || t >= nt)
    {
      ++notAnId;
      continue;
    }
    vtkIdType cid;
    int sub;
    loc->FindClosestPoint(x, cp, cell, cid, sub, d2);
    notNearest += distanceToCell(pd, static_cast<vtkIdType>(t), x) <= std::sqrt(d2) + tol ? 0 : 1;
  }
  CHECK_MSG(notAnId == 0, std::to_string(notAnId) + " of " +
      std::to_string(out->GetNumberOfPoints()) + " vertices got a value that is no face id");
  CHECK_MSG(notNearest == 0, std::to_string(notNearest) + " vertices got the id of a face not nearest");
}

TEST_CASE(ArraysCellDataFromClosestCell)
{
  auto pd = bareMesh("sphere_uv.vtp");
  addCellIds(pd);
  vtkNew<vtkStringArray> names;
  names->SetName("Name");
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
    names->InsertNextValue("cell " + std::to_string(c));
  pd->GetCellData()->AddArray(names);
  Log log;
  auto f = run(pd, log);
  CHECK(log.Errors.empty() && log.Warnings.empty());
  vtkPolyData* out = f->GetOutput();
  checkCellIds(pd, out, "InputCell", "sphere");
  auto on = vtkStringArray::SafeDownCast(out->GetCellData()->GetAbstractArray("Name"));
  auto oi = out->GetCellData()->GetArray("InputCell");
  CHECK(on && oi);
  bool agree = on && oi;
  for (vtkIdType c = 0; agree && c < out->GetNumberOfCells(); ++c)
    agree = on->GetValue(c) == "cell " + std::to_string(static_cast<vtkIdType>(oi->GetTuple1(c)));
  CHECK(agree);
  // the filter's own arrays are still there and the active scalars
  CHECK(out->GetCellData()->GetScalars() &&
    std::string(out->GetCellData()->GetScalars()->GetName()) == "MinimumAngle");
}

TEST_CASE(ArraysThatCannotBeCarriedAreNamed)
{
  auto pd = bareMesh("hemisphere.vtp");
  const vtkIdType np = pd->GetNumberOfPoints(), nc = pd->GetNumberOfCells();
  vtkNew<vtkStringArray> tag;
  tag->SetName("Tag");
  vtkNew<vtkDoubleArray> ok, shortArray;
  ok->SetName("Kept");
  shortArray->SetName("Short");
  shortArray->SetNumberOfTuples(np / 2);
  shortArray->Fill(1.0);
  vtkNew<vtkIdTypeArray> gids;
  gids->SetName("Gid");
  for (vtkIdType i = 0; i < np; ++i)
  {
    tag->InsertNextValue("p");
    ok->InsertNextValue(1.5);
    gids->InsertNextValue(i);
  }
  pd->GetPointData()->AddArray(tag);
  pd->GetPointData()->AddArray(ok);
  pd->GetPointData()->AddArray(shortArray);
  pd->GetPointData()->SetGlobalIds(gids);
  vtkNew<vtkDoubleArray> clash; // same name as the filter's own cell array
  clash->SetName("MinimumAngle");
  clash->SetNumberOfTuples(nc);
  clash->Fill(-1.0);
  pd->GetCellData()->AddArray(clash);
  vtkNew<vtkStringArray> provenance;
  provenance->SetName("Provenance");
  provenance->InsertNextValue("scanner 7");
  pd->GetFieldData()->AddArray(provenance);
  vtkNew<vtkDoubleArray> stale; // same name as a summary value
  stale->SetName("ElapsedSeconds");
  stale->InsertNextValue(-1);
  pd->GetFieldData()->AddArray(stale);
  Log log;
  auto f = run(pd, log);
  CHECK_MSG(log.Errors.empty(), all(log.Errors));
  CHECK(log.Warnings.size() == 2);
  CHECK(log.mentions(log.Warnings, "not carried to the output: point array Tag"));
  CHECK(log.mentions(log.Warnings, "point array Short"));
  CHECK(log.mentions(log.Warnings, "point array Gid"));
  CHECK(!log.mentions(log.Warnings, "Kept"));
  CHECK(log.mentions(log.Warnings, "replaced by the filter's own of the same name: cell array MinimumAngle, field array ElapsedSeconds"));
  vtkPolyData* out = f->GetOutput();
  CHECK(!out->GetPointData()->GetAbstractArray("Tag") && !out->GetPointData()->GetAbstractArray("Short"));
  CHECK(out->GetPointData()->GetArray("Kept") != nullptr);
  auto ma = out->GetCellData()->GetArray("MinimumAngle");
  double amin = 180;
  for (vtkIdType c = 0; ma && c < ma->GetNumberOfTuples(); ++c)
    amin = std::min(amin, ma->GetTuple1(c));
  CHECK(ma && std::abs(amin - minimumAngleOf(out)) < 1e-6);
  CHECK(out->GetFieldData()->GetAbstractArray("Provenance") != nullptr);
  CHECK(field(out, "ElapsedSeconds") >= 0);
}

TEST_CASE(ArraysUnnamedAndDuplicateNames)
{
  // unnamed arrays are carried (VTK interpolates and copies them by position) and named by their
  // index in the warning when they cannot be; of arrays sharing a name the first that can be
  // carried is, the others are named in the warning
  auto pd = bareMesh("hemisphere.vtp");
  const vtkIdType np = pd->GetNumberOfPoints(), nc = pd->GetNumberOfCells();
  auto filled = [](vtkIdType n, const char* name, double v) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    if (name)
      a->SetName(name);
    a->SetNumberOfTuples(n);
    a->Fill(v);
    return a;
  };
  // AddArray replaces an array of the same name; one added unnamed and named afterwards (as a
  // reader or a script may do) is a second array of that name
  auto second = [](vtkFieldData* fd, vtkSmartPointer<vtkDoubleArray> a, const char* name) {
    fd->AddArray(a);
    a->SetName(name);
  };
  vtkPointData* ipd = pd->GetPointData();
  ipd->AddArray(filled(np, nullptr, 3.0));    // #0
  ipd->AddArray(filled(np, "Dup", 1.0));      // #1
  second(ipd, filled(np, nullptr, 2.0), "Dup"); // #2
  vtkNew<vtkIdTypeArray> gids;                // #3, unnamed global ids: VTK does not carry them
  for (vtkIdType i = 0; i < np; ++i)
    gids->InsertNextValue(i);
  ipd->SetGlobalIds(gids);
  ipd->AddArray(filled(np / 2, "Half", 9.0));    // #4: too short
  second(ipd, filled(np, nullptr, 8.0), "Half"); // #5: the first "Half" that can be carried
  vtkCellData* icd = pd->GetCellData();
  icd->AddArray(filled(nc, "CDup", 4.0));
  second(icd, filled(nc, nullptr, 5.0), "CDup");
  vtkFieldData* ifd = pd->GetFieldData();
  ifd->AddArray(filled(1, "FDup", 6.0));
  second(ifd, filled(1, nullptr, 7.0), "FDup");
  CHECK(ipd->GetNumberOfArrays() == 6 && icd->GetNumberOfArrays() == 2 && ifd->GetNumberOfArrays() == 2);
  Log log;
  auto f = run(pd, log);
  CHECK_MSG(log.Errors.empty(), all(log.Errors));
  CHECK_MSG(log.Warnings.size() == 1, all(log.Warnings));
  CHECK_MSG(log.mentions(log.Warnings, "point array Dup (an earlier array with that name is carried"), all(log.Warnings));
  CHECK_MSG(log.mentions(log.Warnings, "cell array CDup (an earlier array with that name is carried"), all(log.Warnings));
  CHECK_MSG(log.mentions(log.Warnings, "field array FDup (an earlier array with that name is carried"), all(log.Warnings));
  CHECK_MSG(log.mentions(log.Warnings, "unnamed point array #3 (VTK does not carry GlobalIds"),
    all(log.Warnings));
  vtkPolyData* out = f->GetOutput();
  auto range = [](vtkDataArray* a, double v) {
    bool ok = a && a->GetNumberOfTuples() > 0;
    for (vtkIdType i = 0; ok && i < a->GetNumberOfTuples(); ++i)
      ok = std::abs(a->GetTuple1(i) - v) <= 1e-12 * v;
    return ok;
  };
  vtkDataArray* unnamed = nullptr;
  int unnamedCount = 0;
  for (int i = 0; i < out->GetPointData()->GetNumberOfArrays(); ++i)
    if (!out->GetPointData()->GetArrayName(i))
    {
      unnamed = out->GetPointData()->GetArray(i);
      ++unnamedCount;
    }
  CHECK(unnamedCount == 1 && range(unnamed, 3.0));
  CHECK(range(out->GetPointData()->GetArray("Dup"), 1.0));
  CHECK_MSG(log.mentions(log.Warnings, "point array Half ("), all(log.Warnings));
  CHECK(range(out->GetPointData()->GetArray("Half"), 8.0));
  CHECK(range(out->GetCellData()->GetArray("CDup"), 4.0));
  CHECK(range(out->GetFieldData()->GetArray("FDup"), 6.0));
}

TEST_CASE(ArraysSwitchedOff)
{
  auto pd = sphere(14); // with its normals
  addCellIds(pd);
  vtkNew<vtkStringArray> provenance;
  provenance->SetName("Provenance");
  provenance->InsertNextValue("x");
  pd->GetFieldData()->AddArray(provenance);
  Log log;
  auto on = run(pd, log);
  CHECK(on->GetOutput()->GetPointData()->GetNormals() != nullptr);
  auto off = run(pd, log, [](vtkErrorBoundedRemesh* r) { r->PassInputArraysOff(); });
  CHECK(log.Errors.empty() && log.Warnings.empty());
  vtkPolyData* out = off->GetOutput();
  CHECK(out->GetPointData()->GetNumberOfArrays() == 0);
  CHECK(out->GetCellData()->GetNumberOfArrays() == 2);
  CHECK(out->GetCellData()->GetArray("MinimumAngle") && out->GetCellData()->GetArray("ApproximationError"));
  CHECK(!out->GetFieldData()->GetAbstractArray("Provenance"));
  CHECK(out->GetFieldData()->GetArray("AchievedMaximumError") != nullptr);
  CHECK(sameGeometry(out, on->GetOutput())); // the arrays do not change the remesh
}

// ================================================================================================
// Faults
TEST_CASE(FaultsAbortStopsPromptlyWithAValidMesh)
{
  // with a point and a cell array, which an aborted run does not carry (that took 20 to 40 ms
  // after the request here, against 1 ms without them)
  auto input = bareMesh("genus2.vtp");
  vtkNew<vtkDoubleArray> lin;
  lin->SetName("Linear");
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double x[3];
    input->GetPoint(i, x);
    lin->InsertNextValue(linear(x));
  }
  input->GetPointData()->AddArray(lin);
  addCellIds(input);
  Log log;
  auto t0 = Clock::now();
  auto full = run(input, log);
  const double fullTime = seconds(t0);
  CHECK(log.Errors.empty());
  // abort in each phase: simplification, angle pass, coarsening, the relocation between the two
  // coarsenings, the second coarsening (it reports at its start, 0.9325), the local relocation after
  // it (from 0.955; see Remesher::run and finishingPasses for the ranges)
  for (double at : { 0.1, 0.5, 0.86, 0.92, 0.93, 0.95 })
  {
    Log l;
    Clock::time_point requested;
    bool set = false;
    vtkNew<vtkCallbackCommand> cb;
    struct State
    {
      double At;
      bool* Set;
      Clock::time_point* When;
    } state{ at, &set, &requested };
    cb->SetClientData(&state);
    cb->SetCallback([](vtkObject* caller, unsigned long, void* cd, void* calldata) {
      auto* s = static_cast<State*>(cd);
      const double progress = *static_cast<double*>(calldata);
      if (!*s->Set && progress >= s->At && progress < 1.0)
      {
        *s->Set = true;
        *s->When = Clock::now();
        vtkAlgorithm::SafeDownCast(caller)->SetAbortExecute(1);
      }
    });
    auto start = Clock::now();
    auto f = run(input, l, [&](vtkErrorBoundedRemesh* r) { r->AddObserver(vtkCommand::ProgressEvent, cb); });
    const double total = seconds(start);
    const std::string what = "abort at " + std::to_string(at);
    CHECK_MSG(set, what + ": progress never got there");
    if (!set)
      continue;
    const double after = std::chrono::duration<double>(Clock::now() - requested).count();
    std::printf("%s: returned %.3f s after the request, run %.3f s, full run %.3f s\n", what.c_str(),
      after, total, fullTime);
    CHECK_MSG(after <= 0.1 * fullTime, what + ": " + std::to_string(after) + " s after the request");
    CHECK(l.Errors.empty());
    CHECK(l.mentions(l.Warnings, "aborted"));
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
    // the filter asks CheckAbort(), and VTK's executive replaces an aborted filter's output by an
    // empty one
    CHECK_MSG(f->GetOutput()->GetNumberOfCells() == 0, what + ": VTK >= 9.3 empties it");
#else
    const Topology t = checkValid(f, input, what, boundOf(f, input));
    const Topology ti = topologyOf(input);
    CHECK(t.Euler == ti.Euler && t.Components == ti.Components && t.BoundaryLoops == ti.BoundaryLoops);
    vtkPolyData* out = f->GetOutput();
    CHECK_MSG(!out->GetPointData()->GetArray("Linear") && !out->GetCellData()->GetArray("InputCell"),
      what + ": input arrays carried after an abort");
    CHECK(out->GetCellData()->GetArray("MinimumAngle") && out->GetCellData()->GetArray("ApproximationError"));
    CHECK(l.mentions(l.Warnings, "point and cell arrays are not carried"));
    // the flag is the caller's (VTK 9.2 of ParaView 5.11 leaves it set)
    CHECK(f->GetAbortExecute());
#endif
    // cleared, the next run gives the full result
    if (at != 0.5)
      continue;
    f->SetAbortExecute(0);
    f->RemoveAllObservers();
    f->Modified();
    f->Update();
    CHECK_MSG(sameGeometry(f->GetOutput(), full->GetOutput()), what + ": the rerun differs");
    CHECK(f->GetOutput()->GetPointData()->GetArray("Linear") &&
      f->GetOutput()->GetCellData()->GetArray("InputCell"));
  }
}

TEST_CASE(FaultsThreadsGiveTheSequentialResults)
{
  const char* names[] = { "sphere_uv.vtp", "hemisphere.vtp", "genus2.vtp", "spot.ply" };
  constexpr int N = 4;
  std::vector<vtkSmartPointer<vtkPolyData>> inputs;
  for (const char* n : names)
  {
    auto pd = bareMesh(n);
    vtkNew<vtkDoubleArray> lin;
    lin->SetName("Linear");
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    {
      double x[3];
      pd->GetPoint(i, x);
      lin->InsertNextValue(linear(x));
    }
    pd->GetPointData()->AddArray(lin);
    inputs.push_back(pd);
  }
  auto make = [&](int i, Log& log) {
    auto f = vtkSmartPointer<vtkErrorBoundedRemesh>::New();
    log.watch(f);
    f->SetInputData(inputs[i]);
    return f;
  };
  std::vector<vtkSmartPointer<vtkPolyData>> before;
  std::vector<vtkMTimeType> mtimes;
  for (const auto& pd : inputs)
  {
    before.push_back(copyOf(pd));
    mtimes.push_back(pd->GetMTime());
  }
  Log seqLog[N], parLog[N];
  std::vector<vtkSmartPointer<vtkErrorBoundedRemesh>> seq, par;
  auto t0 = Clock::now();
  for (int i = 0; i < N; ++i)
  {
    seq.push_back(make(i, seqLog[i]));
    seq.back()->Update();
  }
  const double sequential = seconds(t0);
  for (int i = 0; i < N; ++i)
    par.push_back(make(i, parLog[i]));
  t0 = Clock::now();
  std::vector<std::thread> threads;
  for (int i = 0; i < N; ++i)
    threads.emplace_back([&par, i]() { par[i]->Update(); });
  for (auto& t : threads)
    t.join();
  std::printf("%d meshes: sequential %.2f s, in %d threads %.2f s\n", N, sequential, N, seconds(t0));
  for (int i = 0; i < N; ++i)
  {
    vtkPolyData *a = seq[i]->GetOutput(), *b = par[i]->GetOutput();
    CHECK_MSG(a->GetNumberOfPolys() > 0, names[i]);
    CHECK_MSG(sameGeometry(a, b), std::string(names[i]) + ": threaded run differs");
    CHECK_MSG(sameArray(a->GetCellData()->GetArray("ApproximationError"),
                b->GetCellData()->GetArray("ApproximationError")),
      names[i]);
    CHECK_MSG(sameArray(a->GetPointData()->GetArray("Linear"), b->GetPointData()->GetArray("Linear")), names[i]);
    CHECK_MSG(seqLog[i].Warnings.size() == parLog[i].Warnings.size(), names[i]);
  }
  for (int i = 0; i < N; ++i)
  {
    CHECK_MSG(sameContent(inputs[i], before[i]), std::string(names[i]) + ": the input was modified");
    CHECK_MSG(inputs[i]->GetMTime() == mtimes[i], names[i]);
  }
  // two instances on one shared input object
  Log l1, l2;
  auto s1 = make(0, l1), s2 = make(0, l2);
  std::thread a([&]() { s1->Update(); }), b([&]() { s2->Update(); });
  a.join();
  b.join();
  CHECK(sameGeometry(s1->GetOutput(), seq[0]->GetOutput()));
  CHECK(sameGeometry(s2->GetOutput(), seq[0]->GetOutput()));
  CHECK_MSG(sameContent(inputs[0], before[0]), "the shared input was modified");
  // one shared input made of quads and pentagons: each run triangulates its polygons (which once
  // read the input's points through vtkPoints' scratch tuple, shared by the threads)
  auto quads = quadTorus(32, 12);
  auto quadsBefore = copyOf(quads);
  const vtkMTimeType quadsTime = quads->GetMTime();
  auto quadSurface = surfaceOf(quads);
  Log lq;
  auto ref = vtkSmartPointer<vtkErrorBoundedRemesh>::New();
  lq.watch(ref);
  ref->SetInputData(quads);
  ref->Update();
  CHECK_MSG(lq.Errors.empty(), all(lq.Errors));
  checkValid(ref, quadSurface, "quad torus", boundOf(ref, quadSurface));
  constexpr int Q = 4;
  Log lqs[Q];
  std::vector<vtkSmartPointer<vtkErrorBoundedRemesh>> shared;
  for (int i = 0; i < Q; ++i)
  {
    shared.push_back(vtkSmartPointer<vtkErrorBoundedRemesh>::New());
    lqs[i].watch(shared.back());
    shared.back()->SetInputData(quads);
  }
  std::atomic<int> ready{ 0 };
  std::vector<std::thread> qt;
  for (int i = 0; i < Q; ++i)
    qt.emplace_back([&, i]() {
      ++ready;
      while (ready.load() < Q)
        std::this_thread::yield(); // start together
      shared[i]->Update();
    });
  for (auto& t : qt)
    t.join();
  for (int i = 0; i < Q; ++i)
  {
    const std::string what = "quad torus, shared, thread " + std::to_string(i);
    CHECK_MSG(sameGeometry(shared[i]->GetOutput(), ref->GetOutput()), what + ": differs");
    CHECK_MSG(sameArray(shared[i]->GetOutput()->GetCellData()->GetArray("InputCell"),
                ref->GetOutput()->GetCellData()->GetArray("InputCell")),
      what);
    CHECK_MSG(lqs[i].Warnings.size() == lq.Warnings.size(), what);
  }
  CHECK_MSG(sameContent(quads, quadsBefore), "the shared quad input was modified");
  CHECK(quads->GetMTime() == quadsTime);
}

TEST_CASE(FaultsDefaultThreadsAreVTKsAndChangeNothing)
{
  // NumberOfThreads 0: what vtkSMPTools is set to (no cap of 2), at most the hardware's and 16;
  // the output is the one thread's
  auto input = bareMesh("genus2.vtp");
  Log l0, l1;
  auto f0 = run(input, l0);
  auto f1 = run(input, l1, [](vtkErrorBoundedRemesh* r) { r->SetNumberOfThreads(1); });
  const int hardware = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const bool sequential = std::string(vtkSMPTools::GetBackend()) == "Sequential";
  const int smp = sequential ? hardware : std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  const int expected = std::getenv("VTK_SMP_BACKEND_IN_USE") || std::getenv("VTK_SMP_MAX_THREADS")
    ? static_cast<int>(field(f0->GetOutput(), "Threads")) // (set by the caller: not this test's case)
    : std::min({ 16, hardware, smp });
  CHECK_MSG(field(f0->GetOutput(), "Threads") == expected,
    std::to_string(field(f0->GetOutput(), "Threads")) + " threads, expected " + std::to_string(expected));
  CHECK(field(f1->GetOutput(), "Threads") == 1);
  CHECK(sameGeometry(f0->GetOutput(), f1->GetOutput()));
  CHECK(sameArray(f0->GetOutput()->GetCellData()->GetArray("ApproximationError"),
    f1->GetOutput()->GetCellData()->GetArray("ApproximationError")));
}

TEST_CASE(FaultsCapsWarnAndKeepTheMeshValid)
{
  // (the core's vertex cap is tested by TestCoreRemesh; here the adapter's messages and the output)
  auto input = bareMesh("sphere_uv.vtp");
  {
    Log log;
    auto f = run(input, log, [](vtkErrorBoundedRemesh* r) {
      r->InitialSimplificationOff();
      r->SetMaximumNumberOfIterations(5);
    });
    CHECK(log.Errors.empty());
    CHECK_MSG(log.mentions(log.Warnings, "MaximumNumberOfIterations"), all(log.Warnings));
    const Topology t = checkValid(f, input, "iteration cap", boundOf(f, input));
    CHECK(t.Euler == 2 && t.Components == 1);
    CHECK(!f->GetReachedMinimumAngle());
  }
  {
    // the CAD cylinder needs many splits (96 vertices become about 380)
    auto cad = bareMesh("cylinder_cad.vtp");
    const int cap = 110;
    Log log;
    auto f = run(cad, log, [cap](vtkErrorBoundedRemesh* r) { r->SetMaximumNumberOfVertices(cap); });
    CHECK(log.Errors.empty());
    CHECK_MSG(log.mentions(log.Warnings, "MaximumNumberOfVertices"), all(log.Warnings));
    CHECK(f->GetOutput()->GetNumberOfPoints() <= cap);
    CHECK(!f->GetReachedMinimumAngle());
    const Topology t = checkValid(f, cad, "vertex cap", boundOf(f, cad));
    CHECK(t.Euler == 2 && t.Components == 1);
  }
}
} // namespace

int main(int argc, char* argv[])
{
  return testing_ebr::runAll(argc, argv);
}
