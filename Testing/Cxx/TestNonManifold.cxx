// SPDX-License-Identifier: BSD-3-Clause
// Non-manifold input, remeshed (RefuseNonManifoldInput off, the default). A generator makes the kinds
// of surface scanners and CAD exporters hand over: books of sheets on one spine, a fin standing on a
// sheet (a T-junction), a closed surface with a membrane across it, boxes touching along an edge
// (as a CSG export of touching parts), and surfaces pinched at a point. Each is jittered by a seed.
//
// Everything is checked here, without the filter's bookkeeping, on the surfaces with coincident
// points merged (the filter welds them): the output's non-manifold edges and points are the input's,
// at the same coordinates; the glued complex keeps its Euler characteristic and components; the
// two-sided distance, sampled densely, is within the bound; at 30 degrees every angle reaches it
// (the cases have no face that the cuts would freeze below it); at 35 the filter says honestly
// whether it did (2 of the 16 cases stop just below, as manifold surfaces sometimes do); no output
// face points against the input sheet nearest to it; and with RefuseNonManifoldInput on, the same
// input is an error.
//
//   TestNonManifold [FILTER]   runs the cases whose name contains FILTER, all without one.
//   EBR_TEST_DUMP=DIR          also writes each case's input to DIR/<case>.vtp (for ebremesh).
#include "TestFilterHelpers.h"
#include "TestHarness.h"

#include "vtkErrorBoundedRemesh.h"
#include "vtkXMLPolyDataWriter.h"

#include <array>
#include <functional>
#include <numeric>
#include <cmath>
#include <cstdlib>
#include <map>
#include <random>

