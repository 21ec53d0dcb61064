// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebrRemesher.h
 * @brief Error-bounded minimal-angle remeshing (Hu et al., "Error-bounded surface remeshing with
 *        minimal angle elimination", SIGGRAPH 2016 poster; TVCG 2017), VTK-free core.
 *
 * One entry point, remesh(), with an Options and a Stats struct. Given a 2-manifold triangle surface
 * M_I, a minimal angle theta and an error bound delta, it returns M_R such that
 *  - the two-sided Hausdorff distance between M_R and M_I is at most delta: *certified*, not sampled
 *    (see below);
 *  - every angle is at least theta where that was reachable within delta and the caps; the achieved
 *    minimum is reported and may be lower (Stats::reachedMinAngle says which);
 *  - components, boundary loops, genus and orientability are those of M_I; no operator flips a face
 *    or makes a new triangle cross, touch or overlap another face of M_R, old or new, beyond the
 *    corners they share (trianglesMeet(); a hash grid of M_R finds the candidates).
 *
 * Phases (each in the file named after it; ebrDriver.cxx runs them in this order):
 *  1. Copy the input into the half-edge mesh (Mesh::fromTriangles, ebrMeshBuild.cxx), each face its
 *     own witness (ebrSetUp.cxx).
 *  2. Optional fidelity-only simplification: shortest edges first, collapse when the bound holds
 *     (ebrCollapsePass.cxx).
 *  3. The angle pass (ebrAnglePass.cxx): a priority queue of faces whose smallest angle is below
 *     theta, smallest first, with stale entries detected by face versions. Each popped face tries, in order, an edge collapse
 *     of its shortest edge, an edge flip, a relocation of its vertices, and a split of the local longest
 *     edge found by the longest-side propagation path (Rivara). Every face an operator changes or
 *     creates goes back into the queue.
 *  4. Optional coarsening (with the simplification; ebrFinishingPasses.cxx): shortest edges first,
 *     collapse where every angle of the new patch stays above theta within the bound; then the optional final relocation of
 *     every vertex, smallest incident angle first; with both, the coarsening once more and a
 *     relocation of the vertices it changed. Without the simplification, the final relocation
 *     moves only the vertices of faces the angle pass changed: the surface changes only around
 *     the faces below theta.
 *  5. The output (ebrExtract.cxx): the certificates tightened, per-face angles and bounds.
 *
 * The parts the phases share, each a file of Filters/Core:
 *  - ebrMesh.h: the half-edge mesh and its query/act operators (isCollapseOk/collapse, isFlipOk/flip,
 *    split), with validate();
 *  - ebrGeometry.h (kernels), ebrIntersection.h (crossing and contact predicates), ebrBoundGeometry.h
 *    (the cuts, wedges and prisms of the bounds);
 *  - ebrProposal.h: what an operator proposes and the certificate that makes it safe;
 *  - ebrOperators.cxx (collapse, flip, relocation as query/act pairs), ebrSplit.cxx (the split);
 *  - ebrDistanceToInput.cxx, ebrBoundRemeshToInput.cxx, ebrBoundInputToRemesh.cxx: the distance
 *    queries and the two directed bounds; ebrCertify.cxx: an operator's certificate and commit;
 *  - ebrCertificateStore.h: the certificates, their one commit path, validate();
 *  - ebrCrossingGrid.h and ebrCrossings.cxx: the no-crossing constraint;
 *  - ebrQueue.h, ebrBatches.h (several decisions at once, and why that changes nothing),
 *    ebrTaskLanes.h (the threads).
 *
 * Certified error. The distance to a convex set is convex, so over a triangle t its maximum is reached at
 * a corner: max_{x in t} d(x, T) = max_i d(p_i, T) for any triangle T. Both directions are bounded that
 * way (remesh face against input faces near it, input face against remesh faces near it), refined by
 * longest-edge bisection where the bound is too loose, and combined with the Lipschitz bound
 * d(x) <= d(p_i) + longest_edge / sqrt(3). A piece that straddles the common edge of two faces is cut
 * by a plane through that edge, and a piece that holds a vertex of the other surface by the planes
 * through the vertex's axis and its fan edges; a remesh piece over a patch of several input faces is
 * cut by the planes through the patch's edges along the piece's normal (the prism over each face),
 * where the patch provably covers the piece seen along that normal. Each convex part is bounded by its
 * own face as above, so flat and smooth regions certify without refining to the size of delta. An
 * operator is applied only if every triangle it creates
 * and every input triangle whose certificate it invalidates is certified within delta. Certificates of
 * input faces remember their "witness" remesh faces; an operator re-examines exactly the input faces
 * whose witnesses it removes or changes (the local update of the paper), and an input face with many
 * witnesses only near the faces it replaces: farther than the face's old bound from them, the old
 * witnesses still hold. Rejection is always safe, so the bound never depends on sampling.
 *
 * No new crossings (ebrCrossings.cxx). Two faces are in contact where they cross, touch, overlap or
 * come closer than 1e-9 of the longest edge (faces sharing an edge are the fold-over test's). An
 * operator may not give its new triangles more contacts, nor more proper crossings, than the faces
 * they replace had; a split (whose halves lie in their faces, so only multiply the contacts these
 * had) only while the remesh has fewer than the input. So an input without crossings or touching
 * faces gives a remesh without, and one with them a remesh with at most as many. (Within the
 * tolerance band the count is not exact: the test takes the tolerance of one face of a pair, and
 * where the input has no contacts splits are not tested, so the halves of a face flatter than the
 * tolerance may come within it of a former neighbour. Neither makes a crossing or a touch.)
 *
 * Termination. Every batch of a loop settles its first queue entry (its decision is always kept);
 * the other entries of a batch go back as they were (set aside, or to be decided again), and new
 * entries are pushed only by an applied operator, a bounded number each. Collapses remove a vertex,
 * splits add one and stop at Options::maxVertices (and at six generations of splits in one place: a
 * split vertex is one generation younger than the edge it splits); a face id is treated at most 16
 * times, and all operators together stop at Options::maxOperations. Hence the run ends after
 * finitely many steps whatever the input; hitting a cap is reported in Stats.
 *
 * Determinism (ebrBatches.h has the argument next to the code): ties are broken by ids, no hashing decides an order, no random numbers. The output
 * does not depend on Options::threads: an operator's bounds run as separate tasks, each on whichever
 * thread takes it, and its decision is that all of them hold. The collapse passes (simplification,
 * coarsening), the angle pass and the final relocation decide batches: up to 16 of the next edges,
 * faces or vertices whose two rings are apart (chosen among the next 48), all against the same mesh,
 * on as many threads as there are. Then, in order, a decision is kept only where nothing that an
 * operator made before it in the batch changed what it read (by bounding boxes), so it is the
 * decision it would get after those; the others are decided again in a later batch. (In the angle
 * pass a face's decision covers its collapse, flips and relocations; where none holds, its split
 * runs then, alone, and what it changes counts as made.) The batches are chosen and kept the same
 * way on one thread as on several, so the operators and their order are the same on any number.
 * (The order is the queue's, but for the entries that a batch's operators push and those set
 * aside, which wait for the next batch. Meshes with seam or non-manifold copies have no batches: one at a time.)
 */
#ifndef ebrRemesher_h
#define ebrRemesher_h

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "ebrMesh.h"

namespace ebr
{
/// Closest-point queries on the input surface; ids are indices into the triangle list given to remesh().
class ClosestPointQuery
{
public:
  virtual ~ClosestPointQuery() = default;
  /// Builds what the queries need, if the implementation builds it late (a locator). remesh() calls
  /// it once before its first query, on one of its threads while it builds its own structures of
  /// the input, so the two are built side by side. The default does nothing.
  virtual void prepare() const {}
  /// Closest point on the input to p: fills the input triangle id and the squared distance.
  virtual void closest(const Vec3& p, int& triangle, double& dist2) const = 0;
  /// Like closest(), but may stop early and return false when nothing lies within `radius`.
  virtual bool closestWithin(const Vec3& p, double radius, int& triangle, double& dist2) const
  {
    closest(p, triangle, dist2);
    return triangle >= 0 && dist2 <= radius * radius;
  }
  /// Optional: fills `ids` with every triangle that may lie within `radius` of p (a superset of
  /// those that do; the core measures them with its own kernel) and returns true. The default
  /// returns false, and closestWithin() is used instead.
  virtual bool trianglesNear(const Vec3& p, double radius, std::vector<int>& ids) const
  {
    (void)p;
    (void)radius;
    ids.clear();
    return false;
  }
};

/// Reference implementation by brute force, for tests and tiny inputs.
class BruteForceQuery : public ClosestPointQuery
{
public:
  BruteForceQuery(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& tris)
    : Points(points)
    , Tris(tris)
  {
  }
  void closest(const Vec3& p, int& triangle, double& dist2) const override;

private:
  const std::vector<Vec3>& Points;
  const std::vector<std::array<int, 3>>& Tris;
};

struct Options
{
  /// Minimal angle theta, degrees. Meaningful range [0, 60); 30 to 40 in practice. Default 30.
  double minAngle = 30.0;
  /// Error bound delta, absolute distance (> 0). No default: the caller computes it. Certificates are
  /// made for 0.999 * maxError, a margin for rounding and for independent checkers.
  double maxError = 0.0;
  /// Run the fidelity-only simplification (phase 2); it changes the whole surface. Off: no
  /// coarsening either, and a local final relocation (see finalRelocation). Default true.
  bool initialSimplification = true;
  /// Smallest angle a simplification collapse may create, degrees, unless the patch already had a
  /// smaller one; also the coarsening's floor where minAngle is smaller. Default 10 (keeps phase 3
  /// from inheriting needles). Range [0, 60].
  double simplificationAngleGuard = 10.0;
  /// Try edge flips in phase 3 and after splits. Default true.
  bool allowFlips = true;
  /// Refuse non-manifold input (edges of more than two faces, points whose faces form several
  /// fans) instead of remeshing it. By default (false) the surface is cut there into manifold
  /// sheets: the cut edges and the points on them stay where they are (locked, like a seam), the
  /// sheets are remeshed around them and glued back, so the output has exactly the input's
  /// non-manifold edges and points, and a warning gives their numbers. Faces with all three
  /// corners on cuts cannot change and may stay below minAngle (Stats::facesBelowMinAngle counts them).
  bool refuseNonManifold = false;
  /// Run the coarsening after the angle pass (phase 4): collapses, shortest edge first, wherever
  /// every angle of the new patch stays above max(minAngle, simplificationAngleGuard) within the
  /// bound. With finalRelocation, a relocation pass follows and the coarsening runs a second time
  /// (then the last relocation pass is local to what it changed). It changes the whole surface, like
  /// the simplification, and runs only with initialSimplification. Default true.
  bool coarsening = true;
  /// Run the final relocation pass (phase 4). Without initialSimplification it relocates only the
  /// vertices of faces the angle pass created or changed, so that the surface changes only around
  /// the faces below minAngle. Default true.
  bool finalRelocation = true;
  /**
   * Feature-preserving mode: the dihedral angle, in degrees, from which an edge of the input is a
   * crease (the angle between its two faces' normals, as vtkFeatureEdges' and vtkPolyDataNormals'
   * FeatureAngle); the boundary counts as a crease too. 0 (default) turns the mode off. In the mode
   * the creases, and the edges of featureEdges, are feature edges of the mesh (Mesh::markFeatureEdge):
   * their vertices never move and corners (not on exactly two creases, or where the line turns by
   * more than featureAngle) are never removed; a vertex inside a line may be collapsed along it,
   * and a feature edge split at its midpoint, only where each new feature edge stays within delta
   * of the input line it stands for (featureLineBound(), certified); feature edges never flip. So
   * the two-sided Hausdorff distance between the input's and the output's crease lines is at most
   * delta. Result::featureEdges lists the output's crease edges. Range [0, 180].
   */
  double featureAngle = 0.0;
  /// More edges to keep as creases in the feature-preserving mode (input point ids; pairs that are
  /// not an edge of the input are ignored and counted in Stats::ignoredFeatureEdges). Used whatever
  /// featureAngle is, 0 included.
  std::vector<std::array<int, 2>> featureEdges;
  /// Vertex cap for splits; 0 means 4 * (input vertices) + 1000.
  int maxVertices = 0;
  /// Cap on applied operators plus failed attempts of phase 3; 0 means 50 * (input faces) + 10000.
  long long maxOperations = 0;
  /// Deepest longest-edge bisection when certifying one triangle (at most 2048 bisections per
  /// triangle whatever the depth). Default 24. Range [0, 40].
  int certifyDepth = 24;
  /// Threads that certify an operator's bounds together (its new triangles, the input faces it
  /// touches, the crossing test), and over which the collapse passes, the angle pass and the final
  /// relocation spread the decisions of a batch (see Determinism above); 0 or less means the
  /// processors the process may run on (its CPU affinity on Linux, which an MPI launcher's binding
  /// narrows; else the hardware threads; 1 where the system does not tell). A larger number is
  /// capped at those processors and at MaxThreads: more would only spin against each other. The output mesh, its per-face arrays and every
  /// statistic but Stats::threads (and the time) do not depend on it: each bound is computed
  /// alone, whichever thread runs it, and a batch is chosen, decided and kept the same way on any
  /// number of threads.
  /// The closest-point query is then called from any of these threads, by one at a time (a mutex),
  /// so it need not be thread-safe; a query that must stay on the caller's thread (thread-local
  /// state) needs threads = 1. The progress callback is only called from the caller's thread.
  /// Default 0.
  int threads = 0;
  /// Called now and then with a fraction in [0, 1]; return false to abort (the mesh stays valid).
  std::function<bool(double)> progress;
};

struct Stats
{
  int inputVertices = 0, inputFaces = 0;
  int outputVertices = 0, outputFaces = 0;
  double inputMinAngle = 0, outputMinAngle = 0;
  /// Certified two-sided Hausdorff bound of the output (max of both directions), absolute.
  double maxError = 0;
  double maxErrorRemeshToInput = 0, maxErrorInputToRemesh = 0;
  long long simplifyCollapses = 0, collapses = 0, relocations = 0, splits = 0, flips = 0;
  long long finalRelocations = 0, failedFaces = 0, iterations = 0;
  long long coarseningCollapses = 0;
  int threads = 1; ///< threads the run used (Options::threads resolved)
  bool reachedMinAngle = false;
  bool hitVertexCap = false, hitOperationCap = false, aborted = false;
  bool hitRefinementDepth = false; ///< a split was refused: too many generations of splits at one place (6, up to 14 after escalation)
  bool hitPrecisionLimit = false;  ///< a split was refused: its midpoint rounds by more than 1e-6 delta (coordinates far from the origin)
  bool hitTreatmentCap = false;    ///< a face was left after 16 treatments that did not last
  /// The angle pass ended below the smallest angle it started from (theta not reached): the output
  /// is the mesh it started from (after the simplification, if any), not the one it ended with.
  bool keptStart = false;
  int facesBelowMinAngle = 0;
  int seamEdges = 0, reorientedFaces = 0;
  int nonManifoldEdges = 0, nonManifoldVertices = 0; ///< of the input, cut and glued back (refuseNonManifold off)
  int featureEdges = 0;        ///< input edges kept as creases (Options::featureAngle, featureEdges)
  int ignoredFeatureEdges = 0; ///< pairs of Options::featureEdges that are no edge of the input
  double seconds = 0;
};

struct Result
{
  bool ok = false;
  std::string message; ///< why it failed, when !ok
  std::vector<std::string> warnings;
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
  std::vector<double> faceMinAngle; ///< degrees, per output triangle
  std::vector<double> faceError;    ///< certified max distance of the triangle to the input
  /// The output's crease edges (indices into points, smaller first, sorted): the input's creases
  /// divided by the splits. Empty with the feature-preserving mode off.
  std::vector<std::array<int, 2>> featureEdges;
  Stats stats;
};

/// Sizes remesh() accepts: no coordinate beyond +-MaxCoordinate, a bounding-box diagonal of at least
/// MinDiagonal (of the points the triangles use).
constexpr double MaxCoordinate = 1e50;
/// Most threads Options::threads may ask for.
constexpr int MaxThreads = 16;
constexpr double MinDiagonal = 1e-50;

/**
 * Remeshes the triangle surface (points, tris) under options; `query` answers closest points on exactly
 * that triangle list.
 * \pre tris index points, no triangle repeats a vertex (see dropRepeatedVertexFaces), options.maxError > 0.
 * \return ok == false with a message for non-manifold input with Options::refuseNonManifold (or
 *         where no manifold sheets can be cut from it, or it has a triangle twice: the filter drops
 *         duplicate triangles first), points of triangles with NaN or infinite
 *         coordinates, a surface whose size is out of range (a coordinate beyond +-MaxCoordinate, or
 *         a bounding-box diagonal below MinDiagonal: double precision cannot hold the products of
 *         lengths the certificates and angles need), or invalid options; the input is untouched.
 * When options.minAngle > 0 and every input angle is already at least options.minAngle, the output
 * is the input: phases 2 and 4 are skipped and phase 3 finds nothing to do. With minAngle 0 the
 * phases run as the options ask.
 */
Result remesh(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& tris,
  const ClosestPointQuery& query, const Options& options);

// (dropRepeatedVertexFaces(), the one clean-up remesh() asks of its caller, is in ebrMesh.h: the
// mesh's own construction uses it.)
} // namespace ebr

#endif
