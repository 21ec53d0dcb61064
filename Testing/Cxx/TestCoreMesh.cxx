// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the half-edge mesh (no VTK): construction, each operator on small hand-built meshes,
// connectivity validated after every operation, topology invariants across long operation sequences.
#include "TestHarness.h"
#include "TestMeshes.h"

#include "ebrMesh.h"

#include <cstdint>

using namespace testmeshes;
using ebr::Mesh;

namespace
{
Mesh build(const Soup& s)
{
  Mesh m;
  auto rep = m.fromTriangles(s.P, s.T);
  CHECK_MSG(rep.ok, rep.message);
  CHECK_MSG(m.validate().empty(), m.validate());
  return m;
}

// deterministic pseudo-random numbers (no time seeds)
struct Lcg
{
  uint64_t S;
  explicit Lcg(uint64_t s)
    : S(s)
  {
  }
  uint32_t next()
  {
    S = S * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<uint32_t>(S >> 33);
  }
};
} // namespace

TEST_CASE(BuildClosedAndOpenMeshes)
{
  Mesh t = build(tetrahedron());
  CHECK(t.numVertices() == 4 && t.numFaces() == 4 && t.numEdges() == 6);
  CHECK(eulerCharacteristic(t) == 2);
  CHECK(boundaryLoops(t) == 0);
  Mesh o = build(octahedron());
  CHECK(eulerCharacteristic(o) == 2);
  for (int v = 0; v < o.vertexCapacity(); ++v)
    CHECK(o.valence(v) == 4 && !o.isBoundaryVertex(v));
  Mesh g = build(grid(3, 2));
  CHECK(g.numVertices() == 12 && g.numFaces() == 12);
  CHECK(eulerCharacteristic(g) == 1);
  CHECK(boundaryLoops(g) == 1);
  CHECK(g.isBoundaryVertex(0) && !g.isBoundaryVertex(5));
  Mesh s = build(icosphere(2));
  CHECK(eulerCharacteristic(s) == 2 && s.numFaces() == 320);
}

TEST_CASE(RejectsNonManifoldInput)
{
  // three faces on the edge (0, 1)
  Soup fin = { { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1) },
    { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } } };
  Mesh m;
  auto rep = m.fromTriangles(fin.P, fin.T);
  CHECK(!rep.ok);
  CHECK(rep.nonManifoldEdges == 1);
  CHECK(rep.message.find("non-manifold edge") != std::string::npos);
  CHECK(rep.exampleEdge[0] == 0 && rep.exampleEdge[1] == 1);
  // two triangles touching at one point (a bow tie)
  Soup bow = { { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(-1, 0, 0), Vec3(-1, -1, 0) },
    { { 0, 1, 2 }, { 0, 3, 4 } } };
  rep = m.fromTriangles(bow.P, bow.T);
  CHECK(!rep.ok);
  CHECK(rep.nonManifoldVertices == 1 && rep.exampleVertex == 0);
  CHECK(rep.message.find("non-manifold vertex") != std::string::npos);
}