namespace
{
using namespace ebrtest;
using P3 = std::array<double, 3>;

// ---- the generator ---------------------------------------------------------------------------------
struct Soup
{
  std::vector<P3> Points;
  std::vector<std::array<vtkIdType, 3>> Tris;
  vtkIdType add(const P3& p)
  {
    Points.push_back(p);
    return static_cast<vtkIdType>(Points.size() - 1);
  }
  // A grid of cells [i0, i1) x [0, m) of an n x m grid at corner + a s + b t (a = i / n, b = j / m),
  // split into triangles along alternating diagonals; interior points jittered by `jitter` of a
  // cell. Points are not shared with other pieces: the filter's welding joins coincident ones, so
  // points on a grid's sides are computed without the other direction's term (no -0 from 0 * -t).
  void grid(const P3& corner, const P3& s, const P3& t, int n, int m, double jitter, std::mt19937& rng,
    int i0 = 0, int i1 = -1)
  {
    if (i1 < 0)
      i1 = n;
    std::uniform_real_distribution<double> u(-jitter, jitter);
    const int w = i1 - i0 + 1;
    std::vector<vtkIdType> id(w * (m + 1));
    for (int j = 0; j <= m; ++j)
      for (int i = i0; i <= i1; ++i)
      {
        const bool inside = i > i0 && i < i1 && j > 0 && j < m;
        const double a = (i + (inside ? u(rng) : 0)) / n, b = (j + (inside ? u(rng) : 0)) / m;
        P3 x = corner;
        for (int k = 0; k < 3; ++k)
        {
          if (i != 0)
            x[k] += a * s[k];
          if (j != 0)
            x[k] += b * t[k];
        }
        id[j * w + (i - i0)] = add(x);
      }
    for (int j = 0; j < m; ++j)
      for (int i = 0; i + 1 < w; ++i)
      {
        const vtkIdType p00 = id[j * w + i], p10 = p00 + 1, p01 = id[(j + 1) * w + i], p11 = p01 + 1;
        if ((i + i0 + j) % 2 == 0)
          Tris.push_back({ p00, p10, p11 }), Tris.push_back({ p00, p11, p01 });
        else
          Tris.push_back({ p00, p10, p01 }), Tris.push_back({ p10, p11, p01 });
      }
  }
  // An axis-aligned box [lo, hi] with each face a grid of n x n cells.
  void box(const P3& lo, const P3& hi, int n, double jitter, std::mt19937& rng)
  {
    const double dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
    grid(lo, { 0, dy, 0 }, { dx, 0, 0 }, n, n, jitter, rng);                  // z = lo
    grid({ lo[0], lo[1], hi[2] }, { dx, 0, 0 }, { 0, dy, 0 }, n, n, jitter, rng); // z = hi
    grid(lo, { dx, 0, 0 }, { 0, 0, dz }, n, n, jitter, rng);                  // y = lo
    grid({ lo[0], hi[1], lo[2] }, { 0, 0, dz }, { dx, 0, 0 }, n, n, jitter, rng); // y = hi
    grid(lo, { 0, 0, dz }, { 0, dy, 0 }, n, n, jitter, rng);                  // x = lo
    grid({ hi[0], lo[1], lo[2] }, { 0, dy, 0 }, { 0, 0, dz }, n, n, jitter, rng); // x = hi
  }
  // A latitude-longitude sphere (poles single points), rings x segments, centre c, radius r.
  void sphere(const P3& c, double r, int rings, int segments, double jitter, std::mt19937& rng)
  {
    std::uniform_real_distribution<double> u(-jitter, jitter);
    const double pi = 3.14159265358979323846;
    const vtkIdType south = add({ c[0], c[1], c[2] - r }), first = south + 1;
    for (int i = 1; i < rings; ++i)
      for (int j = 0; j < segments; ++j)
      {
        const double th = pi * (i + u(rng) * 0.5) / rings, ph = 2 * pi * (j + u(rng) * 0.5) / segments;
        add({ c[0] + r * std::sin(th) * std::cos(ph), c[1] + r * std::sin(th) * std::sin(ph),
          c[2] - r * std::cos(th) });
      }
    const vtkIdType north = add({ c[0], c[1], c[2] + r });
    auto at = [&](int i, int j) { return first + (i - 1) * segments + (j % segments); };
    for (int j = 0; j < segments; ++j)
    {
      Tris.push_back({ south, at(1, j + 1), at(1, j) });
      Tris.push_back({ north, at(rings - 1, j), at(rings - 1, j + 1) });
      for (int i = 1; i + 1 < rings; ++i)
      {
        Tris.push_back({ at(i, j), at(i, j + 1), at(i + 1, j + 1) });
        Tris.push_back({ at(i, j), at(i + 1, j + 1), at(i + 1, j) });
      }
    }
  }
  vtkSmartPointer<vtkPolyData> polyData() const
  {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> p;
    p->SetDataTypeToDouble();
    for (const auto& x : Points)
      p->InsertNextPoint(x.data());
    vtkNew<vtkCellArray> c;
    for (const auto& t : Tris)
      c->InsertNextCell(3, t.data());
    pd->SetPoints(p);
    pd->SetPolys(c);
    return pd;
  }
};

// k sheets of n x m cells on the spine from (0,0,0) to (1,0,0), spread over `spread` radians.
Soup book(int k, double spread, int n, int m, unsigned seed)
{
  std::mt19937 rng(seed);
  Soup s;
  for (int j = 0; j < k; ++j)
  {
    const double a = spread * j / k;
    s.grid({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 0.6 * std::cos(a), 0.6 * std::sin(a) }, n, m, 0.25, rng);
  }
  return s;
}

// A sheet z = 0 on [0, 2] x [0, 1] with a fin standing on its middle grid line y = 0.5.
Soup fin(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  Soup s;
  s.grid({ 0, 0, 0 }, { 2, 0, 0 }, { 0, 0.5, 0 }, 2 * n, n / 2, 0.25, rng);
  s.grid({ 0, 0.5, 0 }, { 2, 0, 0 }, { 0, 0.5, 0 }, 2 * n, n / 2, 0.25, rng);
  s.grid({ 0, 0.5, 0 }, { 2, 0, 0 }, { 0, 0, 0.6 }, 2 * n, n / 2, 0.25, rng, n / 2, 3 * n / 2);
  return s;
}

// A closed sphere with a flat membrane on its equator (every equator edge has three faces).
Soup membrane(int segments, unsigned seed)
{
  std::mt19937 rng(seed);
  Soup s;
  const double pi = 3.14159265358979323846;
  const int rings = segments / 2; // even: the equator is ring rings / 2, unjittered below
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  const vtkIdType south = s.add({ 0, 0, -1 }), first = south + 1;
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j)
    {
      const double th = pi * (i + (2 * i == rings ? 0 : u(rng))) / rings, ph = 2 * pi * j / segments;
      s.add({ std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), -std::cos(th) });
    }
  const vtkIdType north = s.add({ 0, 0, 1 });
  auto at = [&](int i, int j) { return first + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j)
  {
    s.Tris.push_back({ south, at(1, j + 1), at(1, j) });
    s.Tris.push_back({ north, at(rings - 1, j), at(rings - 1, j + 1) });
    for (int i = 1; i + 1 < rings; ++i)
    {
      s.Tris.push_back({ at(i, j), at(i, j + 1), at(i + 1, j + 1) });
      s.Tris.push_back({ at(i, j), at(i + 1, j + 1), at(i + 1, j) });
    }
  }
  // the membrane: concentric rings inside the equator, the outer one the equator itself
  const int inner = 3;
  std::vector<std::vector<vtkIdType>> ring(inner + 1);
  for (int j = 0; j < segments; ++j)
    ring[inner].push_back(at(rings / 2, j));
  for (int r = 1; r < inner; ++r)
    for (int j = 0; j < segments; ++j)
    {
      const double rad = static_cast<double>(r) / inner + 0.3 * u(rng) / inner, ph = 2 * pi * j / segments;
      ring[r].push_back(s.add({ rad * std::cos(ph), rad * std::sin(ph), 0.05 * u(rng) }));
    }
  const vtkIdType centre = s.add({ 0, 0, 0 });
  for (int j = 0; j < segments; ++j)
  {
    const int k = (j + 1) % segments;
    s.Tris.push_back({ centre, ring[1][j], ring[1][k] });
    for (int r = 1; r < inner; ++r)
    {
      s.Tris.push_back({ ring[r][j], ring[r + 1][j], ring[r + 1][k] });
      s.Tris.push_back({ ring[r][j], ring[r + 1][k], ring[r][k] });
    }
  }
  return s;
}

