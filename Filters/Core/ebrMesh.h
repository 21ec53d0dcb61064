// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebrMesh.h
 * @brief Compact half-edge triangle mesh used by the error-bounded remesher (no VTK).
 *
 * Storage (pmp-library style): halfedges live in pairs, the twin of `h` is `h ^ 1` and its edge is
 * `h >> 1`. A halfedge stores the vertex it points to, the next and previous halfedge of its loop and
 * its face (`Invalid` on a boundary). Every vertex stores one outgoing halfedge; for a boundary vertex it
 * is the outgoing *boundary* halfedge, so `isBoundary(v)` is O(1).
 *
 * Deleted elements are tombstones (`isDeleted*`), ids are never reused during a run; faces are
 * append-only so that a face id together with its version identifies one geometric triangle.
 *
 * Invariants (checked by validate()):
 *  - next/prev are inverse, twins point at each other's origin, loops of faces have length 3;
 *  - the outgoing halfedge of a vertex starts at it and is a boundary one if the vertex has any;
 *  - every vertex is manifold: rotating around it visits all of its outgoing halfedges;
 *  - no two edges join the same pair of vertices and no face repeats a vertex.
 */
#ifndef ebrMesh_h
#define ebrMesh_h

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry> // cross products

namespace ebr
{
/**
 * Sorts v into the order std::sort gives it (operator<), for elements whose order compares
 * key(e), an integer in [0, n), first: a counting sort on the key, then each key's run sorted on its
 * own. The runs are a vertex's few corners or edges, so this is linear in practice where std::sort
 * of the hundreds of thousands of edge uses of a large input was most of building the mesh.
 */
template <class T, class Key>
void sortByLeadingKey(std::vector<T>& v, int n, Key key)
{
  if (static_cast<size_t>(n) > 4 * v.size())
  {
    // (far more keys than entries, e.g. an input with many unused points: the buckets would cost
    // more than they save)
    std::sort(v.begin(), v.end());
    return;
  }
  std::vector<int> start(static_cast<size_t>(n) + 1, 0);
  for (const T& e : v)
    ++start[key(e) + 1];
  for (int i = 0; i < n; ++i)
    start[i + 1] += start[i];
  std::vector<T> out(v.size());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (const T& e : v)
      out[fill[key(e)]++] = e;
  }
  for (int i = 0; i < n; ++i)
    if (start[i + 1] - start[i] > 1)
      std::sort(out.begin() + start[i], out.begin() + start[i + 1]);
  v.swap(out);
}

using Vec3 = Eigen::Vector3d;
constexpr int Invalid = -1;

class Mesh
{
public:
  // ---- construction ----------------------------------------------------------------------------
  /// Result of fromTriangles(); `ok == false` leaves the mesh empty and says why in `message`.
  struct BuildReport
  {
    bool ok = true;
    std::string message;
    int nonManifoldEdges = 0;   ///< edges with more than two incident faces
    int nonManifoldVertices = 0; ///< points whose faces form more than one fan, even joined across non-manifold edges
    int exampleEdge[2] = { Invalid, Invalid };
    int exampleVertex = Invalid;
    int seamEdges = 0;           ///< edges where no consistent orientation exists (non-orientable)
    int reorientedFaces = 0;     ///< input faces whose orientation was reversed to be consistent
    int degenerateFaces = 0;     ///< faces with a repeated vertex index, dropped
  };

  /**
   * Builds the mesh from an indexed triangle list. Faces are re-oriented consistently per component
   * (breadth first from the lowest face id), keeping the orientation most of its faces have (the
   * lowest face's on a tie). Where that is impossible (a non-orientable surface) the
   * offending edges become "seams": the surface is cut there, the vertices on the cut are duplicated and
   * marked locked, and `originalVertex()` maps every copy back to its input id so the output can be
   * glued back together.
   *
   * Non-manifold edges and vertices make the build fail with NonManifold::Refuse. With
   * NonManifold::Cut the surface is cut the same way there: no two faces of an edge with more than
   * two are neighbours across it, each fan around a point is a vertex of its own, and the vertices on
   * a cut are locked copies. Faces of such an edge that still share both of its ends after the cut
   * (a fin on a sheet: the sheet's two faces) keep it as an interior edge; isGluedEdge() tells the
   * operators not to flip or split it, so that glued back the output has the input's non-manifold
   * edges and vertices.
   */
  enum class NonManifold
  {
    Refuse,
    Cut
  };
  BuildReport fromTriangles(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& tris,
    NonManifold nonManifold = NonManifold::Refuse);

  // ---- sizes and status ------------------------------------------------------------------------
  int vertexCapacity() const { return static_cast<int>(VPos.size()); }
  int faceCapacity() const { return static_cast<int>(FHalfedge.size()); }
  int halfedgeCapacity() const { return static_cast<int>(HTo.size()); }
  int edgeCapacity() const { return halfedgeCapacity() / 2; }
  int numVertices() const { return NumV; }
  int numFaces() const { return NumF; }
  int numEdges() const { return NumE; }

