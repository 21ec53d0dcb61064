// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebrDriver.h
 * @brief The remesher's state and phases (internal). remesh() (ebrRemesher.h) makes one Remesher
 *        and calls run(); each group of member functions lives in the file named after it.
 */
#ifndef ebrDriver_h
#define ebrDriver_h

#include "ebrRemesher.h"
#include "ebrBoundGeometry.h"
#include "ebrCertificateStore.h"
#include "ebrCrossingGrid.h"
#include "ebrIntersection.h"
#include "ebrMesh.h"
#include "ebrProposal.h"
#include "ebrQueue.h"
#include "ebrTaskLanes.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace ebr
{
namespace detail
{
class Remesher
{
public:
  Remesher(const std::vector<Vec3>& pts, const std::vector<std::array<int, 3>>& tris,
    const ClosestPointQuery& q, const Options& opt, Result& res)
    : InputPoints(pts)
    , InputTris(tris)
    , Query(q)
    , Opt(opt)
    , Res(res)
    , Statistics(res.stats)
  {
  }

  bool run();
  double meshMinAngle() const // (over the faces of Remesh; 180 without faces)
  {
    double m = 180;
    for (int f = 0; f < Remesh.faceCapacity(); ++f)
      if (!Remesh.isDeletedFace(f))
        m = std::min(m, faceMinAngle(f));
    return m;
  }
  bool anyFaceBelowTheta() const
  {
    for (int f = 0; f < Remesh.faceCapacity(); ++f)
      if (!Remesh.isDeletedFace(f) && faceMinAngle(f) < Theta)
        return true;
    return false;
  }

private:
  // ---- the driver (ebrDriver.cxx)
  bool checkOptions();
  void startLanes();
  void setProgressRange(double lo, double hi);
  void tracePhase(const char* what);
  std::chrono::steady_clock::time_point TraceLast;
  struct StartOfAnglePass
  {
    Mesh Surface;
    CertificateStore::Snapshot Certificates;
    double MinAngle = 180;
  };
  std::unique_ptr<StartOfAnglePass> snapshotStart() const;
  void returnToStart(StartOfAnglePass& start);
  void escalate();
  void addWarnings();

  // ---- phases
  bool setUp();
  void markFeatures();
  void indexInput();
  void simplify();
  void collapsePass(bool simplifying);
  std::vector<int> Survivors; // the coarsening's surviving vertices, for a local relocation after it
  // Vertices of the faces an operator of the angle pass created or changed (commit(), splits):
  // without the simplification, the final relocation keeps to them, so that the surface changes
  // only around the faces the angle pass treated. (Not what the final relocation changes: after an
  // escalation round it runs again, and would otherwise reach one ring further each time.)
  std::vector<char> Changed;
  bool MarkChanges = false; // (set while the angle pass runs: only its changes are marked)
  void markChanged(int v)
  {
    if (!MarkChanges)
      return;
    if (static_cast<int>(Changed.size()) <= v)
      Changed.resize(Remesh.vertexCapacity(), 0);
    Changed[v] = 1;
  }
  enum class Scope
  {
    Everywhere,      // every vertex
    AroundSurvivors, // the coarsening's survivors and their neighbours
    WhereChanged     // the vertices markChanged() marked
  };
  void anglePass();
  // A face taken from the angle pass's queue: its entry, smallest angle, shortest edge (the
  // halfedge opposite the smallest angle) and what its decision found: a collapse of H, a flip of
  // the edge of FlipH, a relocation of V, or none of them (then its split runs).
  enum class CheapOperator : signed char
  {
    None,
    Collapse,
    Flip,
    Relocation
  };
  struct AngleJob
  {
    HeapEntry En;
    double Alpha;
    int H;
    CheapOperator Kind;
    int FlipH, V;
  };
  int selectAngleBatch(AngleJob* jobs);
  struct Decision;
  struct OpScratch; // (what deciding an operator writes, one per thread: below)
  bool decideCheapOperator(AngleJob& j, Decision& q, OpScratch& x, bool track);
  bool isSharpBoundaryCorner(int apex);
  void treatFace(AngleJob& j, Decision& q, Box& wrote);
  void requeueAround(const int touched[3], int f);
  void finishingPasses(double lo, double hi);
  void finalRelocation(Scope scope);
  void extract();

  // ---- operators (query + act)
  /// Returns the surviving vertex, or Invalid when no collapse of h's edge is possible.
  int tryCollapse(int h, double alpha, bool simplifying);
  bool tryFlip(int e, double oldMinMargin);
  bool tryRelocate(int v, const Vec3& target, double requiredMin);
  bool relocateForQuality(int v, double margin);
  bool optimizeVertex(int v, double floorAngle);
  Vec3 fidelityTarget(const Proposal& p) const;
  bool splitLongestSide(int f, double alpha);
  void flipAround(int v);

  // ---- proposal helpers
  Vec3 pos(const Proposal& p, int v) const
  {
    if (v == p.Moved)
      return p.MovedPos;
    return Remesh.position(v);
  }
  Vec3 faceNormal(int f) const;
  double faceMinAngle(int f) const;
  bool checkGeometry(const Proposal& p, double& newMin) const;
  static double featureLineBound(const Vec3& a, const Vec3& b, const std::vector<Vec3>& line);
  bool featureCollapseOk(int h) const;
  double oldMinAngle(const Proposal& p) const;
  double ringMinAngle(int v, std::vector<int>& tmp) const; ///< smallest angle of the faces around v
  double ringMinAngle(int v) const { return ringMinAngle(v, TmpFaces); }
  /// `x`: the scratch of the thread that decides (see OpScratch); `read` (if given) grows by every
  /// place of the remesh the decision looked at beyond the proposal's own faces.
  bool certify(const Proposal& p, Certificate& c, OpScratch& x, Box* read = nullptr);
  bool certify(const Proposal& p, Certificate& c) { return certify(p, c, DecideScratch[0]); }
  void prepareInputFaces(const Proposal& p, Certificate& c, OpScratch& x);
  const InputDistance& cornerInfo(const Proposal& p, const Certificate& c, int v) const
  {
    return v == p.Moved ? c.MovedInfo : Certs.vertex(v);
  }
  bool passesScreening(const Proposal& p, const Certificate& c, OpScratch& x) const;
  void collectAffectedInputFaces(const Proposal& p, Certificate& c, OpScratch& x, Box* read) const;
  bool runCertificateTasks(const Proposal& p, Certificate& c, OpScratch& x, bool& crossHit);
  void countFailure(const Certificate& c, bool crossHit, OpScratch& x) const;
  bool certifyInputFace(const Proposal& p, Certificate& c, int i, int lane, OpScratch& x);
  static constexpr int InputFacesPerTask = 4;
  static constexpr size_t LocalWitnesses = 32; // (certifyInputFace())
  std::unique_ptr<TaskLanes> Lanes;
  void addFacesAround(int v, int stamp, std::vector<Cand>& out, OpScratch& x);
  void commit(const Proposal& p, Certificate& c);
  void proposeCollapse(int h, const Vec3& at, Proposal& p, std::vector<int>& tmp) const;
  void proposeCollapse(int h, const Vec3& at, Proposal& p) const { proposeCollapse(h, at, p, TmpFaces); }
  void proposeRelocation(int v, const Vec3& at, Proposal& p, std::vector<int>& tmp) const;
  void proposeRelocation(int v, const Vec3& at, Proposal& p) const { proposeRelocation(v, at, p, TmpFaces); }
  void proposeFlip(int e, Proposal& p) const;

  // ---- error measure
  // Exact distance to the input through the query (the locator). The query is the caller's and
  // need not be thread-safe: with several threads, one calls it at a time (lockQuery()).
  InputDistance queryPoint(const Vec3& x) const
  {
    InputDistance r;
    double d2;
    auto lock = lockQuery();
    Query.closest(x, r.F, d2);
    r.D = std::sqrt(d2);
    return r;
  }
  mutable std::mutex QueryMutex;
  bool LockQuery = false; // (set when certify() runs on several threads)
  std::unique_lock<std::mutex> lockQuery() const
  {
    return LockQuery ? std::unique_lock<std::mutex>(QueryMutex) : std::unique_lock<std::mutex>();
  }
  // Distance to the input found by descent over input faces from a hint face: a real distance to a
  // real input triangle, hence an upper bound of d(x, M_I), which is all a certificate needs. When it
  // comes out near the bound (where a missed closer face would cost a rejection) or there is no hint,
  // the exact query decides.
  // `lane`: the thread's scratch (Scratch).
  InputDistance queryNear(const Vec3& x, int hint, int hint2 = Invalid, int hint3 = Invalid,
    bool exactIfFar = true, int lane = 0) const;
  double boundRemeshTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const InputDistance& ia,
    const InputDistance& ib, const InputDistance& ic, double limit, double tol, int lane = 0) const;
  struct RPiece
  {
    Vec3 Q[3];
    InputDistance I[3];
    int Depth;
    double Lower, Upper;
  };
  struct IPiece
  {
    Vec3 Q[3];
    int Off, N; // candidate subset: PIdx[Off, Off + N), corner entries PVal[3 (Off + k) + j]
    int W[3];   // witnesses (candidate indices)
    int FanOff, FanN; // more witnesses (a wedge bound's fan): FanWit[FanOff, FanOff + FanN)
    int Depth;
    double Lower, Upper;
    bool Kept; // far from what the proposal replaces: bounded by the face's old certificate
  };

  void evalRemeshPiece(RPiece& pc, double limit, double tol, int lane) const;
  double prismBound(const Vec3 q[3], const InputDistance ci[3], double stop, int lane) const;
  // What the bounds work in, one per thread (certify() runs its bounds as tasks on several), with
  // their counters (summed for the trace).
  struct alignas(64) Scratch // (a cache line of its own: each thread writes its counters often)
  {
    // remesh to input: boundRemeshTriangle(), prismBound(), queryNear()
    std::vector<RPiece> RPool;
    std::vector<std::pair<double, int>> RHeap;
    std::vector<int> PatchFaces, PatchStamp, NearIds;
    int PatchStampNow = 0;
    long long RCalls = 0, RSplits = 0, RViol = 0, RExhaust = 0, RFans = 0, RFanWins = 0,
              RPrisms = 0, RPrismWins = 0;
    // input to remesh: boundInputTriangle()
    long long IQuick = 0;
    std::vector<int> PIdx, RootIdx, FanWit;
    std::vector<double> PVal, RootRows, MidVal;
    std::vector<IPiece> Heap;
    // Distance rows of input vertices against the candidate list of one certify() call
    // (boundInputTriangle with sharedRows): valid while VRowStamp[v] == VRowNow.
    std::vector<int> VRowStamp, VRowOffset;
    std::vector<double> VRowData;
    int VRowBase = -1;
    long long ICalls = 0, ISplits = 0, IEntries = 0, IExact = 0, IFans = 0, IFanWins = 0, ILocal = 0;
  };
  mutable std::vector<Scratch> BoundScratch = std::vector<Scratch>(1);
  long long isum(long long Scratch::*m) const
  {
    long long n = 0;
    for (const auto& x : BoundScratch)
      n += x.*m;
    return n;
  }
  // Stamp of the distance rows of one certify() call (OpScratch::VRow): unique over all calls, also
  // when two decide at once, since each lane's rows are kept under it.
  std::atomic<int> VRowCounter{ 0 };
  /// `vrow`: with sharedRows, the certify() call's stamp of its rows (OpScratch::VRow).
  /// `keep` (if given): the box of the faces a proposal replaces, where face t's
  /// old certificate (Certs.inputBound(t), Certs.witnesses(t)) held before it. A piece farther than Certs.inputBound(t) from that
  /// box keeps its old bound unrefined (a kept piece) and `*kept` is set: the caller must then add
  /// t's old witnesses that stay (see certifyInputFace()).
  double boundInputTriangle(int t, const std::vector<Cand>& cands, double limit, double tol,
    std::vector<int>& witnesses, int lane, bool sharedRows = false, int vrow = 0,
    const Box* keep = nullptr, bool* kept = nullptr);
  struct InputFaceBounder; // (ebrBoundInputToRemesh.cxx)
  double inputDistanceTo(const Vec3& x, int tri) const { return std::sqrt(InTri[tri].closest(x)); }
  std::vector<PreparedTriangle> InTri; // the input triangles, prepared for closest-point queries
  /// `hint2`, `hint3`: more faces to start from (or Invalid); `found` (if given): the face the
  /// projection landed on (Invalid if none), a good hint for a point nearby.
  Vec3 projectToInput(const Vec3& x, int hint, int hint2 = Invalid, int hint3 = Invalid, int* found = nullptr) const;

  // ---- queues
  void pushFace(int f);
  void pushEdgesAround(int v);
  bool reportProgress(double f);

  const std::vector<Vec3>& InputPoints;
  const std::vector<std::array<int, 3>>& InputTris;
  const ClosestPointQuery& Query;
  Options Opt;
  Result& Res;
  Stats& Statistics;

  Mesh Remesh;
  double Delta = 0;
  double Theta = 0;
  std::vector<std::array<int, 3>> InAdj;
  std::vector<int> InVFStart, InVF; // input vertex -> faces (compressed rows)
  std::vector<Vec3> InCenter;       // input triangle bounding spheres
  std::vector<double> InRadius;
  // Both directed bounds of the remesh, per face, vertex and input face (ebrCertificateStore.h):
  // changed only by commit() and the split, through the store's own commit paths.
  CertificateStore Certs;

  MinHeap FaceHeap, EdgeHeap;
  std::vector<int> Queued; // per face: the version it waits in FaceHeap with, or -1
  std::vector<uint8_t> Treated; // per face id: how often an operator was applied for it
  static constexpr int MaxTreatments = 16;
  std::vector<int> EdgeStamp;
  // A vertex made by a split remembers the angle whose queue entry caused it. A collapse that
  // removes it (or merges onto it) must beat that angle, so a collapse cannot simply undo a split
  // and re-create the state the split came from (a collapse/split cycle).
  // It is also protected from collapses as long as the face whose queue entry caused the split
  // exists and is still bad (the split was made for that face; undoing it would only re-create the
  // same propagation path, a split/collapse cycle seen on real meshes).
  std::vector<double> SplitFloor;
  std::vector<int> SplitCause;
  std::vector<int> Generation; // 0 for input vertices, 1 + the older parent's for split vertices
  // Split depth allowed now: 6 generations, raised by 4 for each escalation round (run()).
  int MaxGeneration = 6;
  int RoundMaxV = std::numeric_limits<int>::max(); // vertex budget of an escalation round
  static constexpr int EscalationRounds = 2;
  bool protectedBySplit(int v) const
  {
    if (v >= static_cast<int>(SplitCause.size()) || SplitCause[v] == Invalid)
      return false;
    const int f = SplitCause[v];
    return !Remesh.isDeletedFace(f) && faceMinAngle(f) < Theta;
  }
  long long Ops = 0, MaxOps = 0;
  int MaxV = 0;
  bool Aborted = false;
  // Debugging aid: EBR_TRACE=1 prints phase timings and certificate counters to stderr, 2 also every
  // iteration of the angle pass and every failed split.
  int Trace = std::getenv("EBR_TRACE") ? std::atoi(std::getenv("EBR_TRACE")) : 0;
  // Testing aid: EBR_VALIDATE=1 validates the mesh, the certificate store and the crossing grid
  // after every operator (commit() and the split) and throws std::logic_error on a violation.
  bool ValidateEveryOperator = std::getenv("EBR_VALIDATE") && std::atoi(std::getenv("EBR_VALIDATE")) > 0;
  void validateAfter(const char* what) const;
  // The core's unit tests reach the parts of a run through it (Testing/Cxx/TestCoreParts.cxx).
  friend struct RemesherTestAccess;
  double ProgressLo = 0, ProgressHi = 1;
  // The abort inside a batch: a batch of certified decisions can take a third of a second on a
  // large mesh, so the calling thread asks the progress callback again between its own decisions
  // (pollAbort(), at most every AbortPollInterval, with the fraction last reported); once it says
  // stop, StopDeciding makes every lane leave the batch's undecided items undecided, and the pass
  // returns without making the batch's operators (the mesh stays as it was before the batch).
  static constexpr std::chrono::milliseconds AbortPollInterval{ 20 };
  std::chrono::steady_clock::time_point LastReport{};
  double LastFraction = 0;
  std::atomic<bool> StopDeciding{ false };
  bool pollAbort();

  // The remesh faces' boxes in a hash grid, for the no-crossing constraint (ebrCrossingGrid.h).
  CrossingGrid Grid;
  struct CrossScratch;
  // True if p's new triangles have more contacts, or more crossings, with the rest of the remesh
  // and each other than the faces they replace, plus `extra`; `change` (if given) gets the
  // difference where p passes.
  bool crossesOtherFaces(const Proposal& p, CrossScratch& x, Contacts extra = Contacts(), Contacts* change = nullptr);
  // All contacts of the remesh, each pair once (faces sharing an edge left out), on every lane.
  Contacts countContacts();
  // The input's contacts (setUp()), and an upper bound of the remesh's (counted at the start of
  // the angle pass, raised by the splits that add some): the splits may add contacts while the
  // remesh has fewer than the input, every other operator none (crossesOtherFaces()).
  Contacts InputContacts, RemeshContacts;
  Contacts CountedContacts; // RemeshContacts at its last exact count
  int ContactRecounts = 0;
  static constexpr int MaxContactRecounts = 32;
  Contacts contactsOfReplacedFaces(const Proposal& p, CrossScratch& x, int own) const;
  // Would splitting edge e at mid give its faces' halves more contacts than the faces had?
  bool splitAddsContacts(int e, const Vec3& mid, Contacts& added);
  Proposal SplitProposal; // (its scratch)
  // How many corners of two faces are one vertex, or copies of one on a seam (trianglesMeet()'s
  // sharedIds): corners that only coincide in position are not shared, they touch.
  template <class A, class B>
  int sharedCorners(const A& a, const B& b) const
  {
    int n = 0;
    for (int u : a)
      for (int w : b)
        n += u == w || (u >= 0 && w >= 0 && Remesh.sameSurfaceVertex(u, w)) ? 1 : 0;
    return n; // (a vertex not made yet, a split's, has a negative id: shared with itself only)
  }
  // crossesOtherFaces()'s own scratch (it runs as a task of certify(), on any thread; on a cache
  // line of its own, as the other tasks' scratch)
  struct alignas(64) CrossScratch
  {
    std::vector<uint64_t> Keys;
    std::vector<int> TestStamp, Stamp;
    int TestStampNow = 0, StampNow = 0;
    // per new triangle: its corners, its box and the box of its edge opposite the moved vertex (the
    // whole box where it has no such vertex), and the tolerance of its crossing tests
    struct Geometry
    {
      Vec3 P[3], Lo, Hi, RimLo, RimHi; // (the boxes grown by Tol)
      double Eps, Tol;                 // trianglesCross()'s margin, contactTolerance()
      void set(const Vec3 (&tp)[3], int moved);
    };
    std::vector<Geometry> Tri;
    // contactsOfReplacedFaces()'s: the replaced faces, its keys and stamps
    std::vector<Geometry> Old;
    std::vector<uint64_t> OldKeys;
    std::vector<int> OldTestStamp;
    int OldTestStampNow = 0;
  };

  // What deciding an operator writes (certify(), its tasks' shared inputs, the proposal helpers),
  // one per thread that decides: DecideScratch[0] is the calling thread's, which every operator uses; the
  // others serve the batches of collapsePass(), anglePass() and finalRelocation() (decideBatch()),
  // where each lane decides operators of its own (Inline: the certify() tasks of such a decision
  // run on its own lane, Lane, and on the other lanes once they have nothing left to decide). The
  // counters are summed for the trace.
  struct alignas(64) OpScratch
  {
    std::vector<int> FaceStamp; // per remesh face
    int FaceStampNow = 0;
    int RingStamp = 0; // prepareInputFaces(): the faces a proposal replaces and those around them
    std::vector<int> InStamp; // per input face
    int InStampNow = 0;
    std::vector<int> ScreenStamp; // per remesh vertex
    int ScreenStampNow = 0;
    // prepareInputFaces()' candidate list, kept between calls: the new triangles and the faces
    // around the patch (its first CertBaseSize entries), then the affected faces' outside witnesses
    std::vector<Cand> CertAll;
    size_t CertBaseSize = 0;
    Box OldBox; // prepareInputFaces(): the box of the faces the proposal replaces
    int VRow = 0; // this call's distance-row stamp (VRowCounter)
    CrossScratch Cross;
    std::vector<int> TmpFaces, Ring;
    int Lane = 0;
    bool Inline = false;
    double PhaseSec[3] = { 0, 0, 0 }; // trace: vertex, screening, tasks seconds
    long long CertifyCalls = 0, FailR2I = 0, FailI2R = 0, FailVertex = 0, FailScreen = 0, FailCrossing = 0;
    void fit(int faces, int vertices, int inputFaces)
    {
      if (static_cast<int>(FaceStamp.size()) < faces)
        FaceStamp.resize(faces, 0);
      if (static_cast<int>(ScreenStamp.size()) < vertices)
        ScreenStamp.resize(vertices, 0);
      if (static_cast<int>(InStamp.size()) < inputFaces)
        InStamp.resize(inputFaces, 0);
    }
  };
  std::vector<OpScratch> DecideScratch = std::vector<OpScratch>(1);
  long long osum(long long OpScratch::*m) const
  {
    long long n = 0;
    for (const auto& x : DecideScratch)
      n += x.*m;
    return n;
  }
  double osec(int k) const
  {
    double t = 0;
    for (const auto& x : DecideScratch)
      t += x.PhaseSec[k];
    return t;
  }
  void addFace(Box& b, int f) const
  {
    for (int v : Remesh.faceVertices(f))
      b.add(Remesh.position(v));
  }
  void addInputFace(Box& b, int t) const
  {
    for (int v : InputTris[t])
      b.add(InputPoints[v]);
  }
  // Adds every vertex of the faces around v0 and v1 (v1 may be Invalid) and every neighbour of
  // those: the corners of the faces around v0, v1 and around their neighbours.
  void addTwoRings(int v0, int v1, OpScratch& x, Box& b) const
  {
    x.fit(Remesh.faceCapacity(), Remesh.vertexCapacity(), static_cast<int>(InputTris.size()));
    const int seen = ++x.ScreenStampNow; // (the stamp of the ring's vertices)
    for (int v : { v0, v1 })
    {
      if (v == Invalid)
        continue;
      Remesh.vertexFaces(v, x.TmpFaces);
      for (int f : x.TmpFaces)
        for (int u : Remesh.faceVertices(f))
          if (x.ScreenStamp[u] != seen)
          {
            x.ScreenStamp[u] = seen;
            x.Ring.push_back(u);
          }
    }
    for (int u : x.Ring)
    {
      b.add(Remesh.position(u));
      Remesh.outgoing(u, x.TmpFaces);
      for (int o : x.TmpFaces)
        b.add(Remesh.position(Remesh.to(o)));
    }
    x.Ring.clear();
  }
  // Adds v0, v1 and their neighbours (a box inside that of addTwoRings()).
  void addOneRings(int v0, int v1, std::vector<int>& tmp, Box& b) const
  {
    for (int v : { v0, v1 })
    {
      b.add(Remesh.position(v));
      Remesh.outgoing(v, tmp);
      for (int o : tmp)
        b.add(Remesh.position(Remesh.to(o)));
    }
  }
  // What an operator changes, for the boxes of collapsePass() and finalRelocation(): the corners
  // of the faces it replaces (at their old places), the moved vertex's new place, the input faces
  // whose certificates it rewrites and their witnesses (whose back-references change).
  void addChanged(Box& b, const Proposal& p, const Certificate& c) const
  {
    for (int f : p.OldFaces)
      addFace(b, f);
    if (p.Moved != Invalid)
      b.add(p.MovedPos);
    for (size_t i = 0; i < c.Affected.size(); ++i)
    {
      addInputFace(b, c.Affected[i]);
      for (int r : c.Witnesses[i])
        if (r >= 0)
          addFace(b, r);
    }
  }
  // Per lane: the batch it has open (or null), and how many other lanes are looking at it (the
  // lane closes it, then waits for them to leave, before the batch goes out of scope).
  std::atomic<SharedTasks*> Board[MaxThreads] = {};
  std::atomic<int> Helping[MaxThreads] = {};

  // The batches' decisions (ebrBatches.h): decideAll() decides items 0...n-1 of a batch, with
  // several lanes and items by decideBatch(), else in order on this thread.
  enum class Verdict : signed char
  {
    Undecided,
    Rejected, // no operator passed every constraint
    Accepted  // the Decision holds an operator to make
  };
  template <class F>
  void decideBatch(int n, Verdict* decided, const F& decide);
  template <class F>
  void decideAll(int n, Verdict* decided, const F& decide);

  // An operator decided but not yet made: a collapse (queryCollapse(), actCollapse()), a flip
  // (queryFlip(), actFlip()) or a relocation (queryRelocation(), actRelocation()).
  struct Decision
  {
    int H = Invalid; // a collapse: the halfedge to collapse (its head survives)
    int V = Invalid; // a relocation: the vertex
    int E = Invalid; // a flip: the edge
    Vec3 At;         // where the survivor or the vertex goes
    Proposal P;
    Certificate Cert;
    Box Read; // with tracking: every place of the remesh the decision read
  };
  Decision OneDecision; // (tryCollapse(), tryRelocate(), relocateForQuality(): one at a time)
  // The batches of collapsePass(), anglePass() and finalRelocation(): at most BatchSize edges, faces or
  // vertices decided at once, chosen among the next BatchLookahead * BatchSize; their decisions; the boxes
  // of what each operator made in a batch changed; the queue entries set aside.
  static constexpr int BatchSize = 16, BatchLookahead = 3;
  Decision BatchDecision[BatchSize];
  std::vector<Box> Wrote;
  HeapEntry Aside[BatchLookahead * BatchSize];
  // Whether the footprint b meets none of the batch's first n footprints (BatchDecision[k].Read, which the
  // decisions start from).
  bool apartFromBatch(const Box& b, int n) const
  {
    for (int k = 0; k < n; ++k)
      if (BatchDecision[k].Read.meets(b))
        return false;
    return true;
  }
  // Whether the decision BatchDecision[i] is still the one it would be now: no box of what the batch's
  // operators made so far meets the box of what it read.
  bool stillHolds(int i) const
  {
    for (const Box& w : Wrote)
      if (w.meets(BatchDecision[i].Read))
        return false;
    return true;
  }
  // Whether collapsePass(), anglePass() and finalRelocation() decide batches (on one lane too: the
  // batches make the result, so every lane count has them). Not with seams: a seam vertex's copies
  // are read through the link condition, which the boxes do not follow.
  bool UseBatches = false;
  bool queryCollapse(int h, double alpha, bool simplifying, OpScratch& x, Decision& q, bool track);
  /// `wrote` (if given) grows by what the operator changes (addChanged()).
  int actCollapse(Decision& q, Box* wrote);
  bool queryRelocation(int v, double margin, OpScratch& x, Decision& q, bool track);
  bool queryRelocationTo(int v, const Vec3& target, double requiredMin, OpScratch& x, Decision& q, bool track);
  void actRelocation(Decision& q, Box* wrote);
  bool queryFlip(int e, double margin, OpScratch& x, Decision& q, bool track);
  void actFlip(Decision& q, Box* wrote);
  // While set, every operator made (actCollapse(), actFlip(), actRelocation(), and every split)
  // grows this box by what it changes (anglePass(): the split of a batch's face that found no
  // operator of its own, which runs alone, with its flips and relocations).
  Box* Recording = nullptr;
  // Grows `wrote` (if given) and Recording (if set) by what the operator p changes (addChanged()),
  // before it is made.
  void recordChange(Box* wrote, const Proposal& p, const Certificate& c) const
  {
    for (Box* b : { wrote, Recording })
      if (b)
        addChanged(*b, p, c);
  }
  long long BatchesRun = 0, LaterKept = 0; // trace: batches decided, decisions after the first kept

  // scratch
  mutable std::vector<int> TmpFaces, TmpOut;
};
} // namespace detail
} // namespace ebr

#endif
