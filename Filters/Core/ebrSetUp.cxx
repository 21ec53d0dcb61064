// SPDX-License-Identifier: BSD-3-Clause
//
// Phase 1: the half-edge copy of the input and the input's own structures.
#include "ebrDriver.h"

#include <sstream>

namespace ebr
{
namespace detail
{
// ================================================================================================
// Phase 1: the half-edge copy of the input
// The input's own structures (setUp()): face adjacency, vertex -> faces, prepared triangles and
// their bounding spheres, the crossing grid's origin and extent.
void Remesher::indexInput()
{
  const int nt = static_cast<int>(InputTris.size());
  // input face adjacency across edges (manifold: at most one neighbour per edge)
  InAdj.assign(nt, { Invalid, Invalid, Invalid });
  {
    std::vector<std::array<int, 4>> uses;
    uses.reserve(3 * nt);
    for (int f = 0; f < nt; ++f)
      for (int k = 0; k < 3; ++k)
      {
        int a = InputTris[f][k], b = InputTris[f][(k + 1) % 3];
        uses.push_back({ std::min(a, b), std::max(a, b), f, k });
      }
    sortByLeadingKey(uses, static_cast<int>(InputPoints.size()), [](const std::array<int, 4>& u) { return u[0]; });
    for (size_t i = 0; i + 1 < uses.size(); ++i)
      if (uses[i][0] == uses[i + 1][0] && uses[i][1] == uses[i + 1][1])
      {
        InAdj[uses[i][2]][uses[i][3]] = uses[i + 1][2];
        InAdj[uses[i + 1][2]][uses[i + 1][3]] = uses[i][2];
      }
  }
  InVFStart.assign(InputPoints.size() + 1, 0);
  for (const auto& t : InputTris)
    for (int v : t)
      ++InVFStart[v + 1];
  for (size_t i = 0; i < InputPoints.size(); ++i)
    InVFStart[i + 1] += InVFStart[i];
  InVF.assign(InVFStart.back(), 0);
  {
    std::vector<int> fill(InVFStart.begin(), InVFStart.end() - 1);
    for (int f = 0; f < nt; ++f)
      for (int v : InputTris[f])
        InVF[fill[v]++] = f;
  }
  InTri.resize(nt);
  for (int f = 0; f < nt; ++f)
    InTri[f] = PreparedTriangle(InputPoints[InputTris[f][0]], InputPoints[InputTris[f][1]], InputPoints[InputTris[f][2]]);
  InCenter.resize(nt);
  InRadius.resize(nt);
  for (int f = 0; f < nt; ++f)
  {
    const Vec3 &a = InputPoints[InputTris[f][0]], &b = InputPoints[InputTris[f][1]], &c = InputPoints[InputTris[f][2]];
    InCenter[f] = (a + b + c) / 3.0;
    InRadius[f] = std::sqrt(std::max({ (a - InCenter[f]).squaredNorm(),
      (b - InCenter[f]).squaredNorm(), (c - InCenter[f]).squaredNorm() }));
  }
  if (nt > 0)
  {
    Vec3 lo = InputPoints[InputTris[0][0]], hi = lo;
    for (const auto& t : InputTris)
      for (int v : t)
      {
        lo = lo.cwiseMin(InputPoints[v]);
        hi = hi.cwiseMax(InputPoints[v]);
      }
    // (the crossing grid's cell follows the remesh's mean edge length: CrossingGrid::rebuild())
    Grid.setFrame(lo, (hi - lo).maxCoeff());
  }
}

bool Remesher::setUp()
{
  Theta = Opt.minAngle;
  // Certificates are made for a bound 0.1% below the user's: it absorbs floating-point rounding of
  // the certificate arithmetic many times over, and lets an independent checker working at 1e-6 of
  // the diagonal decide "within the bound" instead of "undecided".
  Delta = Opt.maxError * (1.0 - CertificationMargin);
  Statistics.inputFaces = static_cast<int>(InputTris.size());
  // The half-edge copy, the input's own structures and the query's (a locator) do not depend on
  // each other: three tasks, the longest first.
  Mesh::BuildReport rep;
  Lanes->run(3, [&](int j, int) {
    if (j == 0)
      rep = Remesh.fromTriangles(InputPoints, InputTris,
        Opt.refuseNonManifold ? Mesh::NonManifold::Refuse : Mesh::NonManifold::Cut);
    else if (j == 1)
      Query.prepare();
    else
      indexInput();
    return true;
  });
  if (!rep.ok)
  {
    Res.message = rep.message;
    return false;
  }
  // (the set-up of a large input takes seconds: report now and then, as the passes do; an abort
  // here is seen by them, and the output is then the surface as built)
  reportProgress(0.0);
  if (rep.degenerateFaces > 0)
  {
    Res.message = "input triangles repeat a vertex; call dropRepeatedVertexFaces() first";
    return false;
  }
  {
    // seam copies are one input vertex
    std::vector<int> orig;
    for (int v = 0; v < Remesh.vertexCapacity(); ++v)
      orig.push_back(Remesh.originalVertex(v));
    std::sort(orig.begin(), orig.end());
    Statistics.inputVertices = static_cast<int>(std::unique(orig.begin(), orig.end()) - orig.begin());
  }
  Statistics.seamEdges = rep.seamEdges;
  Statistics.nonManifoldEdges = rep.nonManifoldEdges;
  Statistics.nonManifoldVertices = rep.nonManifoldVertices;
  if (rep.nonManifoldEdges > 0 || rep.nonManifoldVertices > 0)
  {
    std::ostringstream w;
    w << "the surface is not manifold: " << rep.nonManifoldEdges
      << " edge(s) with more than two faces and " << rep.nonManifoldVertices
      << " pinched point(s); it was cut there, the cuts are kept fixed and glued back in the output"
         " (refuseNonManifold refuses such input)";
    Res.warnings.push_back(w.str());
  }
  Statistics.reorientedFaces = rep.reorientedFaces;
  markFeatures();
  {
    bool copies = false;
    for (int v = 0; v < Remesh.vertexCapacity() && !copies; ++v)
      copies = Remesh.nextCopy(v) != v;
    UseBatches = !copies;
  }
  if (rep.seamEdges > 0)
  {
    std::ostringstream w;
    w << "the surface is not orientable: " << rep.seamEdges
      << " edge(s) form a seam that is kept fixed; faces touching it are improved less";
    Res.warnings.push_back(w.str());
  }
  if (rep.reorientedFaces > 0)
  {
    std::ostringstream w;
    w << rep.reorientedFaces << " input face(s) were re-oriented to agree with their neighbours";
    Res.warnings.push_back(w.str());
  }
  const int nt = static_cast<int>(InputTris.size());
  // every mesh face is a copy of input face with the same id
  Certs.start(Remesh, nt);
  for (auto& x : BoundScratch)
    x.PatchStamp.assign(nt, 0);
  for (auto& x : DecideScratch)
    x.fit(Remesh.faceCapacity(), Remesh.vertexCapacity(), nt);
  Grid.rebuild(Remesh);
  reportProgress(0.0);
  InputContacts = countContacts();
  reportProgress(0.0);
  Statistics.inputMinAngle = nt > 0 ? meshMinAngle() : 0;
  MaxV = Opt.maxVertices > 0 ? Opt.maxVertices : 4 * Statistics.inputVertices + 1000;
  MaxOps = Opt.maxOperations > 0 ? Opt.maxOperations : 50LL * nt + 10000;
  return true;
}
// The feature-preserving mode (Options::featureAngle, featureEdges): mark the input's creases as
// feature edges of the mesh (which locks their vertices). Edges at seam or non-manifold copies are
// kept fixed anyway (locked copies) and are not marked: their splits stay refused.
void Remesher::markFeatures()
{
  if (!(Opt.featureAngle > 0) && Opt.featureEdges.empty())
    return;
  auto uncut = [&](int e) {
    const int a = Remesh.to(2 * e), b = Remesh.to(2 * e + 1);
    return Remesh.nextCopy(a) == a && Remesh.nextCopy(b) == b;
  };
  if (Opt.featureAngle > 0)
  {
    const double cosLimit = std::cos(Opt.featureAngle / RadToDeg);
    for (int e = 0; e < Remesh.edgeCapacity(); ++e)
    {
      if (Remesh.isDeletedEdge(e) || !uncut(e))
        continue;
      if (Remesh.isBoundaryEdge(e))
      {
        Remesh.markFeatureEdge(e);
        continue;
      }
      const Vec3 n1 = faceNormal(Remesh.face(2 * e)), n2 = faceNormal(Remesh.face(2 * e + 1));
      // (a face without a normal, of no area, makes no crease: its neighbours decide)
      if (n1.squaredNorm() > 0 && n2.squaredNorm() > 0 && n1.dot(n2) <= cosLimit)
        Remesh.markFeatureEdge(e);
    }
  }
  if (!Opt.featureEdges.empty())
  {
    std::vector<int> vertexOf(InputPoints.size(), Invalid);
    for (int v = 0; v < Remesh.vertexCapacity(); ++v)
      if (!Remesh.isDeletedVertex(v) && Remesh.originalVertex(v) >= 0)
        vertexOf[Remesh.originalVertex(v)] = v;
    for (const auto& ab : Opt.featureEdges)
    {
      const bool inRange = ab[0] >= 0 && ab[1] >= 0 && ab[0] < static_cast<int>(vertexOf.size()) &&
        ab[1] < static_cast<int>(vertexOf.size());
      const int h = inRange && vertexOf[ab[0]] != Invalid && vertexOf[ab[1]] != Invalid
        ? Remesh.findHalfedge(vertexOf[ab[0]], vertexOf[ab[1]])
        : Invalid;
      if (h == Invalid || !uncut(Mesh::edge(h)))
      {
        ++Statistics.ignoredFeatureEdges;
        continue;
      }
      Remesh.markFeatureEdge(Mesh::edge(h));
    }
  }
  Statistics.featureEdges = Remesh.numFeatureEdges();
  // Chain vertices: on exactly two feature edges, where the line turns by less than the feature
  // angle (45 degrees for lines given only by featureEdges). The others are corners: where three or
  // more creases meet, where one ends, or where it turns sharply. Corners never move or go.
  std::vector<std::vector<int>> around(Remesh.vertexCapacity());
  for (const auto& ab : Remesh.featureEdges())
  {
    around[ab[0]].push_back(ab[1]);
    around[ab[1]].push_back(ab[0]);
  }
  const double turnCos = std::cos((Opt.featureAngle > 0 ? Opt.featureAngle : 45.0) / RadToDeg);
  for (int v = 0; v < Remesh.vertexCapacity(); ++v)
  {
    if (around[v].size() != 2)
      continue;
    const Vec3 in = Remesh.position(v) - Remesh.position(around[v][0]);
    const Vec3 out = Remesh.position(around[v][1]) - Remesh.position(v);
    const double l = in.norm() * out.norm();
    if (l > 0 && in.dot(out) >= turnCos * l)
      Remesh.setChainVertex(v);
  }
}
} // namespace detail
} // namespace ebr