TEST_CASE(CutsNonManifoldInputIntoSheets)
{
  // a fin on a 4 x 2 grid: the fin's face stands on the grid's middle edge (1, 1)-(2, 1), points 6-7
  Soup g = grid(4, 2);
  g.P.push_back(Vec3(1.5, 1, 1));
  const int apex = static_cast<int>(g.P.size()) - 1;
  g.T.push_back({ 6, 7, apex });
  Mesh m;
  auto rep = m.fromTriangles(g.P, g.T, Mesh::NonManifold::Cut);
  CHECK(rep.ok);
  CHECK(rep.nonManifoldEdges == 1 && rep.nonManifoldVertices == 0);
  CHECK(m.validate().empty());
  CHECK(m.numFaces() == static_cast<int>(g.T.size()));
  // the sheet keeps the edge as an interior one, the fin has its own copies of its ends
  int copies6 = 0, copies7 = 0, gluedEdges = 0;
  for (int v = 0; v < m.vertexCapacity(); ++v)
  {
    copies6 += m.originalVertex(v) == 6;
    copies7 += m.originalVertex(v) == 7;
    if (m.originalVertex(v) == 6 || m.originalVertex(v) == 7)
      CHECK(m.isLocked(v));
    else
      CHECK(!m.isLocked(v));
  }
  CHECK(copies6 == 2 && copies7 == 2);
  for (int e = 0; e < m.edgeCapacity(); ++e)
    if (m.isGluedEdge(e))
    {
      ++gluedEdges;
      CHECK(!m.isFlipOk(e)); // the sheet's interior copy of the edge stays
    }
  CHECK(gluedEdges == 2); // the sheet's and the fin's copies of the edge (6, 7)
  // locked copies are never removed by a collapse
  for (int h = 0; h < m.halfedgeCapacity(); ++h)
    if (m.isLocked(m.from(h)))
      CHECK(!m.isCollapseOk(h));
  // a bow tie: two fans at one point, two locked copies
  Soup bow = { { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(-1, 0, 0), Vec3(-1, -1, 0) },
    { { 0, 1, 2 }, { 0, 3, 4 } } };
  rep = m.fromTriangles(bow.P, bow.T, Mesh::NonManifold::Cut);
  CHECK(rep.ok && rep.nonManifoldVertices == 1 && rep.nonManifoldEdges == 0);
  CHECK(m.validate().empty() && m.numVertices() == 6);
  for (int v = 0; v < m.vertexCapacity(); ++v)
    CHECK(m.isLocked(v) == (m.originalVertex(v) == 0));
  // the edge ends of a non-manifold edge are not pinched points: a book of three pages
  Soup book = { { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1, 0), Vec3(0.5, -1, 0), Vec3(0.5, 0, 1) },
    { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } } };
  rep = m.fromTriangles(book.P, book.T, Mesh::NonManifold::Cut);
  CHECK(rep.ok && rep.nonManifoldEdges == 1 && rep.nonManifoldVertices == 0);
  CHECK(m.validate().empty());
}

TEST_CASE(RejectsTrianglesWithoutTheirPoints)
{
  Mesh m;
  Soup s = tetrahedron();
  for (int bad : { -1, static_cast<int>(s.P.size()) })
  {
    Soup b = s;
    b.T[2][1] = bad;
    auto rep = m.fromTriangles(b.P, b.T);
    CHECK(!rep.ok);
    CHECK(rep.message.find("does not exist") != std::string::npos);
  }
}

TEST_CASE(SortByLeadingKeyIsStdSort)
{
  // the counting sort on the first component gives std::sort's order, duplicates included
  std::vector<std::array<int, 3>> v;
  unsigned r = 12345;
  auto next = [&](int n) {
    r = r * 1103515245u + 12345u;
    return static_cast<int>((r >> 8) % static_cast<unsigned>(n));
  };
  for (int i = 0; i < 5000; ++i)
    v.push_back({ next(97), next(13), next(5) });
  auto a = v, b = v;
  std::sort(a.begin(), a.end());
  ebr::sortByLeadingKey(b, 97, [](const std::array<int, 3>& x) { return x[0]; });
  CHECK(a == b);
  // (with far more keys than entries it falls back to std::sort: the same order)
  auto c = v;
  ebr::sortByLeadingKey(c, 1000000, [](const std::array<int, 3>& x) { return x[0]; });
  CHECK(a == c);
  std::vector<std::array<int, 3>> empty;
  ebr::sortByLeadingKey(empty, 0, [](const std::array<int, 3>& x) { return x[0]; });
  CHECK(empty.empty());
}

TEST_CASE(ReorientsInconsistentFaces)
{
  Soup s = octahedron();
  std::swap(s.T[3][0], s.T[3][1]);
  std::swap(s.T[6][1], s.T[6][2]);
  Mesh m;
  auto rep = m.fromTriangles(s.P, s.T);
  CHECK(rep.ok);
  CHECK(rep.reorientedFaces == 2);
  CHECK(rep.seamEdges == 0);
  CHECK(m.validate().empty());
}