// Two boxes that touch along an edge (a CSG export of touching parts: coarse grids, welded).
Soup touchingBoxes(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  Soup s;
  s.box({ 0, 0, 0 }, { 1, 1, 1 }, n, 0.2, rng);
  s.box({ 1, 1, 0 }, { 2, 1.7, 1 }, n, 0.2, rng);
  return s;
}

// Two spheres touching at one pole (a pinched point), and a cone-like double fan.
Soup pinchedSpheres(int rings, unsigned seed)
{
  std::mt19937 rng(seed);
  Soup s;
  s.sphere({ 0, 0, -1 }, 1, rings, 2 * rings, 0.2, rng);
  s.sphere({ 0, 0, 0.8 }, 0.8, rings, 2 * rings, 0.2, rng);
  return s;
}

// ---- independent checks, on coincident points merged --------------------------------------------
std::vector<std::array<vtkIdType, 3>> trianglesOf(vtkPolyData* pd)
{
  std::vector<std::array<vtkIdType, 3>> t;
  vtkNew<vtkIdList> ids;
  auto polys = pd->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
    if (ids->GetNumberOfIds() == 3)
      t.push_back({ ids->GetId(0), ids->GetId(1), ids->GetId(2) });
  return t;
}

struct Complex
{
  std::vector<P3> Points;
  std::vector<std::array<int, 3>> Tris;
  std::set<std::pair<P3, P3>> NonManifoldEdges;
  std::set<P3> NonManifoldPoints;
  long long Euler = 0;
  int Components = 0;
};