  bool isDeletedVertex(int v) const { return VDeleted[v] != 0; }
  bool isDeletedFace(int f) const { return FDeleted[f] != 0; }
  bool isDeletedEdge(int e) const { return EDeleted[e] != 0; }

  // ---- connectivity ----------------------------------------------------------------------------
  static int twin(int h) { return h ^ 1; }
  static int edge(int h) { return h >> 1; }
  static int edgeHalfedge(int e, int i = 0) { return 2 * e + i; }
  int to(int h) const { return HTo[h]; }
  int from(int h) const { return HTo[h ^ 1]; }
  int next(int h) const { return HNext[h]; }
  int prev(int h) const { return HPrev[h]; }
  int face(int h) const { return HFace[h]; }
  int halfedge(int v) const { return VOut[v]; }
  int faceHalfedge(int f) const { return FHalfedge[f]; }
  bool isBoundaryHalfedge(int h) const { return HFace[h] == Invalid; }
  bool isBoundaryEdge(int e) const { return HFace[2 * e] == Invalid || HFace[2 * e + 1] == Invalid; }
  bool isBoundaryVertex(int v) const { return VOut[v] != Invalid && HFace[VOut[v]] == Invalid; }
  bool isIsolated(int v) const { return VOut[v] == Invalid; }
  /// Next outgoing halfedge around from(h); cycles through all of them, the boundary one included.
  int rotate(int h) const { return HPrev[h] ^ 1; }
  std::array<int, 3> faceVertices(int f) const
  {
    const int h = FHalfedge[f];
    return { HTo[HPrev[h]], HTo[h], HTo[HNext[h]] };
  }
  std::array<int, 3> faceHalfedges(int f) const
  {
    const int h = FHalfedge[f];
    return { h, HNext[h], HNext[HNext[h]] };
  }
  int valence(int v) const;
  /// Outgoing halfedges of v, starting at halfedge(v).
  void outgoing(int v, std::vector<int>& out) const;
  /// Faces around v (no boundary entries).
  void vertexFaces(int v, std::vector<int>& out) const;
  /// Halfedge from a to b, or Invalid.
  int findHalfedge(int a, int b) const;
  /// Length (number of edges) of the boundary loop containing boundary halfedge h.
  int boundaryLoopLength(int h, int limit) const;

  // ---- geometry and flags ----------------------------------------------------------------------
  const Vec3& position(int v) const { return VPos[v]; }
  void setPosition(int v, const Vec3& p) { VPos[v] = p; }
  bool isLocked(int v) const { return VLocked[v] != 0; }
  void setLocked(int v, bool l) { VLocked[v] = l ? 1 : 0; }
  int originalVertex(int v) const { return VOrig[v]; }
  /// Seam copies of one input vertex form a ring: the next copy (v itself when it has none).
  int nextCopy(int v) const { return VCopy[v]; }
  /// True if a and b are one vertex of the surface with its seams glued back (a == b, or two copies).
  bool sameSurfaceVertex(int a, int b) const { return a == b || (VCopy[a] != a && VOrig[a] == VOrig[b]); }
  /**
   * True if edge e joins two locked copies whose glued points are joined by another edge as well:
   * one of the several sheets of a non-manifold edge. Flipping or splitting it would change the
   * glued surface's non-manifold edges, so the operators leave it alone.
   */
  bool isGluedEdge(int e) const;
  /// True if a face has corners that are copies of a, b and c (all three with copies): glued back,
  /// a new face (a, b, c) would repeat it. isCollapseOk() and isFlipOk() refuse to make one.
  bool gluedFaceExists(int a, int b, int c) const;
  /**
   * Feature edges (the creases of the feature-preserving mode) and the input crease line each one
   * stands for: a polyline of input points from its first vertex's anchor to its second's (a
   * vertex on the input line is its own anchor). Marking an edge locks its vertices: a feature
   * vertex never moves, isFlipOk() refuses a feature edge. A *chain* vertex (on exactly two feature
   * edges, where the line does not turn: setChainVertex()) may be removed by collapsing one of its
   * feature edges, which joins its two lines (featureChainAfterCollapse()); a corner never is.
   * split() divides a feature edge and its line (featureSplitLines()); the new vertex is a chain
   * vertex. Stored by vertex pairs, which only these two operators change.
   */
  void markFeatureEdge(int e);
  bool isFeatureEdge(int e) const { return isFeaturePair(HTo[2 * e], HTo[2 * e + 1]); }
  bool isFeaturePair(int a, int b) const
  {
    return !Features.empty() && Features.count(vertexPairKey(a, b)) != 0;
  }
  int numFeatureEdges() const { return static_cast<int>(Features.size()); }
  /// The feature edges as vertex pairs (smaller id first), sorted.
  std::vector<std::array<int, 2>> featureEdges() const;
  /// The input line of feature edge (a, b), from a's anchor to b's.
  std::vector<Vec3> featureLine(int a, int b) const;
  void setChainVertex(int v);
  bool isChainVertex(int v) const { return v < static_cast<int>(VChain.size()) && VChain[v] != 0; }
  /// For the collapse of h = (v0 -> v1) along a feature edge, v0 a chain vertex: v0's other
  /// feature neighbour (`far`) and the input line of the edge (v1, far) the collapse makes, from
  /// v1's anchor. False if h is no such collapse, or (v1, far) is a feature edge already.
  bool featureChainAfterCollapse(int h, int& far, std::vector<Vec3>& line) const;
  /// The input lines of the halves (a, m) and (m, b) of feature edge e = (a -> b, its halfedge 2e)
  /// split at `mid`: m's anchor is the point of the line closest to mid (mid itself where the
  /// edge lies on its line), where the line is cut in two.
  void featureSplitLines(int e, const Vec3& mid, std::vector<Vec3>& toMid, std::vector<Vec3>& fromMid) const;
  int faceVersion(int f) const { return FVersion[f]; }
  void touchFace(int f) { ++FVersion[f]; }