TEST_CASE(ReorientationKeepsTheMajorityOrientation)
{
  // only face 0, the seed of the breadth-first pass, is reversed: the other seven faces decide
  const Soup ref = octahedron();
  Soup s = ref;
  std::swap(s.T[0][1], s.T[0][2]);
  Mesh m;
  auto rep = m.fromTriangles(s.P, s.T);
  CHECK(rep.ok);
  CHECK(rep.reorientedFaces == 1);
  CHECK(m.validate().empty());
  bool asReference = true;
  for (int f = 0; f < m.faceCapacity(); ++f)
  {
    const auto v = m.faceVertices(f);
    bool rotation = false;
    for (int k = 0; k < 3; ++k)
      rotation |= v[0] == ref.T[f][k] && v[1] == ref.T[f][(k + 1) % 3] && v[2] == ref.T[f][(k + 2) % 3];
    asReference &= rotation;
  }
  CHECK_MSG(asReference, "a face does not have the orientation of the majority");
}

TEST_CASE(NonOrientableSurfaceGetsALockedSeam)
{
  Soup s = moebius(12);
  Mesh m;
  auto rep = m.fromTriangles(s.P, s.T);
  CHECK_MSG(rep.ok, rep.message);
  CHECK(rep.seamEdges >= 1);
  CHECK_MSG(m.validate().empty(), m.validate());
  int locked = 0;
  for (int v = 0; v < m.vertexCapacity(); ++v)
    locked += m.isLocked(v) ? 1 : 0;
  CHECK(locked >= 2);
  // copies map back to input ids
  for (int v = 0; v < m.vertexCapacity(); ++v)
    CHECK(m.originalVertex(v) >= 0 && m.originalVertex(v) < static_cast<int>(s.P.size()));
}

TEST_CASE(FlipEveryFlippableEdgeTwice)
{
  Mesh m = build(grid(4, 4));
  for (int e = 0; e < m.edgeCapacity(); ++e)
  {
    if (!m.isFlipOk(e))
      continue;
    const int a = m.from(2 * e), b = m.to(2 * e);
    m.flip(e);
    CHECK_MSG(m.validate().empty(), m.validate());
    CHECK(m.findHalfedge(a, b) == ebr::Invalid);
    // a flipped edge can be flipped back: the diagonal returns
    if (m.isFlipOk(e))
    {
      m.flip(e);
      CHECK_MSG(m.validate().empty(), m.validate());
      CHECK(m.findHalfedge(a, b) != ebr::Invalid);
    }
  }
  CHECK(eulerCharacteristic(m) == 1);
  // boundary edges never flip
  for (int e = 0; e < m.edgeCapacity(); ++e)
    if (m.isBoundaryEdge(e))
      CHECK(!m.isFlipOk(e));
  // a tetrahedron has no flippable edge (the flip would create an existing edge)
  Mesh t = build(tetrahedron());
  for (int e = 0; e < t.edgeCapacity(); ++e)
    CHECK(!t.isFlipOk(e));
}

TEST_CASE(SplitInteriorAndBoundaryEdges)
{
  Mesh m = build(grid(2, 2));
  int interior = ebr::Invalid, boundary = ebr::Invalid;
  for (int e = 0; e < m.edgeCapacity(); ++e)
  {
    if (m.isBoundaryEdge(e) && boundary == ebr::Invalid)
      boundary = e;
    if (!m.isBoundaryEdge(e) && interior == ebr::Invalid)
      interior = e;
  }
  int v0 = m.numVertices(), f0 = m.numFaces(), e0 = m.numEdges();
  Vec3 mid = 0.5 * (m.position(m.from(2 * interior)) + m.position(m.to(2 * interior)));
  int v = m.split(interior, mid);
  CHECK_MSG(m.validate().empty(), m.validate());
  CHECK(m.numVertices() == v0 + 1 && m.numFaces() == f0 + 2 && m.numEdges() == e0 + 3);
  CHECK(m.valence(v) == 4 && !m.isBoundaryVertex(v));
  CHECK(m.lastNewFaces().size() == 2);
  v0 = m.numVertices();
  f0 = m.numFaces();
  e0 = m.numEdges();
  mid = 0.5 * (m.position(m.from(2 * boundary)) + m.position(m.to(2 * boundary)));
  v = m.split(boundary, mid);
  CHECK_MSG(m.validate().empty(), m.validate());
  CHECK(m.numVertices() == v0 + 1 && m.numFaces() == f0 + 1 && m.numEdges() == e0 + 2);
  CHECK(m.valence(v) == 3 && m.isBoundaryVertex(v));
  CHECK(eulerCharacteristic(m) == 1 && boundaryLoops(m) == 1);
}