Complex complexOf(vtkPolyData* pd)
{
  Complex c;
  std::map<P3, int> id;
  std::vector<int> idOf(pd->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    P3 x;
    pd->GetPoint(i, x.data());
    auto it = id.emplace(x, static_cast<int>(c.Points.size()));
    if (it.second)
      c.Points.push_back(x);
    idOf[i] = it.first->second;
  }
  std::set<std::array<int, 3>> seen;
  for (const auto& t : trianglesOf(pd))
  {
    std::array<int, 3> f = { idOf[t[0]], idOf[t[1]], idOf[t[2]] };
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2])
      continue;
    std::array<int, 3> key = f;
    std::sort(key.begin(), key.end());
    if (seen.insert(key).second)
      c.Tris.push_back(f);
  }
  std::map<std::pair<int, int>, std::vector<int>> edgeFaces;
  std::set<int> used;
  for (size_t f = 0; f < c.Tris.size(); ++f)
    for (int k = 0; k < 3; ++k)
    {
      const int a = c.Tris[f][k], b = c.Tris[f][(k + 1) % 3];
      edgeFaces[{ std::min(a, b), std::max(a, b) }].push_back(static_cast<int>(f));
      used.insert(a);
    }
  for (const auto& e : edgeFaces)
    if (e.second.size() > 2)
      c.NonManifoldEdges.insert(std::minmax(c.Points[e.first.first], c.Points[e.first.second]));
  // fans: the faces around a point joined across the edges at it, all of their faces
  std::map<int, std::vector<int>> around;
  for (size_t f = 0; f < c.Tris.size(); ++f)
    for (int v : c.Tris[f])
      around[v].push_back(static_cast<int>(f));
  for (const auto& va : around)
  {
    std::map<int, int> root;
    for (int f : va.second)
      root[f] = f;
    std::function<int(int)> find = [&](int x) { return root[x] == x ? x : root[x] = find(root[x]); };
    for (int f : va.second)
      for (int w : c.Tris[f])
        if (w != va.first)
          for (int g : edgeFaces[{ std::min(va.first, w), std::max(va.first, w) }])
            root[find(f)] = find(g);
    std::set<int> fans;
    for (int f : va.second)
      fans.insert(find(f));
    if (fans.size() > 1)
      c.NonManifoldPoints.insert(c.Points[va.first]);
  }
  c.Euler = static_cast<long long>(used.size()) - static_cast<long long>(edgeFaces.size()) +
    static_cast<long long>(c.Tris.size());
  std::vector<int> comp(c.Tris.size());
  std::iota(comp.begin(), comp.end(), 0);
  std::function<int(int)> find = [&](int x) { return comp[x] == x ? x : comp[x] = find(comp[x]); };
  for (const auto& e : edgeFaces)
    for (size_t i = 1; i < e.second.size(); ++i)
      comp[find(e.second[0])] = find(e.second[i]);
  for (size_t f = 0; f < c.Tris.size(); ++f)
    c.Components += find(static_cast<int>(f)) == static_cast<int>(f) ? 1 : 0;
  return c;
}

double smallestAngle(vtkPolyData* pd)
{
  double m = 180;
  for (const auto& t : trianglesOf(pd))
  {
    double p[3][3];
    for (int k = 0; k < 3; ++k)
      pd->GetPoint(t[k], p[k]);
    for (int k = 0; k < 3; ++k)
    {
      double u[3], v[3];
      for (int j = 0; j < 3; ++j)
      {
        u[j] = p[(k + 1) % 3][j] - p[k][j];
        v[j] = p[(k + 2) % 3][j] - p[k][j];
      }
      m = std::min(m, vtkMath::DegreesFromRadians(vtkMath::AngleBetweenVectors(u, v)));
    }
  }
  return m;
}