  // ---- local operators: query / act pairs ------------------------------------------------------
  /**
   * Topological test for collapsing h = (v0 -> v1), removing v0 and keeping v1 (link condition, no
   * boundary pinching, no valence-2 vertex, boundary loops keep at least three edges). Geometry is the
   * caller's business. Locked vertices may be kept but never removed. The link condition holds on the
   * glued surface too: seam copies of one vertex count as that vertex.
   */
  bool isCollapseOk(int h) const;
  /**
   * Collapses h = (v0 -> v1): v0 and the edge are deleted, the one or two faces of the edge vanish.
   *
   *          vl                      vl
   *         /  \                     |
   *        / fl \                    |
   *      v0 ---h-> v1      ==>       v1
   *        \ fr /                    |
   *         \  /                     |
   *          vr                      vr
   */
  void collapse(int h);

  /// True if interior edge e can be flipped: two faces, distinct apexes, no existing apex edge (seam
  /// copies count as one vertex).
  bool isFlipOk(int e) const;
  /**
   * Flips edge e, turning (va, vb | vc left, vd right) into (vc, vd). The two faces keep their ids.
   *
   *        vc                  vc
   *       /  \                / | \
   *     va -- vb     ==>    va  |  vb
   *       \  /                \ | /
   *        vd                  vd
   */
  void flip(int e);

  /**
   * Splits edge e at p, adding one vertex and one edge to each incident face (two or four faces
   * result). Returns the new vertex. Faces of the edge keep their ids; new faces are appended.
   *
   *        vc                  vc
   *       /  \                / | \
   *     va -- vb     ==>    va--v--vb
   *       \  /                \ | /
   *        vd                  vd
   */
  int split(int e, const Vec3& p);

  /// Checks every invariant listed above; returns an empty string or a precise message.
  std::string validate() const;

  /// Faces created by the last split (new ids), for the caller's bookkeeping.
  const std::vector<int>& lastNewFaces() const { return LastNewFaces; }

private:
  // the steps of fromTriangles() that make the mesh (ebrMeshBuild.cxx)
  template <class Copies>
  std::vector<int> buildVertices(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& tris,
    Copies& copies, const std::vector<uint8_t>& cut);
  bool buildHalfedges(
    const std::vector<std::array<int, 3>>& tris, const std::vector<int>& cornerVertex, BuildReport& rep);
  void linkBoundaries();
  int newVertex(const Vec3& p, int orig);
  int newEdge(int a, int b);
  int newFace();
  void link(int h, int n)
  {
    HNext[h] = n;
    HPrev[n] = h;
  }
  void adjustOutgoing(int v);
  /// Is there an edge between a copy of a and a copy of b?
  bool surfaceNeighbours(int a, int b) const;
  void removeLoop(int h);

  std::vector<Vec3> VPos;
  std::vector<int> VOut, VOrig, VCopy;
  std::vector<uint8_t> VDeleted, VLocked;
  std::vector<int> HTo, HNext, HPrev, HFace;
  std::vector<uint8_t> EDeleted;
  std::vector<int> FHalfedge, FVersion;
  std::vector<uint8_t> FDeleted;
  std::vector<int> LastNewFaces;
  static uint64_t vertexPairKey(int a, int b)
  {
    const uint32_t lo = static_cast<uint32_t>(std::min(a, b)), hi = static_cast<uint32_t>(std::max(a, b));
    return (static_cast<uint64_t>(lo) << 32) | hi;
  }
  // feature edges by vertexPairKey(), each with its input line from the smaller vertex id's anchor
  std::unordered_map<uint64_t, std::vector<Vec3>> Features;
  std::vector<uint8_t> VChain; // chain vertices (isChainVertex()), sized lazily
  void setFeatureLine(int a, int b, std::vector<Vec3> line); // line from a's anchor
  int NumV = 0, NumF = 0, NumE = 0;
};
/// Removes triangles that repeat a vertex index (they have no area); returns how many were removed.
/// Mesh::fromTriangles() leaves them out the same way and counts them (BuildReport::degenerateFaces).
int dropRepeatedVertexFaces(std::vector<std::array<int, 3>>& tris);
} // namespace ebr

#endif