TEST_CASE(CollapseRefusesWhatWouldChangeTopology)
{
  // every edge of a tetrahedron: the result would not be a surface
  Mesh t = build(tetrahedron());
  for (int h = 0; h < t.halfedgeCapacity(); ++h)
    CHECK(!t.isCollapseOk(h));
  // an interior edge joining two boundary vertices would pinch the disc
  Mesh g = build(grid(1, 2)); // 2 x 3 vertices, the middle edge row is interior
  for (int h = 0; h < g.halfedgeCapacity(); ++h)
  {
    const int e = h >> 1;
    if (!g.isBoundaryEdge(e) && g.isBoundaryVertex(g.from(h)) && g.isBoundaryVertex(g.to(h)))
      CHECK(!g.isCollapseOk(h));
  }
  // a boundary loop of three edges (a single triangle) cannot shrink
  Soup tri = { { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0) }, { { 0, 1, 2 } } };
  Mesh one = build(tri);
  for (int h = 0; h < one.halfedgeCapacity(); ++h)
    CHECK(!one.isCollapseOk(h));
  // an octahedron edge: the link condition holds (common neighbours are exactly the two apexes)
  Mesh o = build(octahedron());
  int ok = 0;
  for (int h = 0; h < o.halfedgeCapacity(); ++h)
    ok += o.isCollapseOk(h) ? 1 : 0;
  CHECK(ok == 24); // all 12 edges, both directions: the result is a triangular bipyramid
}

TEST_CASE(CollapseSequenceKeepsTopology)
{
  Mesh m = build(icosphere(2));
  Lcg rng(7);
  int collapses = 0;
  for (int round = 0; round < 2000 && m.numVertices() > 6; ++round)
  {
    int h = static_cast<int>(rng.next() % m.halfedgeCapacity());
    if (m.isDeletedEdge(h >> 1) || !m.isCollapseOk(h))
      continue;
    const int keep = m.to(h);
    m.collapse(h);
    ++collapses;
    CHECK(!m.isDeletedVertex(keep));
    std::string err = m.validate();
    CHECK_MSG(err.empty(), err);
    if (!err.empty())
      break;
    CHECK(eulerCharacteristic(m) == 2);
  }
  CHECK(collapses > 100);
  CHECK(m.numVertices() >= 4);

  Mesh g = build(grid(6, 6));
  int gc = 0;
  for (int round = 0; round < 3000 && g.numVertices() > 5; ++round)
  {
    int h = static_cast<int>(rng.next() % g.halfedgeCapacity());
    if (g.isDeletedEdge(h >> 1) || !g.isCollapseOk(h))
      continue;
    g.collapse(h);
    ++gc;
    std::string err = g.validate();
    CHECK_MSG(err.empty(), err);
    if (!err.empty())
      break;
    CHECK(eulerCharacteristic(g) == 1);
    CHECK(boundaryLoops(g) == 1);
  }
  CHECK(gc > 20);
}

TEST_CASE(MixedOperationsStayValid)
{
  Mesh m = build(icosphere(1));
  Lcg rng(12345);
  int ops[3] = { 0, 0, 0 };
  for (int round = 0; round < 3000; ++round)
  {
    const int kind = static_cast<int>(rng.next() % 3);
    const int e = static_cast<int>(rng.next() % m.edgeCapacity());
    if (m.isDeletedEdge(e))
      continue;
    if (kind == 0 && m.numVertices() < 400)
    {
      Vec3 mid = 0.5 * (m.position(m.from(2 * e)) + m.position(m.to(2 * e)));
      m.split(e, mid.normalized());
    }
    else if (kind == 1 && m.isFlipOk(e))
      m.flip(e);
    else if (kind == 2 && m.numVertices() > 8 && m.isCollapseOk(2 * e))
      m.collapse(2 * e);
    else
      continue;
    ++ops[kind];
    std::string err = m.validate();
    CHECK_MSG(err.empty(), err);
    if (!err.empty())
      break;
    CHECK(eulerCharacteristic(m) == 2);
  }
  CHECK(ops[0] > 50 && ops[1] > 50 && ops[2] > 50);
}

int main(int argc, char* argv[])
{
  return testing_ebr::runAll(argc, argv);
}