void remeshAndCheck(const std::string& what, const Soup& soup, double theta, bool mustReachTheta)
{
  auto input = soup.polyData();
  if (const char* dir = std::getenv("EBR_TEST_DUMP"))
  {
    std::string name = what;
    std::replace(name.begin(), name.end(), ' ', '_');
    std::replace(name.begin(), name.end(), ',', '_');
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetFileName((std::string(dir) + "/" + name + ".vtp").c_str());
    w->SetInputData(input);
    w->Write();
  }
  const Complex in = complexOf(input);
  CHECK_MSG(!in.NonManifoldEdges.empty() || !in.NonManifoldPoints.empty(), what + ": the case is manifold");

  auto f = vtkSmartPointer<vtkErrorBoundedRemesh>::New();
  Log log;
  log.watch(f);
  f->SetMinimumAngle(theta);
  f->SetInputData(input);
  f->Update();
  vtkPolyData* out = f->GetOutput();
  CHECK_MSG(log.Errors.empty(), what + ": " + (log.Errors.empty() ? "" : log.Errors[0]));
  CHECK_MSG(log.mentions(log.Warnings, "not manifold"), what + ": no warning");
  CHECK_MSG(out->GetNumberOfPolys() > 0, what);
  if (out->GetNumberOfPolys() == 0)
    return;
  const Complex o = complexOf(out);
  CHECK_MSG(o.NonManifoldEdges == in.NonManifoldEdges,
    what + ": non-manifold edges " + std::to_string(in.NonManifoldEdges.size()) + " -> " +
      std::to_string(o.NonManifoldEdges.size()) + " (or moved)");
  CHECK_MSG(o.NonManifoldPoints == in.NonManifoldPoints,
    what + ": non-manifold points " + std::to_string(in.NonManifoldPoints.size()) + " -> " +
      std::to_string(o.NonManifoldPoints.size()) + " (or moved)");
  CHECK_MSG(o.Tris.size() == trianglesOf(out).size(), what + ": a triangle repeats another's corners");
  CHECK_MSG(o.Euler == in.Euler, what + ": Euler characteristic " + std::to_string(in.Euler) + " -> " +
      std::to_string(o.Euler));
  CHECK_MSG(o.Components == in.Components, what + ": components " + std::to_string(in.Components) + " -> " +
      std::to_string(o.Components));
  CHECK_MSG(static_cast<size_t>(field(out, "NonManifoldEdges")) == in.NonManifoldEdges.size(), what);
  CHECK_MSG(static_cast<size_t>(field(out, "NonManifoldPoints")) == in.NonManifoldPoints.size(), what);
  const double delta = boundOf(f, input);
  const double d1 = sampledDistance(out, input, 6), d2 = sampledDistance(input, out, 6);
  CHECK_MSG(d1 <= delta * (1 + 1e-9) && d2 <= delta * (1 + 1e-9),
    what + ": sampled distance " + std::to_string(d1 / delta) + " / " + std::to_string(d2 / delta) +
      " of the bound");
  const double a = smallestAngle(out);
  if (mustReachTheta)
    CHECK_MSG(a >= theta - 1e-9, what + ": smallest angle " + std::to_string(a));
  CHECK_MSG(f->GetReachedMinimumAngle() == (a >= theta - 1e-9), what);
  CHECK_MSG(foldedFaces(out, input) == 0, what + ": " + std::to_string(foldedFaces(out, input)) + " folded faces");

  // refused on request, with the numbers
  auto g = vtkSmartPointer<vtkErrorBoundedRemesh>::New();
  Log log2;
  log2.watch(g);
  g->RefuseNonManifoldInputOn();
  g->SetInputData(input);
  g->Update();
  CHECK_MSG(log2.mentions(log2.Errors, "non-manifold"), what);
  CHECK_MSG(g->GetOutput()->GetNumberOfPolys() == 0, what);
}
} // namespace

// Each case at 30 degrees (reached) and at 35 (reached or said not to be).
void remeshAndCheck(const std::string& what, const Soup& soup)
{
  remeshAndCheck(what + ", 30 degrees", soup, 30, true);
  remeshAndCheck(what + ", 35 degrees", soup, 35, false);
}

TEST_CASE(BooksOfSheets)
{
  for (unsigned seed = 1; seed <= 3; ++seed)
  {
    remeshAndCheck("book of 3, seed " + std::to_string(seed), book(3, 4.2, 12, 6, seed));
    remeshAndCheck("book of 4, seed " + std::to_string(seed), book(4, 6.28318, 10, 5, seed));
  }
}

TEST_CASE(FinOnASheet)
{
  for (unsigned seed = 1; seed <= 3; ++seed)
    remeshAndCheck("fin, seed " + std::to_string(seed), fin(10, seed));
}

TEST_CASE(MembraneInASphere)
{
  for (unsigned seed = 1; seed <= 2; ++seed)
    remeshAndCheck("membrane, seed " + std::to_string(seed), membrane(24, seed));
}

TEST_CASE(BoxesTouchingAlongAnEdge)
{
  for (unsigned seed = 1; seed <= 3; ++seed)
    remeshAndCheck("touching boxes, seed " + std::to_string(seed), touchingBoxes(2 + seed, seed));
}

TEST_CASE(SpheresPinchedAtAPoint)
{
  for (unsigned seed = 1; seed <= 2; ++seed)
    remeshAndCheck("pinched spheres, seed " + std::to_string(seed), pinchedSpheres(10, seed));
}

int main(int argc, char* argv[])
{
  return testing_ebr::runAll(argc, argv);
}
