// SPDX-License-Identifier: BSD-3-Clause
//
// Error-bounded minimal-angle remeshing, VTK-free core. Overview of the phases (see ebrRemesher.h):
//  1. setUp():            half-edge copy of the input; every input face is its own witness.
//  2. simplify():         fidelity-only edge collapses, shortest edge first (authors' initial pass).
//  3. anglePass():        the dynamic priority queue of small angles (paper, section 2), resolved by
//                         collapse, flip, relocation, or a longest-side-propagation split.
//  4. finishingPasses(): coarsening (collapses that keep every angle above theta, shortest edge
//                         first), finalRelocation() (every vertex, smallest incident angle first,
//                         the authors' final pass), coarsening once more, a relocation of what it
//                         changed.
//  5. extract():          compact output, seam copies glued back, per-face angle and error.
//
// Every operator is a query/act pair: a Proposal lists the faces it removes or changes and the
// triangles that replace them; evaluate*() checks geometry (no flipped or degenerate face), quality
// and fidelity (certified, both directions) without touching the mesh; commit() applies the
// bookkeeping after the topological operator ran.
#include "ebrRemesher.h"

#include "ebrGeometry.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <system_error>
#include <mutex>
#include <thread>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <memory>
#include <queue>
#include <unordered_map>
#include <sstream>

namespace ebr
{
void BruteForceQuery::closest(const Vec3& p, int& triangle, double& dist2) const
{
  triangle = Invalid;
  dist2 = std::numeric_limits<double>::infinity();
  Vec3 q;
  for (size_t i = 0; i < Tris.size(); ++i)
  {
    const auto& t = Tris[i];
    double d = closestOnTriangle(p, Points[t[0]], Points[t[1]], Points[t[2]], q);
    if (d < dist2)
    {
      dist2 = d;
      triangle = static_cast<int>(i);
    }
  }
}

int dropRepeatedVertexFaces(std::vector<std::array<int, 3>>& tris)
{
  size_t w = 0;
  for (size_t i = 0; i < tris.size(); ++i)
  {
    const auto& t = tris[i];
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
      tris[w++] = t;
  }
  int removed = static_cast<int>(tris.size() - w);
  tris.resize(w);
  return removed;
}

namespace
{
constexpr double Inf = std::numeric_limits<double>::infinity();
// Most bisections one triangle's certificate may use. Refinement concentrates where the bound is tight
// (along a fold or a split line), so a deep limit stays cheap; a triangle that needs more is not
// certified, which only costs a rejected operator.
constexpr int PieceBudget = 2048;
constexpr double CertificationMargin = 1e-3;

struct NewTri
{
  int Id;     // the existing face id it keeps (collapses, flips and relocations append no face)
  int V[3];   // vertex ids
  Vec3 Ref[2]; // unit normals the new face must not flip against (zero = none)
};

struct Proposal
{
  int Moved = Invalid; // existing vertex that moves (collapse survivor, relocation)
  Vec3 MovedPos;
  std::vector<int> OldFaces;
  std::vector<NewTri> Tris;
  void clear()
  {
    Moved = Invalid;
    OldFaces.clear();
    Tris.clear();
  }
};

struct VInfo
{
  double D = 0; // distance to the input (exact, from the query)
  int F = Invalid; // closest input triangle
};

// Candidate remesh triangle for certifying an input face.
struct Cand
{
  Vec3 A, B, C;
  int Ref; // >= 0 existing face id, < 0 -(k+1) index into Proposal::Tris
  Vec3 Center = Vec3::Zero();
  double Radius = 0; // bounding sphere, to skip candidates that cannot be within the bound
  PreparedTriangle T; // for the many distance evaluations of one certificate
  Cand(const Vec3& a, const Vec3& b, const Vec3& c, int ref)
    : A(a)
    , B(b)
    , C(c)
    , Ref(ref)
    , T(a, b, c)
  {
    Center = (a + b + c) / 3.0;
    Radius = std::sqrt(std::max(
      { (a - Center).squaredNorm(), (b - Center).squaredNorm(), (c - Center).squaredNorm() }));
  }
  double distance(const Vec3& x) const { return std::sqrt(T.closest(x)); }
};

// A fan triangle (v, A, B) of a wedge bound, and the id its distance function is called with.
struct FanTri
{
  Vec3 A, B;
  int Id;
};
constexpr int MaxFan = 16;

// Upper bound of the distance from the triangle q to the fan `tris` around v (at most MaxFan
// triangles), from wedges around the axis (v, n) (ebrGeometry.h: fanWedges, fillFanGaps,
// wedgeBound), each bounded by dist(id, x); Inf where the fan gives no partition. `used` gets the
// ids the bound rests on (nused of them, at most 4 MaxFan): those of the wedges that meet q.
template <class F>
double fanBound(const Vec3 q[3], const Vec3& v, const Vec3& n, const FanTri* tris, int nt, F&& dist,
  double stop, int* used, int& nused)
{
  nused = 0;
  if (nt > MaxFan)
    return Inf;
  Vec3 ring[MaxFan];
  int pair[MaxFan][2], nr = 0;
  for (int t = 0; t < nt; ++t)
    for (int u = 0; u < 2; ++u)
    {
      const Vec3& x = u == 0 ? tris[t].A : tris[t].B;
      int r = -1;
      for (int k = 0; k < nr && r < 0; ++k)
        if (ring[k] == x)
          r = k;
      if (r < 0)
      {
        if (nr == MaxFan)
          return Inf;
        ring[nr] = x;
        r = nr++;
      }
      pair[t][u] = r;
    }
  Vec3 rays[4 * MaxFan];
  int first[2 * MaxFan], second[2 * MaxFan], cand[4 * MaxFan];
  const int nw = fanWedges(v, n, ring, nr, rays, first, second);
  if (nw == 0)
    return Inf;
  // each wedge between the two rays of a fan triangle is bounded by that triangle; a gap (a
  // boundary, or a fan triangle that is not a candidate) by its neighbours'
  bool any = false;
  for (int s = 0; s < nw; ++s)
  {
    cand[s] = -1;
    for (int t = 0; t < nt; ++t)
      if ((pair[t][0] == first[s] && pair[t][1] == second[s]) ||
        (pair[t][0] == second[s] && pair[t][1] == first[s]))
        cand[s] = tris[t].Id;
    any = any || cand[s] >= 0;
  }
  const int nb = any ? fillFanGaps(v, n, rays, cand, nw) : 0;
  if (nb == 0)
    return Inf;
  bool meets[4 * MaxFan];
  const double b = wedgeBound(
    q, v, n, rays, nb, [&](int s, const Vec3& x) { return dist(cand[s], x); }, stop, meets);
  if (!(b <= stop))
    return b; // (stopped early: not a bound to keep, and its wedges are not all known)
  for (int s = 0; s < nb; ++s)
    if (meets[s] && std::find(used, used + nused, cand[s]) == used + nused)
      used[nused++] = cand[s];
  return nused > 0 ? b : Inf;
}

struct Certificate
{
  std::vector<double> TriBound;            // per Proposal::Tris, remesh-to-input bound
  std::vector<int> Affected;               // input faces re-certified
  std::vector<double> AffectedBound;       // their bounds
  std::vector<std::vector<int>> Witnesses; // their witness refs (Cand::Ref convention)
  VInfo MovedInfo;
};

// A pause in a spin loop; after SpinsBeforeYield of them, a yield (a waited-for thread may be
// descheduled: more threads than cores, or another process). 20,000 pauses are about 0.4 ms on
// the project's machine (x86).
constexpr int SpinsBeforeYield = 20000;
inline void cpuRelax(int spins = 0)
{
  if (spins > SpinsBeforeYield)
  {
    std::this_thread::yield();
    return;
  }
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

// Tasks of one certify() call on several threads: run(n, task) runs task(j, lane) for j in [0, n),
// each on whichever thread claims it first, the calling thread included (lane 0; helpers are
// lanes 1...). A task returns false to fail the batch; the tasks not started then are skipped.
// Each task writes only its own results, so what a batch computes does not depend on the number
// of threads or on which thread ran which task.
//
// The helpers wait between batches spinning for a while (in the hot loops a batch follows the last
// within tens of microseconds), then asleep on a condition variable. A task is claimed by a
// compare-and-swap on one word that holds the batch's generation, its number of tasks and the next
// index, so a helper still leaving one batch cannot claim a task of the next.
class TaskLanes
{
public:
  // A task: a callable bool(int index, int lane), referred to (not copied) for one run().
  struct Task
  {
    const void* Object;
    bool (*Call)(const void*, int, int);
    bool operator()(int index, int lane) const { return Call(Object, index, lane); }
  };
  // Starts threads - 1 helpers, fewer if the system refuses a thread (lanes() says how many).
  explicit TaskLanes(int threads)
  {
    Helpers.reserve(threads > 1 ? threads - 1 : 0); // (no reallocation below: a thread is not moved)
    for (int lane = 1; lane < threads; ++lane)
    {
      try
      {
        Helpers.emplace_back([this, lane] { helper(lane); });
      }
      catch (const std::system_error&)
      {
        break; // (no thread was started for this lane)
      }
    }
  }
  ~TaskLanes()
  {
    Stop = true;
    {
      std::lock_guard<std::mutex> lock(Mx);
    }
    Cv.notify_all();
    for (auto& t : Helpers)
      t.join();
  }
  TaskLanes(const TaskLanes&) = delete;
  TaskLanes& operator=(const TaskLanes&) = delete;
  int lanes() const { return 1 + static_cast<int>(Helpers.size()); }
  // Whether a task of the batch running now has failed (the others may stop early).
  bool failed() const { return Failed.load(); }
  // True if no task failed. Rethrows (on this thread) what a helper's task threw (a task that
  // would have thrown after another failed may have been skipped: then nothing is thrown).
  template <class F>
  bool run(int n, const F& f)
  {
    const Task task{ &f, [](const void* o, int index, int lane) {
                      return (*static_cast<const F*>(o))(index, lane);
                    } };
    Failed = false;
    if (Helpers.empty() || n < 2 || n >= (1 << 20))
    {
      for (int j = 0; j < n; ++j)
        if (!task(j, 0))
          return false;
      return true;
    }
    Current = &task;
    Done = 0;
    Gen = (Gen + 1) & 0xffffff;
    Word.store(pack(Gen, n, 0));
    if (Sleeping.load() > 0)
    {
      {
        std::lock_guard<std::mutex> lock(Mx);
      }
      Cv.notify_all();
    }
    drain(Gen, 0);
    for (int spins = 0; Done.load() < n; ++spins)
      cpuRelax(spins); // (the last tasks, on helpers)
    Current = nullptr;
    if (Error)
    {
      std::exception_ptr e = Error;
      Error = nullptr;
      std::rethrow_exception(e);
    }
    return !Failed.load();
  }

private:
  static uint64_t pack(uint64_t gen, uint64_t n, uint64_t next) { return (gen << 40) | (n << 20) | next; }
  // Claims and runs tasks of generation `gen` until none is left.
  void drain(uint64_t gen, int lane)
  {
    for (;;)
    {
      uint64_t w = Word.load();
      const uint64_t n = (w >> 20) & 0xfffff, next = w & 0xfffff;
      if ((w >> 40) != gen || next >= n)
        return;
      if (!Word.compare_exchange_weak(w, w + 1))
        continue;
      // (the batch cannot end, nor Current change, before this claimed task is counted done)
      if (!Failed.load())
      {
        try
        {
          if (!(*Current)(static_cast<int>(next), lane))
            Failed = true;
        }
        catch (...)
        {
          std::lock_guard<std::mutex> lock(Mx);
          if (!Error)
            Error = std::current_exception();
          Failed = true;
        }
      }
      Done.fetch_add(1);
    }
  }
  void helper(int lane)
  {
    uint64_t seen = 0;
    for (;;)
    {
      int spins = 0;
      while ((Word.load() >> 40) == seen && !Stop.load())
      {
        if (++spins < SpinsBeforeYield) // (then asleep)
        {
          cpuRelax();
          continue;
        }
        std::unique_lock<std::mutex> lock(Mx);
        ++Sleeping;
        Cv.wait(lock, [&] { return (Word.load() >> 40) != seen || Stop.load(); });
        --Sleeping;
        spins = 0;
      }
      if (Stop.load())
        return;
      seen = Word.load() >> 40;
      drain(seen, lane);
    }
  }
  std::vector<std::thread> Helpers;
  // (the claimed word and the done count on their own cache lines: both threads write them)
  alignas(64) std::atomic<uint64_t> Word{ 0 };
  alignas(64) std::atomic<int> Done{ 0 };
  alignas(64) std::atomic<int> Sleeping{ 0 };
  std::atomic<bool> Failed{ false }, Stop{ false };
  uint64_t Gen = 0;
  const Task* Current = nullptr;
  std::exception_ptr Error;
  std::mutex Mx;
  std::condition_variable Cv;
};

struct HeapEntry
{
  double Key;
  int Id;
  int Stamp;
  bool operator>(const HeapEntry& o) const
  {
    if (Key != o.Key)
      return Key > o.Key;
    return Id > o.Id;
  }
};
using MinHeap = std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<HeapEntry>>;

class Remesher
{
public:
  Remesher(const std::vector<Vec3>& pts, const std::vector<std::array<int, 3>>& tris,
    const ClosestPointQuery& q, const Options& opt, Result& res)
    : InP(pts)
    , InT(tris)
    , Q(q)
    , Opt(opt)
    , Res(res)
    , S(res.stats)
  {
  }

  bool run();
  double meshMinAngle() const // (over the faces of M; 180 without faces)
  {
    double m = 180;
    for (int f = 0; f < M.faceCapacity(); ++f)
      if (!M.isDeletedFace(f))
        m = std::min(m, faceMinAngle(f));
    return m;
  }
  bool anyFaceBelowTheta() const
  {
    for (int f = 0; f < M.faceCapacity(); ++f)
      if (!M.isDeletedFace(f) && faceMinAngle(f) < Theta)
        return true;
    return false;
  }

private:
  // ---- phases
  bool setUp();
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
      Changed.resize(M.vertexCapacity(), 0);
    Changed[v] = 1;
  }
  enum class Scope
  {
    Everywhere,      // every vertex
    AroundSurvivors, // the coarsening's survivors and their neighbours
    WhereChanged     // the vertices markChanged() marked
  };
  void anglePass();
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
    return M.position(v);
  }
  Vec3 faceNormal(int f) const;
  double faceMinAngle(int f) const;
  bool checkGeometry(const Proposal& p, double& newMin) const;
  double oldMinAngle(const Proposal& p) const;
  double ringMinAngle(int v, std::vector<int>& tmp) const; ///< smallest angle of the faces around v
  double ringMinAngle(int v) const { return ringMinAngle(v, TmpFaces); }
  struct OpScratch;
  // An axis-aligned box, closed: two boxes that share a point meet.
  struct Box
  {
    Vec3 Lo = Vec3::Constant(Inf), Hi = Vec3::Constant(-Inf);
    void add(const Vec3& p)
    {
      Lo = Lo.cwiseMin(p);
      Hi = Hi.cwiseMax(p);
    }
    bool meets(const Box& o) const
    {
      return !((Lo.array() > o.Hi.array()).any() || (Hi.array() < o.Lo.array()).any());
    }
  };
  /// `x`: the scratch of the thread that decides (see OpScratch); `read` (if given) grows by every
  /// place of the remesh the decision looked at beyond the proposal's own faces.
  bool certify(const Proposal& p, Certificate& c, OpScratch& x, Box* read = nullptr);
  bool certify(const Proposal& p, Certificate& c) { return certify(p, c, Op[0]); }
  void prepareInputFaces(const Proposal& p, Certificate& c, OpScratch& x);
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
  VInfo queryPoint(const Vec3& x) const
  {
    VInfo r;
    double d2;
    auto lock = lockQuery();
    Q.closest(x, r.F, d2);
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
  VInfo queryNear(const Vec3& x, int hint, int hint2 = Invalid, int hint3 = Invalid,
    bool exactIfFar = true, int lane = 0) const;
  double boundRemeshTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const VInfo& ia,
    const VInfo& ib, const VInfo& ic, double limit, double tol, int lane = 0) const;
  struct RPiece
  {
    Vec3 Q[3];
    VInfo I[3];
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
  double prismBound(const Vec3 q[3], const VInfo ci[3], double stop, int lane) const;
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
  mutable std::vector<Scratch> Sc = std::vector<Scratch>(1);
  long long isum(long long Scratch::*m) const
  {
    long long n = 0;
    for (const auto& x : Sc)
      n += x.*m;
    return n;
  }
  // Stamp of the distance rows of one certify() call (OpScratch::VRow): unique over all calls, also
  // when two decide at once, since each lane's rows are kept under it.
  std::atomic<int> VRowCounter{ 0 };
  /// `vrow`: with sharedRows, the certify() call's stamp of its rows (OpScratch::VRow).
  /// `keep` (if given): the box of the faces a proposal replaces, where face t's
  /// old certificate (InErr[t], InWit[t]) held before it. A piece farther than InErr[t] from that
  /// box keeps its old bound unrefined (a kept piece) and `*kept` is set: the caller must then add
  /// t's old witnesses that stay (see certifyInputFace()).
  double boundInputTriangle(int t, const std::vector<Cand>& cands, double limit, double tol,
    std::vector<int>& witnesses, int lane, bool sharedRows = false, int vrow = 0,
    const Box* keep = nullptr, bool* kept = nullptr);
  double inputDistanceTo(const Vec3& x, int tri) const { return std::sqrt(InTri[tri].closest(x)); }
  std::vector<PreparedTriangle> InTri; // the input triangles, prepared for closest-point queries
  /// `hint2`, `hint3`: more faces to start from (or Invalid); `found` (if given): the face the
  /// projection landed on (Invalid if none), a good hint for a point nearby.
  Vec3 projectToInput(const Vec3& x, int hint, int hint2 = Invalid, int hint3 = Invalid, int* found = nullptr) const;

  // ---- queues
  void pushFace(int f);
  void pushEdgesAround(int v);
  bool reportProgress(double f);

  const std::vector<Vec3>& InP;
  const std::vector<std::array<int, 3>>& InT;
  const ClosestPointQuery& Q;
  Options Opt;
  Result& Res;
  Stats& S;

  Mesh M;
  double Delta = 0;
  double Theta = 0;
  std::vector<std::array<int, 3>> InAdj;
  std::vector<int> InVFStart, InVF; // input vertex -> faces (compressed rows)
  std::vector<Vec3> InCenter;       // input triangle bounding spheres
  std::vector<double> InRadius;
  std::vector<VInfo> VI;
  std::vector<double> FErr;
  std::vector<std::vector<int>> InWit;
  std::vector<double> InErr;
  std::vector<std::vector<int>> Refs;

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
    return !M.isDeletedFace(f) && faceMinAngle(f) < Theta;
  }
  long long Ops = 0, MaxOps = 0;
  int MaxV = 0;
  bool Aborted = false;
  // Debugging aid: EBR_TRACE=1 prints phase timings and certificate counters to stderr, 2 also every
  // iteration of the angle pass and every failed split.
  int Trace = std::getenv("EBR_TRACE") ? std::atoi(std::getenv("EBR_TRACE")) : 0;
  double ProgressLo = 0, ProgressHi = 1;

  // Uniform hash grid of the remesh faces' bounding boxes, for the self-intersection constraint.
  // (An unordered map is fine here: it only answers "is there a crossing face", never an order.)
  double GridH = 1;
  Vec3 GridO = Vec3::Zero();
  std::unordered_map<uint64_t, std::vector<int>> Grid;
  std::vector<std::vector<uint64_t>> GridKeys; // per face, the cells it is in
  void gridCells(const Vec3& a, const Vec3& b, const Vec3& c, std::vector<uint64_t>& keys) const;
  void gridInsert(int f);
  void gridRebuild();
  double GridExtent = 1;
  int GridFaces = 0;
  void gridRemove(int f);
  struct CrossScratch;
  bool crossesOtherFaces(const Proposal& p, CrossScratch& x);
  bool crossedBefore(const Proposal& p, int g, double eps, double tol, bool proper) const;
  // Whether faces f and g of the remesh cross (`proper`: trianglesCross()) or meet
  // (trianglesMeet()): the test of crossedBefore() and oldPairCrossed().
  bool facesMet(int f, int g, double eps, double tol, bool proper) const
  {
    auto fv = M.faceVertices(f), gv = M.faceVertices(g);
    const Vec3 tp[3] = { M.position(fv[0]), M.position(fv[1]), M.position(fv[2]) };
    const Vec3 up[3] = { M.position(gv[0]), M.position(gv[1]), M.position(gv[2]) };
    return proper ? trianglesCross(tp, up, eps) : trianglesMeet(tp, up, eps, tol, sharedCorners(fv, gv));
  }
  bool oldPairCrossed(const Proposal& p, int i, int j, double eps, double tol, bool proper) const;
  // How many corners of two faces are one vertex, or copies of one on a seam (trianglesMeet()'s
  // sharedIds): corners that only coincide in position are not shared, they touch.
  template <class A, class B>
  int sharedCorners(const A& a, const B& b) const
  {
    int n = 0;
    for (int u : a)
      for (int w : b)
        n += M.sameSurfaceVertex(u, w) ? 1 : 0;
    return n;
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
    };
    std::vector<Geometry> Tri;
  };

  // What deciding an operator writes (certify(), its tasks' shared inputs, the proposal helpers),
  // one per thread that decides: Op[0] is the calling thread's, which every operator uses; the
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
  std::vector<OpScratch> Op = std::vector<OpScratch>(1);
  long long osum(long long OpScratch::*m) const
  {
    long long n = 0;
    for (const auto& x : Op)
      n += x.*m;
    return n;
  }
  double osec(int k) const
  {
    double t = 0;
    for (const auto& x : Op)
      t += x.PhaseSec[k];
    return t;
  }
  void addFace(Box& b, int f) const
  {
    for (int v : M.faceVertices(f))
      b.add(M.position(v));
  }
  void addInputFace(Box& b, int t) const
  {
    for (int v : InT[t])
      b.add(InP[v]);
  }
  // Adds every vertex of the faces around v0 and v1 (v1 may be Invalid) and every neighbour of
  // those: the corners of the faces around v0, v1 and around their neighbours.
  void addTwoRings(int v0, int v1, OpScratch& x, Box& b) const
  {
    x.fit(M.faceCapacity(), M.vertexCapacity(), static_cast<int>(InT.size()));
    const int seen = ++x.ScreenStampNow; // (the stamp of the ring's vertices)
    for (int v : { v0, v1 })
    {
      if (v == Invalid)
        continue;
      M.vertexFaces(v, x.TmpFaces);
      for (int f : x.TmpFaces)
        for (int u : M.faceVertices(f))
          if (x.ScreenStamp[u] != seen)
          {
            x.ScreenStamp[u] = seen;
            x.Ring.push_back(u);
          }
    }
    for (int u : x.Ring)
    {
      b.add(M.position(u));
      M.outgoing(u, x.TmpFaces);
      for (int o : x.TmpFaces)
        b.add(M.position(M.to(o)));
    }
    x.Ring.clear();
  }
  // Adds v0, v1 and their neighbours (a box inside that of addTwoRings()).
  void addOneRings(int v0, int v1, std::vector<int>& tmp, Box& b) const
  {
    for (int v : { v0, v1 })
    {
      b.add(M.position(v));
      M.outgoing(v, tmp);
      for (int o : tmp)
        b.add(M.position(M.to(o)));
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
  // The tasks of one certify() call of a batch's decision (OpScratch::Inline), which its lane
  // puts on the Board for the other lane to take some of. Each task writes its own results, as
  // with TaskLanes, so who ran which does not change what the call decides.
  struct SharedBatch
  {
    const void* Object = nullptr;
    bool (*Call)(const void*, int, int) = nullptr;
    int N = 0;
    std::atomic<int> Next{ 0 }, Done{ 0 };
    std::atomic<bool> Failed{ false };
    std::exception_ptr Error; // (the first a task threw; written once, under ErrorLock)
    std::atomic<bool> ErrorLock{ false };
    // Takes and runs tasks until none is left; after a failure the rest are only counted.
    void drain(int lane)
    {
      for (;;)
      {
        const int j = Next.fetch_add(1);
        if (j >= N)
          return;
        if (!Failed.load())
        {
          try
          {
            if (!Call(Object, j, lane))
              Failed = true;
          }
          catch (...)
          {
            if (!ErrorLock.exchange(true))
              Error = std::current_exception();
            Failed = true;
          }
        }
        Done.fetch_add(1);
      }
    }
  };
  // Per lane: the batch it has open (or null), and how many other lanes are looking at it (the
  // lane closes it, then waits for them to leave, before the batch goes out of scope).
  std::atomic<SharedBatch*> Board[MaxThreads] = {};
  std::atomic<int> Helping[MaxThreads] = {};

  // Decides items 0...n-1 of a batch on every lane, each decision alone on its lane (OpScratch
  // Inline): a lane takes the next item not taken until none is left, then helps with the
  // certificate tasks of the other lanes' decisions until those are done too. decided[i]: 1 no,
  // 2 yes. (Which lane decides what changes nothing: a decision reads the mesh, which no decision
  // writes, and writes its own Decision and its lane's scratch.)
  template <class F>
  void decideBatch(int n, int* decided, const F& decide)
  {
    std::atomic<int> taken{ 0 }, deciding{ 0 };
    const int lanes = Lanes->lanes();
    Lanes->run(lanes, [&](int, int lane) {
      OpScratch& x = Op[lane];
      {
        struct InlineScope
        {
          bool& Flag;
          std::atomic<int>& Count;
          ~InlineScope()
          {
            Flag = false;
            Count.fetch_sub(1);
          }
        } scope{ x.Inline, deciding };
        deciding.fetch_add(1);
        x.Inline = true; // (no task batches of its own: every lane is deciding)
        for (int i; (i = taken.fetch_add(1)) < n;)
          decided[i] = decide(i, x) ? 2 : 1;
      }
      for (int spins = 0; deciding.load() > 0; ++spins)
      {
        bool helped = false;
        for (int other = 0; other < lanes; ++other)
        {
          if (other == lane)
            continue;
          Helping[other].fetch_add(1);
          if (SharedBatch* b = Board[other].load())
          {
            b->drain(lane);
            helped = true;
          }
          Helping[other].fetch_sub(1);
        }
        if (!helped)
          cpuRelax(spins);
      }
      return true;
    });
  }

  // Decides items 0...n-1 of a batch: with several lanes and items by decideBatch(), else in
  // order on this thread.
  template <class F>
  void decideAll(int n, int* decided, const F& decide)
  {
    if (n > 1 && Lanes->lanes() > 1)
      decideBatch(n, decided, decide);
    else
      for (int i = 0; i < n; ++i)
        decided[i] = decide(i, Op[0]) ? 2 : 1;
  }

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
  Decision CQ; // (tryCollapse(), tryRelocate(), relocateForQuality(): one at a time)
  // The batches of collapsePass(), anglePass() and finalRelocation(): at most Batch edges, faces or
  // vertices decided at once, chosen among the next Lookahead * Batch; their decisions; the boxes
  // of what each operator made in a batch changed; the queue entries set aside.
  static constexpr int Batch = 16, Lookahead = 3;
  Decision CB[Batch];
  std::vector<Box> Wrote;
  HeapEntry Aside[Lookahead * Batch];
  // Whether the footprint b meets none of the batch's first n footprints (CB[k].Read, which the
  // decisions start from).
  bool apartFromBatch(const Box& b, int n) const
  {
    for (int k = 0; k < n; ++k)
      if (CB[k].Read.meets(b))
        return false;
    return true;
  }
  // Whether the decision CB[i] is still the one it would be now: no box of what the batch's
  // operators made so far meets the box of what it read.
  bool stillHolds(int i) const
  {
    for (const Box& w : Wrote)
      if (w.meets(CB[i].Read))
        return false;
    return true;
  }
  // Whether collapsePass(), anglePass() and finalRelocation() decide batches (on one lane too: the
  // batches make the result, so every lane count has them). Not with seams: a seam vertex's copies
  // are read through the link condition, which the boxes do not follow.
  bool Batches = false;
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

// ================================================================================================
// Phase 1: the half-edge copy of the input
// The input's own structures (setUp()): face adjacency, vertex -> faces, prepared triangles and
// their bounding spheres, the crossing grid's origin and extent.
void Remesher::indexInput()
{
  const int nt = static_cast<int>(InT.size());
  // input face adjacency across edges (manifold: at most one neighbour per edge)
  InAdj.assign(nt, { Invalid, Invalid, Invalid });
  {
    std::vector<std::array<int, 4>> uses;
    uses.reserve(3 * nt);
    for (int f = 0; f < nt; ++f)
      for (int k = 0; k < 3; ++k)
      {
        int a = InT[f][k], b = InT[f][(k + 1) % 3];
        uses.push_back({ std::min(a, b), std::max(a, b), f, k });
      }
    sortByLeadingKey(uses, static_cast<int>(InP.size()), [](const std::array<int, 4>& u) { return u[0]; });
    for (size_t i = 0; i + 1 < uses.size(); ++i)
      if (uses[i][0] == uses[i + 1][0] && uses[i][1] == uses[i + 1][1])
      {
        InAdj[uses[i][2]][uses[i][3]] = uses[i + 1][2];
        InAdj[uses[i + 1][2]][uses[i + 1][3]] = uses[i][2];
      }
  }
  InVFStart.assign(InP.size() + 1, 0);
  for (const auto& t : InT)
    for (int v : t)
      ++InVFStart[v + 1];
  for (size_t i = 0; i < InP.size(); ++i)
    InVFStart[i + 1] += InVFStart[i];
  InVF.assign(InVFStart.back(), 0);
  {
    std::vector<int> fill(InVFStart.begin(), InVFStart.end() - 1);
    for (int f = 0; f < nt; ++f)
      for (int v : InT[f])
        InVF[fill[v]++] = f;
  }
  InTri.resize(nt);
  for (int f = 0; f < nt; ++f)
    InTri[f] = PreparedTriangle(InP[InT[f][0]], InP[InT[f][1]], InP[InT[f][2]]);
  InCenter.resize(nt);
  InRadius.resize(nt);
  for (int f = 0; f < nt; ++f)
  {
    const Vec3 &a = InP[InT[f][0]], &b = InP[InT[f][1]], &c = InP[InT[f][2]];
    InCenter[f] = (a + b + c) / 3.0;
    InRadius[f] = std::sqrt(std::max({ (a - InCenter[f]).squaredNorm(),
      (b - InCenter[f]).squaredNorm(), (c - InCenter[f]).squaredNorm() }));
  }
  if (nt > 0)
  {
    Vec3 lo = InP[InT[0][0]], hi = lo;
    for (const auto& t : InT)
      for (int v : t)
      {
        lo = lo.cwiseMin(InP[v]);
        hi = hi.cwiseMax(InP[v]);
      }
    // (the crossing grid's cell follows the remesh's mean edge length: gridRebuild())
    GridO = lo;
    GridExtent = (hi - lo).maxCoeff();
  }
}

bool Remesher::setUp()
{
  Theta = Opt.minAngle;
  // Certificates are made for a bound 0.1% below the user's: it absorbs floating-point rounding of
  // the certificate arithmetic many times over, and lets an independent checker working at 1e-6 of
  // the diagonal decide "within the bound" instead of "undecided".
  Delta = Opt.maxError * (1.0 - CertificationMargin);
  S.inputFaces = static_cast<int>(InT.size());
  // The half-edge copy, the input's own structures and the query's (a locator) do not depend on
  // each other: three tasks, the longest first.
  Mesh::BuildReport rep;
  Lanes->run(3, [&](int j, int) {
    if (j == 0)
      rep = M.fromTriangles(InP, InT);
    else if (j == 1)
      Q.prepare();
    else
      indexInput();
    return true;
  });
  if (!rep.ok)
  {
    Res.message = rep.message;
    return false;
  }
  if (rep.degenerateFaces > 0)
  {
    Res.message = "input triangles repeat a vertex; call dropRepeatedVertexFaces() first";
    return false;
  }
  {
    // seam copies are one input vertex
    std::vector<int> orig;
    for (int v = 0; v < M.vertexCapacity(); ++v)
      orig.push_back(M.originalVertex(v));
    std::sort(orig.begin(), orig.end());
    S.inputVertices = static_cast<int>(std::unique(orig.begin(), orig.end()) - orig.begin());
  }
  S.seamEdges = rep.seamEdges;
  S.reorientedFaces = rep.reorientedFaces;
  {
    bool copies = false;
    for (int v = 0; v < M.vertexCapacity() && !copies; ++v)
      copies = M.nextCopy(v) != v;
    Batches = !copies;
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
  const int nt = static_cast<int>(InT.size());
  // every mesh face is a copy of input face with the same id
  FErr.assign(M.faceCapacity(), 0.0);
  Refs.assign(M.faceCapacity(), {});
  InWit.assign(nt, {});
  InErr.assign(nt, 0.0);
  for (int f = 0; f < nt; ++f)
  {
    InWit[f].push_back(f);
    Refs[f].push_back(f);
  }
  VI.assign(M.vertexCapacity(), VInfo());
  for (int v = 0; v < M.vertexCapacity(); ++v)
  {
    M.vertexFaces(v, TmpFaces);
    VI[v].D = 0;
    VI[v].F = TmpFaces.empty() ? Invalid : TmpFaces[0];
  }
  for (auto& x : Sc)
    x.PatchStamp.assign(nt, 0);
  for (auto& x : Op)
    x.fit(M.faceCapacity(), M.vertexCapacity(), nt);
  GridKeys.assign(M.faceCapacity(), {});
  gridRebuild();
  S.inputMinAngle = nt > 0 ? meshMinAngle() : 0;
  MaxV = Opt.maxVertices > 0 ? Opt.maxVertices : 4 * S.inputVertices + 1000;
  MaxOps = Opt.maxOperations > 0 ? Opt.maxOperations : 50LL * nt + 10000;
  return true;
}

// ================================================================================================
// Geometry helpers
Vec3 Remesher::faceNormal(int f) const
{
  auto v = M.faceVertices(f);
  const Vec3 &a = M.position(v[0]), &b = M.position(v[1]), &c = M.position(v[2]);
  Vec3 n = (b - a).cross(c - a);
  double l = n.norm();
  return l > 0 ? Vec3(n / l) : Vec3(Vec3::Zero());
}

double Remesher::faceMinAngle(int f) const
{
  auto v = M.faceVertices(f);
  return minAngle(M.position(v[0]), M.position(v[1]), M.position(v[2]));
}

double Remesher::ringMinAngle(int v, std::vector<int>& tmp) const
{
  M.vertexFaces(v, tmp);
  double m = 180;
  for (int f : tmp)
    m = std::min(m, faceMinAngle(f));
  return m;
}

double Remesher::oldMinAngle(const Proposal& p) const
{
  double m = 180;
  for (int f : p.OldFaces)
    m = std::min(m, faceMinAngle(f));
  return m;
}

// Geometry constraint: no new face is degenerate or flipped against the faces it replaces.
bool Remesher::checkGeometry(const Proposal& p, double& newMin) const
{
  constexpr double FoldCos = 0.2; // new normals stay within ~78 degrees of the old ones
  newMin = 180;
  for (const auto& t : p.Tris)
  {
    Vec3 a = pos(p, t.V[0]), b = pos(p, t.V[1]), c = pos(p, t.V[2]);
    Vec3 n = (b - a).cross(c - a);
    double l2 = std::max({ (a - b).squaredNorm(), (b - c).squaredNorm(), (c - a).squaredNorm() });
    double nl = n.norm();
    if (!(nl > 1e-12 * l2))
      return false;
    n /= nl;
    for (const auto& r : t.Ref)
      if (r.squaredNorm() > 0 && n.dot(r) < FoldCos)
        return false;
    newMin = std::min(newMin, minAngle(a, b, c));
  }
  return true;
}

VInfo Remesher::queryNear(const Vec3& x, int hint, int hint2, int hint3, bool exactIfFar, int lane) const
{
  std::vector<int>& nearIds = Sc[lane].NearIds;
  VInfo r;
  r.F = Invalid;
  r.D = Inf;
  int feat = Inside;
  auto eval = [&](int g, int& ft) {
    return std::sqrt(InTri[g].closest(x, nullptr, &ft));
  };
  for (int h : { hint, hint2, hint3 })
    if (h != Invalid && h != r.F)
    {
      int ft;
      double d = eval(h, ft);
      if (d < r.D)
      {
        r.D = d;
        r.F = h;
        feat = ft;
      }
    }
  if (r.F == Invalid)
    return queryPoint(x);
  // Descent to a local minimum of the distance over the input: from the current face, move to the
  // neighbour across the edge, or around the corner, where the closest point sits, while that is
  // strictly closer. Each step looks at one to a handful of faces.
  for (int step = 0; step < 256 && feat != Inside; ++step)
  {
    int best = r.F, bestFeat = feat;
    double bd = r.D;
    auto consider = [&](int g) {
      if (g == Invalid || g == r.F)
        return;
      int ft;
      double d = eval(g, ft);
      if (d < bd || (d == bd && g < best))
      {
        bd = d;
        best = g;
        bestFeat = ft;
      }
    };
    if (feat >= OnAB)
      consider(InAdj[r.F][feat - OnAB]);
    else
    {
      const int v = InT[r.F][feat - AtA];
      for (int i = InVFStart[v]; i < InVFStart[v + 1]; ++i)
        consider(InVF[i]);
    }
    if (best == r.F || !(bd < r.D))
      break;
    r.F = best;
    r.D = bd;
    feat = bestFeat;
  }
  if (r.D > Delta && exactIfFar)
  {
    // would be a rejection: let the exact query decide whether a closer face was missed
    auto lock = lockQuery();
    if (Q.trianglesNear(x, Delta, nearIds))
    {
      lock = std::unique_lock<std::mutex>(); // (nearIds is this thread's)
      // (the locator's candidates, measured with the kernel every other distance here uses)
      for (int g : nearIds)
        if (g >= 0 && g < static_cast<int>(InTri.size()))
        {
          const double reach = std::min(r.D, Delta) + InRadius[g];
          if ((x - InCenter[g]).squaredNorm() > reach * reach)
            continue; // (its bounding sphere is farther than the best so far)
          int ft;
          const double d = eval(g, ft);
          // (ties to the smaller id: the locator's order of candidates depends on its bins)
          if (d < r.D || (d == r.D && g < r.F))
          {
            r.D = d;
            r.F = g;
          }
        }
      return r;
    }
    int f;
    double d2;
    if (Q.closestWithin(x, Delta, f, d2) && f != Invalid && std::sqrt(d2) < r.D)
    {
      r.F = f;
      r.D = std::sqrt(d2);
    }
  }
  return r;
}

// Projection for the optimisation targets: a good local answer is all they need (whatever comes of it
// is certified afterwards), so no exact query.
Vec3 Remesher::projectToInput(const Vec3& x, int hint, int hint2, int hint3, int* found) const
{
  VInfo i = queryNear(x, hint, hint2, hint3, false);
  if (found)
    *found = i.F;
  if (i.F == Invalid)
    return x;
  const auto& t = InT[i.F];
  Vec3 q;
  closestOnTriangle(x, InP[t[0]], InP[t[1]], InP[t[2]], q);
  return q;
}

// ================================================================================================
// Certified error measure (section 2.1 of the paper, with bounds instead of samples)

// Remesh-to-input: over a piece (a sub-triangle), max d(x, M_I) <= min_T max_i d(q_i, T) (the distance
// to one input triangle T is convex) and <= max_i d(q_i, M_I) + longest_edge / sqrt(3) (1-Lipschitz).
// Refinement is best first: the piece with the largest upper bound is split longest-edge next, so the
// maximum of the frontier's upper bounds is a valid bound at every moment. It stops when that maximum
// is within `limit` and within `tol` of the largest distance seen (a true lower bound), when a corner
// is farther than `limit` (a proven violation), or when depth or budget run out.
void Remesher::evalRemeshPiece(RPiece& pc, double limit, double tol, int lane) const
{
  Scratch& s = Sc[lane];
  const Vec3* q = pc.Q;
  pc.Lower = std::max({ pc.I[0].D, pc.I[1].D, pc.I[2].D });
  double upper = pc.Lower + coverRadius(q[0], q[1], q[2]);
  // good enough already (or hopeless): the convexity bound cannot change the decision
  const double enough = std::max(pc.Lower + tol, pc.Lower);
  if ((upper <= limit && upper <= enough) || pc.Lower > limit)
  {
    pc.Upper = upper;
    return;
  }
  // candidates: the input faces closest to the corners (their edge neighbours were measured to cost
  // more than the refinement they save)
  int cand[3];
  int nc = 0;
  auto add = [&](int f) {
    if (f == Invalid)
      return;
    for (int i = 0; i < nc; ++i)
      if (cand[i] == f)
        return;
    cand[nc++] = f;
  };
  for (int j = 0; j < 3; ++j)
    add(pc.I[j].F);

  // distances of the corners to the candidates, computed once each when first needed
  double dist[3][3];
  for (int i = 0; i < nc; ++i)
    for (int j = 0; j < 3; ++j)
      dist[i][j] = pc.I[j].F == cand[i] ? pc.I[j].D : -1.0;
  auto get = [&](int i, int j) {
    if (dist[i][j] < 0)
      dist[i][j] = inputDistanceTo(q[j], cand[i]);
    return dist[i][j];
  };
  for (int i = 0; i < nc; ++i)
  {
    // a triangle can bound the piece only if every corner can be within `upper` of it
    const Vec3& c = InCenter[cand[i]];
    const double reach = InRadius[cand[i]] + upper;
    if ((q[0] - c).squaredNorm() > reach * reach || (q[1] - c).squaredNorm() > reach * reach ||
      (q[2] - c).squaredNorm() > reach * reach)
      continue;
    double m = 0;
    for (int j = 0; j < 3 && m < upper; ++j)
      m = std::max(m, get(i, j));
    upper = std::min(upper, m);
    if (upper <= limit && upper <= enough)
      break;
  }
  // Two adjacent input faces sharing the piece (it straddles their edge): a cut along their hinge
  // bounds the piece with each face on its side. Only tried where it can decide the certificate.
  if (upper > limit && nc >= 2 && pc.Lower <= limit)
  {
    for (int i = 0; i < nc && upper > limit; ++i)
      for (int k = i + 1; k < nc && upper > limit; ++k)
      {
        const int f1 = cand[i], f2 = cand[k];
        int edge = -1;
        for (int e = 0; e < 3; ++e)
          if (InAdj[f1][e] == f2)
            edge = e;
        if (edge < 0)
          continue;
        const auto& t1 = InT[f1];
        const Vec3 &e0 = InP[t1[edge]], &e1 = InP[t1[(edge + 1) % 3]], &p1 = InP[t1[(edge + 2) % 3]];
        const auto& t2 = InT[f2];
        int opp = 0;
        while (opp < 2 && (t2[opp] == t1[edge] || t2[opp] == t1[(edge + 1) % 3]))
          ++opp;
        Vec3 normal;
        if (!hingePlane(e0, e1, p1, InP[t2[opp]], normal))
          continue;
        const double r1[3] = { get(i, 0), get(i, 1), get(i, 2) };
        const double r2[3] = { get(k, 0), get(k, 1), get(k, 2) };
        const double b = cutBound(
          q, r1, r2, e0, normal, [&](const Vec3& x) { return inputDistanceTo(x, f1); },
          [&](const Vec3& x) { return inputDistanceTo(x, f2); }, limit);
        upper = std::min(upper, b);
      }
  }
  // The piece holds an input vertex u (the corners' closest input faces share it), where neither one
  // face nor a hinge bounds it short of refining to the size of delta: wedges around the axis
  // through u along the piece's normal, each bounded by its face of u's fan.
  if (upper > limit && nc >= 2 && pc.Lower <= limit)
  {
    const Vec3 n = (q[1] - q[0]).cross(q[2] - q[0]);
    for (int a = 0; a < 3 && upper > limit && std::isfinite(n.squaredNorm()) && n.squaredNorm() > 0; ++a)
    {
      const int u = InT[cand[0]][a];
      bool common = true;
      for (int i = 1; i < nc; ++i)
        common = common && (InT[cand[i]][0] == u || InT[cand[i]][1] == u || InT[cand[i]][2] == u);
      if (!common || InVFStart[u + 1] - InVFStart[u] > MaxFan)
        continue;
      // (where u is far from the piece's plane, the point of the piece on u's axis is about as far
      // from the fan and the bound cannot succeed: measured to cost more than it saves)
      if (std::abs(n.dot(InP[u] - q[0])) > 0.5 * limit * std::sqrt(n.squaredNorm()))
        continue;
      FanTri fan[MaxFan];
      int nt = 0;
      for (int i = InVFStart[u]; i < InVFStart[u + 1]; ++i)
      {
        const int f = InVF[i];
        const auto& t = InT[f];
        const int k = t[0] == u ? 0 : t[1] == u ? 1 : 2;
        fan[nt++] = { InP[t[(k + 1) % 3]], InP[t[(k + 2) % 3]], f };
      }
      int used[4 * MaxFan], nused = 0;
      ++s.RFans;
      const double b = fanBound(
        q, InP[u], n, fan, nt, [&](int f, const Vec3& x) { return inputDistanceTo(x, f); }, limit,
        used, nused);
      if (nused > 0)
      {
        s.RFanWins += b <= limit;
        upper = std::min(upper, b);
      }
    }
  }
  // The piece spans several input faces: the prism bound over the patch under it.
  if (!(upper <= limit && upper <= enough) && pc.Lower <= limit)
    upper = std::min(upper, prismBound(q, pc.I, upper, lane));
  pc.Upper = upper;
}

// Prism bound of a piece q over a patch of the input seen along q's normal n. Each patch face T
// bounds the part of q over it (clipToPrism: a convex polygon, at whose corners the convex d(., T) is
// largest), and the parts cover q if (1) some part is not empty and (2) every edge of a patch face
// whose projection may meet q's is shared with another patch face lying on its other side (both
// faces not edge-on). Proof of the cover: let U be the union of the patch faces' projections. A
// point of q in U is inside U: inside a face, or on an edge of type (2) (covered from both sides),
// or at a patch vertex inside q, all of whose edges then meet q, so its whole input fan is in the
// patch with each face on the other side of the edge from the last, turning one way by whole
// turns (its neighbourhood is covered). So q and U meet in a set both open and closed in q, which
// is connected: all of q. The patch grows from the corners' closest faces across edges that may
// meet q (at most MaxPatch faces: ebrGeometry.h, prismPatch). Every sign test it relies on is clear
// of rounding by a margin: the sides of each edge are tested with the lengths that edge and apex
// give (a second reader showed that one test per face, at its first corner, let a needle face's
// rounding hide a fold and certify 7e-9 where the distance is 0.4; TestCoreRemesh has the case).
// Returns Inf when it does not apply or its bound exceeds `stop`.
constexpr int MaxPatch = 48;
double Remesher::prismBound(const Vec3 q[3], const VInfo ci[3], double stop, int lane) const
{
  Scratch& s = Sc[lane];
  const Vec3 n = (q[1] - q[0]).cross(q[2] - q[0]);
  if (!(n.squaredNorm() > 0) || !std::isfinite(n.squaredNorm()))
    return Inf;
  ++s.RPrisms;
  if (s.PatchStampNow == std::numeric_limits<int>::max())
  {
    std::fill(s.PatchStamp.begin(), s.PatchStamp.end(), 0);
    s.PatchStampNow = 0;
  }
  const int seeds[3] = { ci[0].F, ci[1].F, ci[2].F };
  auto& patch = s.PatchFaces;
  if (!prismPatch(q, n, InP, InT, InAdj, seeds, 3, MaxPatch, patch, s.PatchStamp, ++s.PatchStampNow))
    return Inf;
  double b = 0;
  bool any = false;
  for (int f : patch)
  {
    const auto& t = InT[f];
    Vec3 poly[16];
    const int np = clipToPrism(q, InP[t[0]], InP[t[1]], InP[t[2]], n, poly);
    any = any || np > 0;
    for (int j = 0; j < np; ++j)
    {
      b = std::max(b, inputDistanceTo(poly[j], f));
      if (!(b <= stop))
        return Inf;
    }
  }
  if (!any)
    return Inf;
  ++s.RPrismWins;
  return b;
}

double Remesher::boundRemeshTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const VInfo& ia,
  const VInfo& ib, const VInfo& ic, double limit, double tol, int lane) const
{
  Scratch& s = Sc[lane];
  // best first: a heap of (upper bound, piece index into the pool)
  auto& pool = s.RPool;
  auto& heap = s.RHeap;
  pool.clear();
  heap.clear();
  auto less = [](const std::pair<double, int>& x, const std::pair<double, int>& y) {
    return x.first < y.first;
  };
  pool.emplace_back();
  RPiece& root = pool.back();
  root.Q[0] = a;
  root.Q[1] = b;
  root.Q[2] = c;
  root.I[0] = ia;
  root.I[1] = ib;
  root.I[2] = ic;
  root.Depth = 0;
  evalRemeshPiece(root, limit, tol, lane);
  ++s.RCalls;

  double lower = root.Lower;
  heap.emplace_back(root.Upper, 0);
  int budget = PieceBudget;
  while (true)
  {
    const RPiece& top = pool[heap.front().second];
    if (lower > limit)
    {
      ++s.RViol;
      return lower; // a point of the face is provably farther than the limit
    }
    if (top.Upper <= limit && top.Upper - lower <= tol)
      return top.Upper;
    if (top.Depth >= Opt.certifyDepth || budget <= 0)
    {
      ++s.RExhaust;
      return top.Upper;
    }
    std::pop_heap(heap.begin(), heap.end(), less);
    const RPiece pc = pool[heap.back().second];
    heap.pop_back();
    budget -= 1;
    s.RSplits += 1;
    // longest-edge bisection: slivers become well-shaped pieces instead of smaller slivers
    int e = 0;
    double best = -1;
    for (int k = 0; k < 3; ++k)
    {
      double l = (pc.Q[(k + 1) % 3] - pc.Q[k]).squaredNorm();
      if (l > best)
      {
        best = l;
        e = k;
      }
    }
    const int i0 = e, i1 = (e + 1) % 3, i2 = (e + 2) % 3;
    const Vec3 m = 0.5 * (pc.Q[i0] + pc.Q[i1]);
    const VInfo im = queryNear(m, pc.I[i0].F, pc.I[i1].F, pc.I[i2].F, true, lane);
    for (int k = 0; k < 2; ++k)
    {
      pool.emplace_back();
      RPiece& ch = pool.back();
      const int corner[3] = { k == 0 ? i0 : -1, k == 0 ? -1 : i1, i2 };
      for (int j = 0; j < 3; ++j)
      {
        ch.Q[j] = corner[j] < 0 ? m : pc.Q[corner[j]];
        ch.I[j] = corner[j] < 0 ? im : pc.I[corner[j]];
      }
      ch.Depth = pc.Depth + 1;
      evalRemeshPiece(ch, limit, tol, lane);
      lower = std::max(lower, ch.Lower);
      heap.emplace_back(ch.Upper, static_cast<int>(pool.size()) - 1);
      std::push_heap(heap.begin(), heap.end(), less);
    }
  }
}

// Input-to-remesh: the same two bounds with the roles swapped, against a candidate set of remesh
// triangles (a subset of the remesh: distances to it can only be larger, the safe side), best first
// as above. The witnesses are the candidates the final frontier's bounds rest on.
//
// Each piece keeps its own candidate subset, with the candidates' distances at its three corners.
// A candidate is dropped from a piece (and so from all its sub-pieces) once its distance is provably
// above the limit everywhere on the piece: smallest corner entry minus the cover radius (the
// distance to a triangle is 1-Lipschitz, and every point of the piece is within the cover radius of
// a corner). Such a candidate cannot make any decision there: a piece is certified only by entries
// at or below the limit, and where a corner's nearest candidate is above the limit the violation
// is proven whichever candidates are kept. So which pieces are certified, hence the decision and,
// on success, the bound and the witnesses, are those of the full candidate set (only the value
// returned for a failure may differ), and a piece costs its local candidates, not all of them (an
// input face under hundreds of small remesh faces was measured at 2 million entries per
// certificate).
double Remesher::boundInputTriangle(int t, const std::vector<Cand>& cands, double limit, double tol,
  std::vector<int>& witnesses, int lane, bool sharedRows, int vrow, const Box* keep, bool* kept)
{
  Scratch& s = Sc[lane];
  const int nc = static_cast<int>(cands.size());
  witnesses.clear();
  if (nc == 0)
    return Inf;
  // A corner entry only has to be exact where it can decide something: at or below `limit`. Above
  // it, any value in (limit, true distance] leads to the same decisions (see above). So where a
  // cheap lower bound of the distance already exceeds the limit, that bound is stored instead: the
  // bounding sphere at the root, and at a midpoint the parent corners' entries minus the distance to
  // them.
  auto entry = [&](const Cand& c, const Vec3& x, double lb) {
    ++s.IEntries;
    if (lb > limit)
      return lb;
    ++s.IExact;
    return c.distance(x);
  };
  // root corners: full rows, shared between the input faces of one certify() call (sharedRows)
  const auto& T = InT[t];
  s.RootRows.resize(3 * static_cast<size_t>(nc));
  for (int j = 0; j < 3; ++j)
  {
    const int v = T[j];
    double* row = &s.RootRows[j * static_cast<size_t>(nc)];
    if (sharedRows)
    {
      if (s.VRowStamp.size() != InP.size())
      {
        s.VRowStamp.assign(InP.size(), 0);
        s.VRowOffset.assign(InP.size(), 0);
      }
      if (s.VRowBase != vrow)
      {
        s.VRowBase = vrow;
        s.VRowData.clear();
      }
      if (s.VRowStamp[v] == vrow)
      {
        std::copy_n(s.VRowData.begin() + s.VRowOffset[v], nc, row);
        continue;
      }
    }
    const Vec3& x = InP[v];
    for (int i = 0; i < nc; ++i)
      row[i] = entry(cands[i], x, (x - cands[i].Center).norm() - cands[i].Radius);
    if (sharedRows)
    {
      // first use of this corner in this certify() call: keep its row
      s.VRowOffset[v] = static_cast<int>(s.VRowData.size());
      s.VRowData.insert(s.VRowData.end(), row, row + nc);
      s.VRowStamp[v] = vrow;
    }
  }
  if (s.RootIdx.size() < static_cast<size_t>(nc))
  {
    const int old = static_cast<int>(s.RootIdx.size());
    s.RootIdx.resize(nc);
    for (int i = old; i < nc; ++i)
      s.RootIdx[i] = i;
  }
  s.PIdx.clear();
  s.PVal.clear();
  s.FanWit.clear();
  const Vec3 faceNormal3 = (InP[T[1]] - InP[T[0]]).cross(InP[T[2]] - InP[T[0]]);
  const bool haveNormal =
    faceNormal3.squaredNorm() > 0 && std::isfinite(faceNormal3.squaredNorm());
  // A piece with corners q, from the parent's subset idx[0..n) and its entries src[j][k] at the
  // piece's corner j: bounds, witnesses and the kept subset (appended to s.PIdx / s.PVal).
  // A kept piece (see the declaration): every point x of it is farther than r = InErr[t] from the
  // replaced faces. Before the proposal, some face of InWit[t] was within r of x (the old
  // certificate); that face is then not replaced, so it still is, and the old bound r holds at x
  // with the old witnesses that stay. (The box test is a lower bound of that distance, with a
  // margin for its rounding.)
  const double keepR = keep ? InErr[t] : 0;
  auto keptPiece = [&](const Vec3 q[3]) {
    if (!keep)
      return false;
    for (int a = 0; a < 3; ++a)
    {
      const double lo = std::min({ q[0][a], q[1][a], q[2][a] });
      const double hi = std::max({ q[0][a], q[1][a], q[2][a] });
      const double slack = keepR +
        1e-12 * (std::abs(lo) + std::abs(hi) + std::abs(keep->Lo[a]) + std::abs(keep->Hi[a]));
      if (lo - keep->Hi[a] > slack || keep->Lo[a] - hi > slack)
        return true;
    }
    return false;
  };
  auto makePiece = [&](IPiece& pc, const Vec3 q[3], const double* const src[3], const int* idx,
                     int n, int stride) {
    for (int j = 0; j < 3; ++j)
      pc.Q[j] = q[j];
    pc.Kept = keptPiece(q);
    if (pc.Kept)
    {
      pc.Off = static_cast<int>(s.PIdx.size());
      pc.N = pc.FanOff = pc.FanN = 0;
      pc.W[0] = pc.W[1] = pc.W[2] = Invalid;
      pc.Lower = 0;
      pc.Upper = keepR;
      return;
    }
    const double cover = coverRadius(q[0], q[1], q[2]);
    if (s.PIdx.capacity() < s.PIdx.size() + n)
      s.PIdx.reserve(std::max(2 * s.PIdx.capacity(), s.PIdx.size() + n));
    if (s.PVal.capacity() < s.PVal.size() + 3 * static_cast<size_t>(n))
      s.PVal.reserve(std::max(2 * s.PVal.capacity(), s.PVal.size() + 3 * static_cast<size_t>(n)));
    pc.Off = static_cast<int>(s.PIdx.size());
    pc.FanOff = pc.FanN = 0;
    double m[3] = { Inf, Inf, Inf };
    int arg[3] = { 0, 0, 0 }, argK[3] = { 0, 0, 0 };
    double conv = Inf;
    int convArg = 0;
    for (int k = 0; k < n; ++k)
    {
      const double a = src[0][k * stride], b = src[1][k * stride], c = src[2][k * stride];
      const int i = idx[k];
      if (a < m[0])
      {
        m[0] = a;
        arg[0] = i;
        argK[0] = k;
      }
      if (b < m[1])
      {
        m[1] = b;
        arg[1] = i;
        argK[1] = k;
      }
      if (c < m[2])
      {
        m[2] = c;
        arg[2] = i;
        argK[2] = k;
      }
      const double mx = std::max({ a, b, c });
      if (mx < conv)
      {
        conv = mx;
        convArg = i;
      }
      if (std::min({ a, b, c }) - cover > limit)
        continue; // above the limit everywhere on the piece
      s.PIdx.push_back(i);
      s.PVal.push_back(a);
      s.PVal.push_back(b);
      s.PVal.push_back(c);
    }
    pc.N = static_cast<int>(s.PIdx.size()) - pc.Off;
    const double lower = std::max({ m[0], m[1], m[2] });
    const double lip = lower + cover;
    pc.Lower = lower;
    if (conv <= lip)
    {
      pc.Upper = conv;
      pc.W[0] = pc.W[1] = pc.W[2] = convArg;
    }
    else
    {
      pc.Upper = lip;
      pc.W[0] = arg[0];
      pc.W[1] = arg[1];
      pc.W[2] = arg[2];
    }
    // The piece straddles the common edge of two candidates (the closest ones of its corners): a cut
    // along their hinge, each candidate on its side. Only tried where it can decide the certificate.
    if (pc.Upper > limit && lower <= limit)
      for (int a = 0; a < 3 && pc.Upper > limit; ++a)
        for (int b = a + 1; b < 3 && pc.Upper > limit; ++b)
        {
          const int i1 = arg[a], i2 = arg[b];
          if (i1 == i2 || (b == 2 && arg[1] == i2 && a == 0 && arg[0] == arg[1]))
            continue;
          const Cand &c1 = cands[i1], &c2 = cands[i2];
          const Vec3* v1[3] = { &c1.A, &c1.B, &c1.C };
          const Vec3* v2[3] = { &c2.A, &c2.B, &c2.C };
          int shared = 0, s1[2] = { 0, 0 }, own1 = 3, own2 = 3;
          bool in2[3] = { false, false, false };
          for (int x = 0; x < 3; ++x)
          {
            bool found = false;
            for (int y = 0; y < 3; ++y)
              if (*v1[x] == *v2[y])
              {
                found = true;
                in2[y] = true;
              }
            if (found && shared < 2)
              s1[shared++] = x;
            else if (!found)
              own1 = x;
          }
          for (int y = 0; y < 3; ++y)
            if (!in2[y])
              own2 = y;
          Vec3 normal;
          if (shared != 2 || own1 == 3 || own2 == 3 ||
            !hingePlane(*v1[s1[0]], *v1[s1[1]], *v1[own1], *v2[own2], normal))
            continue;
          const int k1 = argK[a], k2 = argK[b];
          const double r1[3] = { src[0][k1 * stride], src[1][k1 * stride], src[2][k1 * stride] };
          const double r2[3] = { src[0][k2 * stride], src[1][k2 * stride], src[2][k2 * stride] };
          const double bnd = cutBound(
            q, r1, r2, *v1[s1[0]], normal,
            [&](const Vec3& x) { return c1.distance(x); },
            [&](const Vec3& x) { return c2.distance(x); }, limit);
          if (bnd < pc.Upper)
          {
            pc.Upper = bnd;
            pc.W[0] = pc.W[2] = i1;
            pc.W[1] = i2;
          }
        }
    // The piece holds a remesh vertex v (its corners' closest candidates share it), where neither
    // one candidate nor a hinge bounds it short of refining to the size of delta: a partition into
    // wedges around the axis through v along the input face's normal, each bounded by its fan
    // triangle. The triangles of the wedges that meet the piece are its witnesses.
    if (pc.Upper > limit && lower <= limit && haveNormal)
    {
      const Cand& c0 = cands[arg[0]];
      const Vec3* vs[3] = { &c0.A, &c0.B, &c0.C };
      auto has = [](const Cand& c, const Vec3& x) { return c.A == x || c.B == x || c.C == x; };
      for (int a = 0; a < 3 && pc.Upper > limit; ++a)
      {
        const Vec3 v = *vs[a];
        if (!has(cands[arg[1]], v) || !has(cands[arg[2]], v))
          continue;
        FanTri fan[MaxFan];
        int nt = 0;
        bool ok = true;
        for (int k = 0; k < n && ok; ++k)
        {
          const Cand& c = cands[idx[k]];
          const Vec3 *o1, *o2;
          if (c.A == v)
            o1 = &c.B, o2 = &c.C;
          else if (c.B == v)
            o1 = &c.C, o2 = &c.A;
          else if (c.C == v)
            o1 = &c.A, o2 = &c.B;
          else
            continue;
          ok = nt < MaxFan;
          if (ok)
            fan[nt++] = { *o1, *o2, idx[k] };
        }
        if (!ok)
          continue;
        ++s.IFans;
        int used[4 * MaxFan], nused = 0;
        const double bnd = fanBound(
          q, v, faceNormal3, fan, nt, [&](int id, const Vec3& x) { return cands[id].distance(x); },
          limit, used, nused);
        s.IFanWins += nused > 0 && bnd <= limit;
        if (nused > 0 && bnd < pc.Upper)
        {
          pc.Upper = bnd;
          pc.W[0] = pc.W[1] = pc.W[2] = used[0];
          pc.FanOff = static_cast<int>(s.FanWit.size());
          pc.FanN = nused;
          s.FanWit.insert(s.FanWit.end(), used, used + nused);
        }
      }
    }
  };
  auto less = [](const IPiece& x, const IPiece& y) { return x.Upper < y.Upper; };
  auto& heap = s.Heap;
  heap.clear();
  IPiece root;
  {
    const Vec3 q[3] = { InP[T[0]], InP[T[1]], InP[T[2]] };
    const double* src[3] = { &s.RootRows[0], &s.RootRows[nc], &s.RootRows[2 * static_cast<size_t>(nc)] };
    root.Depth = 0;
    makePiece(root, q, src, s.RootIdx.data(), nc, 1);
  }
  ++s.ICalls;
  double lower = root.Lower;
  heap.push_back(root);
  int budget = PieceBudget;
  double result;
  while (true)
  {
    const IPiece& top = heap.front();
    if (lower > limit)
      return lower;
    if (top.Kept || (top.Upper <= limit && top.Upper - lower <= tol) || top.Depth >= Opt.certifyDepth ||
      budget <= 0)
    {
      result = top.Upper;
      break;
    }
    std::pop_heap(heap.begin(), heap.end(), less);
    const IPiece pc = heap.back();
    heap.pop_back();
    budget -= 1;
    ++s.ISplits;
    int e = 0;
    double best = -1;
    for (int k = 0; k < 3; ++k)
    {
      double l = (pc.Q[(k + 1) % 3] - pc.Q[k]).squaredNorm();
      if (l > best)
      {
        best = l;
        e = k;
      }
    }
    const int i0 = e, i1 = (e + 1) % 3, i2 = (e + 2) % 3;
    const Vec3 mid = 0.5 * (pc.Q[i0] + pc.Q[i1]);
    const double half = 0.5 * std::sqrt(best);
    // the midpoint's entries for the parent's subset; the parent's stay where they are (s.PVal only
    // grows within this call, and its storage is reserved before the children are appended)
    // (stored with the stride of s.PVal, 3)
    s.MidVal.resize(3 * static_cast<size_t>(pc.N));
    const int* idx = &s.PIdx[pc.Off];
    const double* pv = &s.PVal[3 * static_cast<size_t>(pc.Off)];
    for (int k = 0; k < pc.N; ++k)
      s.MidVal[3 * k] = entry(cands[idx[k]], mid, std::max(pv[3 * k + i0], pv[3 * k + i1]) - half);
    if (s.PIdx.capacity() < s.PIdx.size() + 2 * static_cast<size_t>(pc.N))
      s.PIdx.reserve(std::max(2 * s.PIdx.capacity(), s.PIdx.size() + 2 * static_cast<size_t>(pc.N)));
    if (s.PVal.capacity() < s.PVal.size() + 6 * static_cast<size_t>(pc.N))
      s.PVal.reserve(std::max(2 * s.PVal.capacity(), s.PVal.size() + 6 * static_cast<size_t>(pc.N)));
    idx = &s.PIdx[pc.Off];
    pv = &s.PVal[3 * static_cast<size_t>(pc.Off)];
    const Vec3 q0[3] = { pc.Q[i0], mid, pc.Q[i2] }, q1[3] = { mid, pc.Q[i1], pc.Q[i2] };
    const double* s0[3] = { pv + i0, s.MidVal.data(), pv + i2 };
    const double* s1[3] = { s.MidVal.data(), pv + i1, pv + i2 };
    IPiece ch[2];
    makePiece(ch[0], q0, s0, idx, pc.N, 3);
    makePiece(ch[1], q1, s1, idx, pc.N, 3);
    for (auto& k : ch)
    {
      k.Depth = pc.Depth + 1;
      lower = std::max(lower, k.Lower);
      heap.push_back(k);
      std::push_heap(heap.begin(), heap.end(), less);
    }
  }
  if (result > limit)
    return result;
  for (const auto& pc : heap)
  {
    if (pc.Kept)
    {
      *kept = true;
      continue;
    }
    for (int w : pc.W)
      witnesses.push_back(cands[w].Ref);
    for (int k = 0; k < pc.FanN; ++k)
      witnesses.push_back(cands[s.FanWit[pc.FanOff + k]].Ref);
  }
  std::sort(witnesses.begin(), witnesses.end());
  witnesses.erase(std::unique(witnesses.begin(), witnesses.end()), witnesses.end());
  return result;
}

void Remesher::gridCells(const Vec3& a, const Vec3& b, const Vec3& c, std::vector<uint64_t>& keys) const
{
  keys.clear();
  const Vec3 lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
  int i0[3], i1[3];
  for (int k = 0; k < 3; ++k)
  {
    i0[k] = static_cast<int>(std::floor((lo[k] - GridO[k]) / GridH));
    i1[k] = static_cast<int>(std::floor((hi[k] - GridO[k]) / GridH));
  }
  for (int x = i0[0]; x <= i1[0]; ++x)
    for (int y = i0[1]; y <= i1[1]; ++y)
      for (int z = i0[2]; z <= i1[2]; ++z)
        keys.push_back((static_cast<uint64_t>(static_cast<uint32_t>(x) & 0x1fffff) << 42) |
          (static_cast<uint64_t>(static_cast<uint32_t>(y) & 0x1fffff) << 21) |
          static_cast<uint64_t>(static_cast<uint32_t>(z) & 0x1fffff));
}

// The crossing grid's cell is about two mean edge lengths of the current remesh: the simplification
// coarsens the remesh tens of times, and a fixed cell is too fine at its end or too coarse at its
// start. Rebuilt when a collapse pass has halved the face count and at the start of the angle pass
// (which may double it); the grid's answers do not depend on it.
void Remesher::gridRebuild()
{
  double sum = 0;
  long long n = 0;
  for (int f = 0; f < M.faceCapacity(); ++f)
    if (!M.isDeletedFace(f))
    {
      auto fv = M.faceVertices(f);
      for (int k = 0; k < 3; ++k)
        sum += (M.position(fv[(k + 1) % 3]) - M.position(fv[k])).norm();
      n += 3;
    }
  const double mean = n > 0 ? sum / static_cast<double>(n) : GridExtent;
  GridH = std::max({ 2.0 * mean, GridExtent / 8192.0, 1e-300 });
  Grid.clear();
  GridKeys.resize(M.faceCapacity());
  for (int f = 0; f < M.faceCapacity(); ++f)
  {
    GridKeys[f].clear();
    if (!M.isDeletedFace(f))
      gridInsert(f);
  }
  GridFaces = M.numFaces();
}

void Remesher::gridInsert(int f)
{
  if (static_cast<int>(GridKeys.size()) <= f)
    GridKeys.resize(M.faceCapacity());
  auto fv = M.faceVertices(f);
  gridCells(M.position(fv[0]), M.position(fv[1]), M.position(fv[2]), GridKeys[f]);
  for (uint64_t k : GridKeys[f])
    Grid[k].push_back(f);
}

void Remesher::gridRemove(int f)
{
  if (f >= static_cast<int>(GridKeys.size()))
    return;
  for (uint64_t k : GridKeys[f])
  {
    auto& cell = Grid[k];
    auto it = std::find(cell.begin(), cell.end(), f);
    if (it != cell.end())
    {
      *it = cell.back();
      cell.pop_back();
    }
  }
  GridKeys[f].clear();
}

// True if one of the faces a proposal replaces already crosses face g (`proper`: the new triangle
// crosses g) or meets it (else: the new triangle only touches g, or comes within tol): the
// intersection is then the input's own (an input that intersects itself), not one the operator
// makes. (A contact before does not allow a crossing after.)
bool Remesher::crossedBefore(const Proposal& p, int g, double eps, double tol, bool proper) const
{
  for (int f : p.OldFaces)
    if (facesMet(f, g, eps, tol, proper))
      return true;
  return false;
}

// Geometry constraint, global part: no new triangle may cross a face of the rest of the remesh
// (faces sharing an edge with it are left to the fold-over test), unless a face it replaces crossed
// that face already.
bool Remesher::crossesOtherFaces(const Proposal& p, CrossScratch& x)
{
  // (its own stamps, x: it runs as a task of certify(), beside others)
  if (static_cast<int>(x.Stamp.size()) < M.faceCapacity())
    x.Stamp.resize(M.faceCapacity(), 0);
  const int own = ++x.StampNow;
  for (int f : p.OldFaces)
    x.Stamp[f] = own;
  auto meet = [](const Vec3& lo1, const Vec3& hi1, const Vec3& lo2, const Vec3& hi2) {
    return !((lo1.array() > hi2.array()).any() || (hi1.array() < lo2.array()).any());
  };
  const int nt = static_cast<int>(p.Tris.size());
  x.Tri.resize(nt);
  for (int i = 0; i < nt; ++i)
  {
    const auto& t = p.Tris[i];
    auto& G = x.Tri[i];
    for (int k = 0; k < 3; ++k)
      G.P[k] = pos(p, t.V[k]);
    const Vec3* tp = G.P;
    const double scale = std::max({ (tp[1] - tp[0]).squaredNorm(), (tp[2] - tp[1]).squaredNorm(),
      (tp[0] - tp[2]).squaredNorm() });
    G.Eps = 1e-12 * scale * std::sqrt(scale);
    G.Tol = contactTolerance(tp);
    const Vec3 grow = Vec3::Constant(G.Tol);
    G.Lo = tp[0].cwiseMin(tp[1]).cwiseMin(tp[2]) - grow;
    G.Hi = tp[0].cwiseMax(tp[1]).cwiseMax(tp[2]) + grow;
    const int k = t.V[0] == p.Moved ? 0 : t.V[1] == p.Moved ? 1 : t.V[2] == p.Moved ? 2 : -1;
    G.RimLo = k < 0 ? G.Lo : Vec3(tp[(k + 1) % 3].cwiseMin(tp[(k + 2) % 3]) - grow);
    G.RimHi = k < 0 ? G.Hi : Vec3(tp[(k + 1) % 3].cwiseMax(tp[(k + 2) % 3]) + grow);
  }
  for (int i = 0; i < nt; ++i)
  {
    const auto& t = p.Tris[i];
    const auto& G = x.Tri[i];
    gridCells(G.Lo, G.Hi, G.Hi, x.Keys); // (the box grown by the contact tolerance)
    ++x.TestStampNow;
    if (static_cast<int>(x.TestStamp.size()) < M.faceCapacity())
      x.TestStamp.resize(M.faceCapacity(), 0);
    for (uint64_t k : x.Keys)
    {
      auto it = Grid.find(k);
      if (it == Grid.end())
        continue;
      for (int g : it->second)
      {
        if (x.Stamp[g] == own || x.TestStamp[g] == x.TestStampNow || M.isDeletedFace(g))
          continue;
        x.TestStamp[g] = x.TestStampNow; // a face in several cells is tested once
        auto gv = M.faceVertices(g);
        const Vec3 up[3] = { M.position(gv[0]), M.position(gv[1]), M.position(gv[2]) };
        if (!meet(up[0].cwiseMin(up[1]).cwiseMin(up[2]), up[0].cwiseMax(up[1]).cwiseMax(up[2]), G.Lo, G.Hi))
          continue; // boxes apart
        const int shared = sharedCorners(gv, t.V);
        if (shared >= 2)
          continue;
        if (trianglesMeet(G.P, up, G.Eps, G.Tol, shared) &&
          !crossedBefore(p, g, G.Eps, G.Tol, trianglesCross(G.P, up, G.Eps)))
          return true;
      }
    }
  }
  // The new triangles among themselves: the faces of one vertex's star that share no edge can
  // cross when the star is folded (a relocation in a valence-4 star of a curved patch did it, found
  // by the fuzzer: each new normal stayed within checkGeometry()'s limit of its own old one). The
  // grid loop above skips them, as they replace faces of the patch. Two faces of a star share its
  // centre, the moved vertex: an edge from there starts on the other face's plane and cannot cross
  // it properly, so only the edge opposite the centre (its "rim" edge) is tested against the other
  // face, and only where their boxes meet (around a vertex of valence 2048 nearly all pairs are
  // pruned by that; the triangles' own boxes all hold the centre).
  for (int i = 0; i < nt; ++i)
  {
    const auto& t = p.Tris[i];
    const auto& G = x.Tri[i];
    for (int j = i + 1; j < nt; ++j)
    {
      const auto& H = x.Tri[j];
      const bool ij = meet(G.RimLo, G.RimHi, H.Lo, H.Hi), ji = meet(H.RimLo, H.RimHi, G.Lo, G.Hi);
      if (!ij && !ji)
        continue;
      const auto& u = p.Tris[j];
      const int shared = sharedCorners(t.V, u.V);
      if (shared >= 2)
        continue; // neighbours across an edge: the fold-over test's
      // (with the centre shared, trianglesMeet() tests the rims, what ij and ji pruned for)
      const double tol = std::max(G.Tol, H.Tol);
      if (trianglesMeet(G.P, H.P, G.Eps, tol, shared) &&
        !oldPairCrossed(p, i, j, G.Eps, tol, trianglesCross(G.P, H.P, G.Eps)))
        return true;
    }
  }
  return false;
}

// True if the faces that new triangles i and j replace (the same ids: a collapse or a relocation
// keeps each surviving face's id) crossed each other already (`proper`), or met: the intersection
// is then the input's own (an input that intersects itself within one star), as crossedBefore()
// allows for other faces.
bool Remesher::oldPairCrossed(const Proposal& p, int i, int j, double eps, double tol, bool proper) const
{
  const int fi = p.Tris[i].Id, fj = p.Tris[j].Id;
  auto replaced = [&](int f) {
    return f >= 0 && f < M.faceCapacity() && !M.isDeletedFace(f) &&
      std::find(p.OldFaces.begin(), p.OldFaces.end(), f) != p.OldFaces.end();
  };
  return replaced(fi) && replaced(fj) && facesMet(fi, fj, eps, tol, proper);
}

// Appends the faces around v not stamped `stamp` yet (and stamps them) as certificate candidates.
void Remesher::addFacesAround(int v, int stamp, std::vector<Cand>& out, OpScratch& x)
{
  M.vertexFaces(v, x.TmpFaces);
  for (int f : x.TmpFaces)
    if (x.FaceStamp[f] != stamp)
    {
      x.FaceStamp[f] = stamp;
      auto fv = M.faceVertices(f);
      out.emplace_back(M.position(fv[0]), M.position(fv[1]), M.position(fv[2]), f);
    }
}

// Fidelity constraint of a proposal: every new triangle and every input face whose certificate
// names a removed or changed face must be certified within delta.
bool Remesher::certify(const Proposal& p, Certificate& c, OpScratch& x, Box* read)
{
  ++x.CertifyCalls;
  x.fit(M.faceCapacity(), M.vertexCapacity(), static_cast<int>(InT.size()));
  const int lane0 = x.Lane; // (the deciding thread's lane: its queries' scratch)
  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  auto lap = [&](int k) {
    if (Trace > 0)
    {
      auto t1 = Clock::now();
      x.PhaseSec[k] += std::chrono::duration<double>(t1 - t0).count();
      t0 = t1;
    }
  };
  c.TriBound.assign(p.Tris.size(), std::numeric_limits<double>::quiet_NaN()); // (NaN: not run)
  c.Affected.clear();
  c.AffectedBound.clear();
  // (c.Witnesses keeps its vectors for their storage: prepareInputFaces() sizes it, and every entry
  // of a certificate that succeeds is written)
  if (p.Moved != Invalid)
  {
    c.MovedInfo = queryNear(p.MovedPos, VI[p.Moved].F, Invalid, Invalid, true, lane0);
    if (c.MovedInfo.D > Delta)
    {
      ++x.FailVertex;
      lap(0);
      return false;
    }
  }
  lap(0);
  auto info = [&](int v) -> const VInfo& {
    if (v == p.Moved)
      return c.MovedInfo;
    return VI[v];
  };
  // Screening: a point of a new triangle farther than delta from the input disproves the proposal.
  // Centroids and edge midpoints find most violations before any certificate is refined.
  // An edge away from the moved vertex is an edge of a face the proposal replaces, whose
  // certificate already bounds it; an edge at the moved vertex is tested once, though two new
  // triangles share it. (Every proposal with a moved vertex, a collapse or a relocation, makes only
  // triangles at that vertex.)
  ++x.ScreenStampNow;
  for (const auto& t : p.Tris)
  {
    const Vec3 a = pos(p, t.V[0]), b = pos(p, t.V[1]), c3 = pos(p, t.V[2]);
    const int ha = info(t.V[0]).F, hb = info(t.V[1]).F, hc = info(t.V[2]).F;
    // (exact where a local answer would reject: local-only screening was measured to reject enough
    // good collapses to cost 45% more vertices on the lion head)
    bool far = queryNear((a + b + c3) / 3.0, ha, hb, hc, true, lane0).D > Delta;
    for (int k = 0; k < 3 && !far; ++k)
    {
      const int u = t.V[k], w = t.V[(k + 1) % 3];
      if (p.Moved != Invalid)
      {
        if (u != p.Moved && w != p.Moved)
          continue;
        const int other = u == p.Moved ? w : u;
        if (x.ScreenStamp[other] == x.ScreenStampNow)
          continue;
        x.ScreenStamp[other] = x.ScreenStampNow;
      }
      far = queryNear(0.5 * (pos(p, u) + pos(p, w)), info(u).F, info(w).F, Invalid, true, lane0).D > Delta;
    }
    if (far)
    {
      ++x.FailScreen;
      lap(1);
      return false;
    }
  }
  lap(1);
  // input -> remesh: the input faces whose witnesses are removed or changed
  ++x.InStampNow;
  for (int f : p.OldFaces)
  {
    for (int t : Refs[f])
    {
      if (x.InStamp[t] == x.InStampNow)
        continue;
      const auto& w = InWit[t];
      if (std::find(w.begin(), w.end(), f) == w.end())
        continue; // stale back-reference
      x.InStamp[t] = x.InStampNow;
      c.Affected.push_back(t);
    }
  }
  if (read)
  {
    // (what the input-face certificates read: those faces' witnesses)
    for (int t : c.Affected)
    {
      addInputFace(*read, t);
      for (int w : InWit[t])
        addFace(*read, w);
    }
  }
  // What is left are independent bounds and tests: each new triangle against the input (remesh to
  // input), each affected input face against the candidates, and the global geometry test (no
  // crossing). They run as tasks (TaskLanes, Options::threads); each writes its own slot of the
  // certificate, so the decision and the certificate do not depend on the number of threads or on
  // which thread ran what. A failed task fails the proposal; the tasks not started then are skipped.
  // (A bound is accepted only where it is <= delta: a NaN bound rejects.)
  // The input faces' candidates are made by the first task that needs them (the others wait).
  // Task order: on one thread the cheap failures first (triangles, input faces, crossing); on
  // more, the longest tasks first for the balance (crossing, triangles, input faces, these
  // InputFacesPerTask to a task, most being quick).
  const int nr = static_cast<int>(p.Tris.size()), na = static_cast<int>(c.Affected.size());
  const int nc = (na + InputFacesPerTask - 1) / InputFacesPerTask, nt = nr + nc + 1;
  const bool oneLane = x.Inline || Lanes->lanes() == 1;
  bool crossHit = false;
  std::atomic<int> prepared{ 0 }; // 0 not yet, 1 being made, 2 made, 3 failed (threw)
  auto prepare = [&]() {
    int state = prepared.load();
    if (state == 0 && prepared.compare_exchange_strong(state, 1))
    {
      try
      {
        prepareInputFaces(p, c, x);
      }
      catch (...)
      {
        prepared = 3;
        throw;
      }
      prepared = 2;
      return true;
    }
    for (int spins = 0; (state = prepared.load()) == 1; ++spins)
      cpuRelax(spins);
    return state == 2;
  };
  SharedBatch shared; // (an inline decision's tasks, open to the other lane: decideBatch())
  auto task = [&](int j, int lane) {
    const int k = oneLane ? j : (j == 0 ? nt - 1 : j - 1); // (k: the one-lane order)
    if (k < nr)
    {
      const auto& t = p.Tris[k];
      c.TriBound[k] = boundRemeshTriangle(pos(p, t.V[0]), pos(p, t.V[1]), pos(p, t.V[2]),
        info(t.V[0]), info(t.V[1]), info(t.V[2]), Delta, Inf, lane);
      return c.TriBound[k] <= Delta;
    }
    if (k < nr + nc)
    {
      if (!prepare())
        return false;
      const int first = (k - nr) * InputFacesPerTask;
      for (int i = first; i < std::min(na, first + InputFacesPerTask); ++i)
        if ((x.Inline ? shared.Failed.load() : Lanes->failed()) || !certifyInputFace(p, c, i, lane, x))
          return false; // (another task failed meanwhile: so does the batch)
      return true;
    }
    crossHit = crossesOtherFaces(p, x.Cross);
    return !crossHit;
  };
  bool ok = true;
  if (x.Inline)
  {
    // A decision of a batch (decideBatch()): its tasks in the one-lane order, on its lane, and
    // on the other lane too once that one has no decision of its own left.
    shared.N = nt;
    shared.Object = &task;
    shared.Call = [](const void* o, int j, int lane) { return (*static_cast<const decltype(task)*>(o))(j, lane); };
    Board[lane0].store(&shared);
    shared.drain(lane0);
    Board[lane0].store(nullptr);
    for (int spins = 0; Helping[lane0].load() > 0 || shared.Done.load() < nt; ++spins)
      cpuRelax(spins); // (a task the other lane took)
    if (shared.Error)
      std::rethrow_exception(shared.Error);
    ok = !shared.Failed.load();
  }
  else
    ok = Lanes->run(nt, task);
  lap(2);
  if (!ok)
  {
    // (for the trace: the first kind, in the one-lane order, of the tests that ran and failed; on
    // several lanes more than one may have)
    bool r2i = false, i2r = false;
    for (double b : c.TriBound)
      r2i = r2i || b > Delta;
    for (double b : c.AffectedBound)
      i2r = i2r || b > Delta;
    if (r2i)
      ++x.FailR2I;
    else if (i2r)
      ++x.FailI2R;
    else if (crossHit)
      ++x.FailCrossing;
  }
  return ok;
}

// Input-to-remesh part of certify(), in its first input-face task: the candidates of the affected
// input faces' certificates (CertAll), the new triangles and the unchanged faces around the patch
// first (CertBaseSize of them), then every outside witness. It runs beside the triangle and
// crossing tasks of the same batch: it writes x's FaceStamp, FaceStampNow, RingStamp, TmpFaces,
// CertAll, CertBaseSize and VRow, and in c sorts Affected and sizes AffectedBound and Witnesses,
// none of which those tasks read (the other input-face tasks wait for it).
void Remesher::prepareInputFaces(const Proposal& p, Certificate& c, OpScratch& x)
{
  std::sort(c.Affected.begin(), c.Affected.end());
  // (NaN until a task writes it: the trace's failure count reads it)
  c.AffectedBound.assign(c.Affected.size(), std::numeric_limits<double>::quiet_NaN());
  c.Witnesses.resize(c.Affected.size());
  std::vector<Cand>& all = x.CertAll;
  all.clear();
  for (size_t k = 0; k < p.Tris.size(); ++k)
  {
    const auto& t = p.Tris[k];
    all.emplace_back(pos(p, t.V[0]), pos(p, t.V[1]), pos(p, t.V[2]), -static_cast<int>(k) - 1);
  }
  ++x.FaceStampNow;
  x.RingStamp = x.FaceStampNow;
  x.OldBox = Box();
  for (int f : p.OldFaces)
  {
    x.FaceStamp[f] = x.RingStamp;
    addFace(x.OldBox, f);
  }
  for (const auto& t : p.Tris)
    for (int v : t.V)
      addFacesAround(v, x.RingStamp, all, x);
  x.CertBaseSize = all.size();
  // one candidate list for all affected faces (the patch and every outside witness), so that the
  // distance rows of their shared corners are computed once (per thread)
  ++x.FaceStampNow;
  for (int u : c.Affected)
    for (int w : InWit[u])
      if (x.FaceStamp[w] != x.RingStamp && x.FaceStamp[w] != x.FaceStampNow)
      {
        x.FaceStamp[w] = x.FaceStampNow;
        auto fv = M.faceVertices(w);
        all.emplace_back(M.position(fv[0]), M.position(fv[1]), M.position(fv[2]), w);
      }
  x.VRow = ++VRowCounter;
}

// The certificate of the affected input face c.Affected[i] (a task of certify()).
bool Remesher::certifyInputFace(const Proposal& p, Certificate& c, int i, int lane, OpScratch& x)
{
  const int t = c.Affected[i];
  // Quick certificate: one candidate within the bound of all three corners bounds the whole face
  // (the distance to a triangle is convex). It is the root test of boundInputTriangle without the
  // full distance rows, tried on what replaces the face's witnesses.
  const auto& T = InT[t];
  auto covers = [&](const Vec3& A, const Vec3& B, const Vec3& C, int ref) {
    double m = 0;
    for (int j = 0; j < 3; ++j)
    {
      m = std::max(m, distanceToTriangle(InP[T[j]], A, B, C));
      if (m > Delta)
        return false;
    }
    c.AffectedBound[i] = m;
    c.Witnesses[i].assign(1, ref);
    return true;
  };
  for (int w : InWit[t])
  {
    if (x.FaceStamp[w] != x.RingStamp)
    {
      auto fv = M.faceVertices(w); // unchanged face away from the patch
      if (covers(M.position(fv[0]), M.position(fv[1]), M.position(fv[2]), w))
      {
        ++Sc[lane].IQuick;
        return true;
      }
      continue;
    }
    for (size_t k = 0; k < x.CertBaseSize; ++k) // the face itself, or the new triangle that keeps its id
    {
      const Cand& b = x.CertAll[k];
      if (b.Ref == w || (b.Ref < 0 && p.Tris[-b.Ref - 1].Id == w))
      {
        if (covers(b.A, b.B, b.C, b.Ref)) // (once per face: unprepared)
        {
          ++Sc[lane].IQuick;
          return true;
        }
        break;
      }
    }
  }
  // A face with many witnesses is large beside the patch: only its pieces near the replaced faces
  // are bounded again, the others keep the old certificate (boundInputTriangle()'s kept pieces),
  // and with it its witnesses that stay. (Below LocalWitnesses a full bound is cheap, and it
  // forgets witnesses the face no longer needs. At 32 the outputs of the twelve issue-set meshes at
  // theta 30 to 40 are those of full bounds; at 8 about 150 faces of the elephant were bounded
  // locally, and half the outputs took other paths.)
  const bool local = InWit[t].size() >= LocalWitnesses;
  bool kept = false;
  const double b = boundInputTriangle(t, x.CertAll, Delta, Inf, c.Witnesses[i], lane, true, x.VRow,
    local ? &x.OldBox : nullptr, &kept);
  c.AffectedBound[i] = b;
  if (b <= Delta && kept)
  {
    ++Sc[lane].ILocal;
    for (int w : InWit[t])
      if (std::find(p.OldFaces.begin(), p.OldFaces.end(), w) == p.OldFaces.end())
        c.Witnesses[i].push_back(w);
  }
  return b <= Delta;
}

void Remesher::commit(const Proposal& p, Certificate& c)
{
  const int nf = M.faceCapacity();
  if (static_cast<int>(FErr.size()) < nf)
  {
    FErr.resize(nf, 0.0);
    Refs.resize(nf);
  }
  if (static_cast<int>(VI.size()) < M.vertexCapacity())
    VI.resize(M.vertexCapacity());
  // candidate refs: >= 0 an unchanged face, < 0 the new triangle -(ref + 1) of the proposal
  auto resolve = [&](int ref) { return ref >= 0 ? ref : p.Tris[-ref - 1].Id; };
  for (int f : p.OldFaces)
  {
    Refs[f].clear();
    gridRemove(f);
  }
  for (const auto& t : p.Tris)
    gridInsert(t.Id);
  for (size_t k = 0; k < p.Tris.size(); ++k)
    FErr[resolve(-static_cast<int>(k) - 1)] = c.TriBound[k];
  if (p.Moved != Invalid)
    VI[p.Moved] = c.MovedInfo;
  for (size_t i = 0; i < c.Affected.size(); ++i)
  {
    int t = c.Affected[i];
    auto& w = InWit[t];
    w.clear();
    for (int r : c.Witnesses[i])
      w.push_back(resolve(r));
    std::sort(w.begin(), w.end());
    w.erase(std::unique(w.begin(), w.end()), w.end());
    InErr[t] = c.AffectedBound[i];
    for (int f : w)
      if (Refs[f].empty() || Refs[f].back() != t)
        Refs[f].push_back(t);
  }
  for (const auto& t : p.Tris)
    for (int v : t.V)
      markChanged(v);
  ++Ops;
}

// ================================================================================================
// Proposals: which faces go, which triangles come
void Remesher::proposeCollapse(int h, const Vec3& at, Proposal& p, std::vector<int>& tmp) const
{
  p.clear();
  const int v0 = M.from(h), v1 = M.to(h);
  const int fl = M.face(h), fr = M.face(Mesh::twin(h));
  p.Moved = v1;
  p.MovedPos = at;
  M.vertexFaces(v0, tmp);
  p.OldFaces = tmp;
  M.vertexFaces(v1, tmp);
  for (int f : tmp)
    if (f != fl && f != fr)
      p.OldFaces.push_back(f);
  for (int f : p.OldFaces)
  {
    if (f == fl || f == fr)
      continue;
    auto fv = M.faceVertices(f);
    NewTri t;
    t.Id = f;
    for (int k = 0; k < 3; ++k)
      t.V[k] = fv[k] == v0 ? v1 : fv[k];
    t.Ref[0] = faceNormal(f);
    t.Ref[1] = Vec3::Zero();
    p.Tris.push_back(t);
  }
  if (fl != Invalid)
    p.OldFaces.push_back(fl);
  if (fr != Invalid)
    p.OldFaces.push_back(fr);
  // the faces of v1 other than fl, fr were added once from v1's ring; v0's ring contains fl, fr too
  std::sort(p.OldFaces.begin(), p.OldFaces.end());
  p.OldFaces.erase(std::unique(p.OldFaces.begin(), p.OldFaces.end()), p.OldFaces.end());
  // a face around both v0 and v1 other than fl, fr cannot exist in a valid mesh; dedupe Tris anyway
  std::sort(p.Tris.begin(), p.Tris.end(), [](const NewTri& a, const NewTri& b) { return a.Id < b.Id; });
  p.Tris.erase(std::unique(p.Tris.begin(), p.Tris.end(),
                 [](const NewTri& a, const NewTri& b) { return a.Id == b.Id; }),
    p.Tris.end());
}

void Remesher::proposeRelocation(int v, const Vec3& at, Proposal& p, std::vector<int>& tmp) const
{
  p.clear();
  p.Moved = v;
  p.MovedPos = at;
  M.vertexFaces(v, tmp);
  p.OldFaces = tmp;
  for (int f : p.OldFaces)
  {
    auto fv = M.faceVertices(f);
    NewTri t;
    t.Id = f;
    for (int k = 0; k < 3; ++k)
      t.V[k] = fv[k];
    t.Ref[0] = faceNormal(f);
    t.Ref[1] = Vec3::Zero();
    p.Tris.push_back(t);
  }
}

void Remesher::proposeFlip(int e, Proposal& p) const
{
  p.clear();
  const int a0 = 2 * e, b0 = a0 ^ 1;
  const int va = M.from(a0), vb = M.to(a0);
  const int vc = M.to(M.next(a0)), vd = M.to(M.next(b0));
  const int fa = M.face(a0), fb = M.face(b0);
  p.OldFaces = { fa, fb };
  Vec3 na = faceNormal(fa), nb = faceNormal(fb);
  p.Tris.push_back({ fa, { vd, vc, va }, { na, nb } });
  p.Tris.push_back({ fb, { vc, vd, vb }, { na, nb } });
}

// ================================================================================================
// Operators
//
// Edge collapse (trigger: topology, geometry, fidelity, quality). Tries the midpoint and both end
// points, in both directions where topology allows. `alpha` is the popped angle in the angle pass
// (quality: the new patch must beat it); in simplification the guard angle applies instead.
int Remesher::tryCollapse(int h, double alpha, bool simplifying)
{
  Decision& q = CQ;
  if (!queryCollapse(h, alpha, simplifying, Op[0], q, false))
    return Invalid;
  return actCollapse(q, nullptr);
}

// The query of a collapse of h's edge: true, with the collapse decided in q (halfedge, position,
// proposal, certificate), if one of the tried positions passes every constraint. It changes
// nothing but x, q and the lanes' scratch, so several can run at once (decideBatch()). With
// `track`, q.Read, which the caller gives the box of the two rings of the edge's vertices (what
// the proposals' faces, the link condition, the valences and the certificates' rings read: its
// footprint in a batch), grows by every other place of the remesh the query reads.
bool Remesher::queryCollapse(int h, double alpha, bool simplifying, OpScratch& x, Decision& q, bool track)
{
  if (track)
  {
    // the faces whose queue entries protect the edge's vertices (the coarsening's quality rule)
    for (int v : { M.from(h), M.to(h) })
      if (v < static_cast<int>(SplitCause.size()) && SplitCause[v] != Invalid && !M.isDeletedFace(SplitCause[v]))
        addFace(q.Read, SplitCause[v]);
  }
  const int va = M.from(h), vb = M.to(h);
  struct Try
  {
    int H;
    Vec3 P;
  };
  Try tries[6];
  bool free[6]; // the survivor may move off the tried position (not locked, not a boundary pin)
  int n = 0;
  const bool ba = M.isBoundaryVertex(va), bb = M.isBoundaryVertex(vb);
  const Vec3 pa = M.position(va), pb = M.position(vb), mid = 0.5 * (pa + pb);
  for (int dir = 0; dir < 2; ++dir)
  {
    const int hh = dir == 0 ? h : Mesh::twin(h);
    const int rm = M.from(hh), keep = M.to(hh);
    if (!M.isCollapseOk(hh))
      continue;
    const Vec3 pk = M.position(keep), pr = M.position(rm);
    const bool brm = rm == va ? ba : bb, bkeep = keep == va ? ba : bb;
    // both directions lead to the same mesh for the same position: try each position once
    auto add = [&](const Vec3& at, bool movable) {
      for (int i = 0; i < n; ++i)
        if (tries[i].P == at)
          return;
      free[n] = movable;
      tries[n++] = { hh, at };
    };
    if (M.isLocked(keep) || (bkeep && !brm))
      add(pk, false);
    else if (brm && !bkeep)
      add(pr, false);
    else
    {
      add(mid, true);
      add(pk, true);
      add(pr, true);
    }
  }
  Proposal& p = q.P;
  Certificate& c = q.Cert; // (kept between calls: its vectors keep their storage)
  // quality constraint of a collapse proposal
  double oldMin = -1; // (computed when first needed)
  auto qualityOk = [&](const Proposal& prop, int hh) {
    double newMin;
    if (!checkGeometry(prop, newMin))
      return false;
    if (simplifying)
    {
      // newMin >= min(guard, old min angle); every try of this edge replaces the same faces
      if (newMin >= Opt.simplificationAngleGuard)
        return true;
      if (!(oldMin >= 0))
        oldMin = oldMinAngle(prop);
      return newMin >= oldMin;
    }
    double need = alpha;
    const int a = M.from(hh), b = M.to(hh);
    if (protectedBySplit(a) || protectedBySplit(b))
      return false;
    if (a < static_cast<int>(SplitFloor.size()))
      need = std::max(need, SplitFloor[a]);
    if (b < static_cast<int>(SplitFloor.size()))
      need = std::max(need, SplitFloor[b]);
    return newMin > need + 1e-3;
  };
  for (int i = 0; i < n; ++i)
  {
    const int hh = tries[i].H;
    proposeCollapse(hh, tries[i].P, p, x.TmpFaces);
    if (track)
      q.Read.add(tries[i].P);
    if (!qualityOk(p, hh))
      continue;
    // After a collapse the surviving vertex is optimised for fidelity (least squares); the optimised
    // position is proposed first, so a success costs one certificate, not two.
    Vec3 at = tries[i].P;
    bool ok = false;
    if (free[i])
    {
      const Vec3 opt = fidelityTarget(p);
      if ((opt - at).norm() >= 1e-3 * Delta)
      {
        Proposal po;
        proposeCollapse(hh, opt, po, x.TmpFaces);
        if (track)
          q.Read.add(opt);
        if (qualityOk(po, hh) && certify(po, c, x, track ? &q.Read : nullptr))
        {
          p = po;
          at = opt;
          ok = true;
        }
      }
    }
    if (!ok && !certify(p, c, x, track ? &q.Read : nullptr))
      continue;
    q.H = hh;
    q.At = at;
    return true;
  }
  return false;
}

// The act of a decided collapse: makes it, commits its certificate, returns the survivor. With
// `wrote`, that box grows by every place of the remesh the collapse changes.
int Remesher::actCollapse(Decision& q, Box* wrote)
{
  const int keep = M.to(q.H);
  recordChange(wrote, q.P, q.Cert); // (before the collapse: the old faces' corners)
  M.collapse(q.H);
  M.setPosition(keep, q.At);
  commit(q.P, q.Cert);
  return keep;
}

bool Remesher::tryFlip(int e, double margin)
{
  Decision& q = CQ;
  if (!queryFlip(e, margin, Op[0], q, false))
    return false;
  actFlip(q, nullptr);
  return true;
}

// The query of a flip of edge e: true, with the flip decided in q, if it raises the smallest angle
// of its two faces by more than `margin` and passes every constraint. Like queryCollapse(), it
// changes nothing but x, q and the lanes' scratch; with `track`, q.Read grows by what it read
// beyond the two faces' corners and the far corners' rings (isFlipOk()), which the caller's box
// holds.
bool Remesher::queryFlip(int e, double margin, OpScratch& x, Decision& q, bool track)
{
  if (!Opt.allowFlips || !M.isFlipOk(e))
    return false;
  // (seam edges are boundary edges of the cut mesh: isFlipOk refuses them)
  proposeFlip(e, q.P);
  double newMin;
  if (!checkGeometry(q.P, newMin))
    return false;
  if (!(newMin > oldMinAngle(q.P) + margin))
    return false;
  if (!certify(q.P, q.Cert, x, track ? &q.Read : nullptr))
    return false;
  q.E = e;
  return true;
}

void Remesher::actFlip(Decision& q, Box* wrote)
{
  recordChange(wrote, q.P, q.Cert);
  M.flip(q.E);
  commit(q.P, q.Cert);
  ++S.flips;
}

bool Remesher::tryRelocate(int v, const Vec3& target, double requiredMin)
{
  if (M.isLocked(v) || M.isIsolated(v))
    return false;
  Decision& q = CQ;
  if (!queryRelocationTo(v, target, requiredMin, Op[0], q, false))
    return false;
  actRelocation(q, nullptr);
  return true;
}

// The query of a relocation of v to `target` (geometry, quality >= requiredMin, fidelity): true,
// with the relocation decided in q. Changes nothing but x, q and the lanes' scratch; with `track`,
// q.Read also gets the target and what the certificate read.
bool Remesher::queryRelocationTo(int v, const Vec3& target, double requiredMin, OpScratch& x, Decision& q, bool track)
{
  if (track)
    q.Read.add(target);
  proposeRelocation(v, target, q.P, x.TmpFaces);
  double newMin;
  if (!checkGeometry(q.P, newMin) || newMin < requiredMin)
    return false;
  if (!certify(q.P, q.Cert, x, track ? &q.Read : nullptr))
    return false;
  q.V = v;
  q.At = target;
  return true;
}

// Relocation for quality: the centroid of the neighbours (boundary: of the two boundary neighbours)
// projected onto the input, then halfway there; must raise the ring's min angle by `margin`.
bool Remesher::relocateForQuality(int v, double margin)
{
  Decision& q = CQ;
  if (!queryRelocation(v, margin, Op[0], q, false))
    return false;
  actRelocation(q, nullptr);
  return true;
}

// The query of relocateForQuality(): true, with the relocation decided in q, if a target passes
// every constraint. Like queryCollapse(), it changes nothing but x, q and the lanes' scratch; with
// `track`, q.Read, which the caller gives the box of v's two rings, grows by every other place of
// the remesh it reads.
bool Remesher::queryRelocation(int v, double margin, OpScratch& x, Decision& q, bool track)
{
  if (M.isLocked(v) || M.isIsolated(v))
    return false;
  M.outgoing(v, x.Ring);
  Vec3 c = Vec3::Zero();
  int n = 0;
  if (M.isBoundaryVertex(v))
  {
    const int h = M.halfedge(v);
    c = M.position(M.to(h)) + M.position(M.from(M.prev(h)));
    n = 2;
  }
  else
  {
    for (int h : x.Ring)
    {
      c += M.position(M.to(h));
      ++n;
    }
  }
  x.Ring.clear();
  if (n == 0)
    return false;
  c /= n;
  const double oldMin = ringMinAngle(v, x.TmpFaces);
  const Vec3 pv = M.position(v);
  const Vec3 target = projectToInput(c, VI[v].F);
  for (double w : { 1.0, 0.5 })
    if (queryRelocationTo(v, pv + w * (target - pv), oldMin + margin, x, q, track))
      return true;
  return false;
}

void Remesher::actRelocation(Decision& q, Box* wrote)
{
  recordChange(wrote, q.P, q.Cert); // (before the move: the vertex's old place)
  M.setPosition(q.V, q.At);
  for (int f : q.P.OldFaces)
    M.touchFace(f);
  commit(q.P, q.Cert);
}

// Fidelity optimisation of one vertex (authors' least squares): sample pairs on its faces give
// linear equations in the vertex through its barycentric weight; a Gauss-Newton step, blended 0.9,
// twice. Applied only if all constraints hold; quality: no angle below min(floorAngle, current).
Vec3 Remesher::fidelityTarget(const Proposal& p) const
{
  const int v = p.Moved;
  Vec3 x = p.MovedPos;
  const int hint = VI[v].F;
  // The input face each sample's projection landed on: the second iteration's samples are near the
  // first's, so their descents start there. In the first, a sample on a triangle also starts from
  // the triangle's other corners' faces (the moved vertex may have come from far: a collapse).
  constexpr int MaxHints = 64;
  int hints[MaxHints];
  for (int it = 0; it < 2; ++it)
  {
    Vec3 num = Vec3::Zero();
    double den = 0;
    int k = 0; // (the sample's index)
    auto sample = [&](const Vec3& s, double w, int h2, int h3) {
      int found = Invalid;
      const bool again = it > 0 && k < MaxHints && hints[k] != Invalid;
      Vec3 y = again ? projectToInput(s, hints[k], Invalid, Invalid, &found)
                     : projectToInput(s, hint, h2, h3, &found);
      if (it == 0 && k < MaxHints)
        hints[k] = found;
      ++k;
      num += w * (y - s);
      den += w * w;
    };
    sample(x, 1.0, Invalid, Invalid);
    for (const auto& t : p.Tris)
    {
      Vec3 o = Vec3::Zero();
      int own = 0, other[2] = { Invalid, Invalid }, no = 0;
      for (int j = 0; j < 3; ++j)
        if (t.V[j] != v)
        {
          o += pos(p, t.V[j]);
          if (no < 2)
            other[no++] = VI[t.V[j]].F;
        }
        else
          ++own;
      if (own != 1)
        continue;
      sample((x + o) / 3.0, 1.0 / 3.0, other[0], other[1]);
      sample((4.0 * x + o) / 6.0, 2.0 / 3.0, other[0], other[1]);
    }
    if (den <= 0)
      return p.MovedPos;
    x += 0.9 * num / den;
  }
  return x;
}

bool Remesher::optimizeVertex(int v, double floorAngle)
{
  if (M.isLocked(v) || M.isIsolated(v))
    return false;
  Proposal p;
  proposeRelocation(v, M.position(v), p);
  const double oldMin = oldMinAngle(p);
  const Vec3 x = fidelityTarget(p);
  if ((x - M.position(v)).norm() < 1e-3 * Delta)
    return false;
  return tryRelocate(v, x, std::min(floorAngle, oldMin));
}

// Longest-side propagation path (Rivara): walk from the face's longest edge to the neighbour's longest
// edge until both faces agree (a terminal edge) or the boundary is reached; then flip the terminal
// edge if that improves it, else split it at its midpoint, optimise the new vertex and flip around it.
bool Remesher::splitLongestSide(int f, double alpha)
{
  auto longest = [&](int face) {
    auto hs = M.faceHalfedges(face);
    int best = hs[0];
    double bl = -1;
    for (int h : hs)
    {
      double l = (M.position(M.to(h)) - M.position(M.from(h))).squaredNorm();
      if (l > bl || (l == bl && h < best))
      {
        bl = l;
        best = h;
      }
    }
    return best;
  };
  int h = longest(f);
  for (int step = 0; step < 64; ++step)
  {
    const int o = Mesh::twin(h);
    if (M.isBoundaryHalfedge(o))
      break;
    const int g = M.face(o);
    const int hg = longest(g);
    if (Mesh::edge(hg) == Mesh::edge(h))
      break;
    h = hg;
  }
  const int e = Mesh::edge(h);
  if (M.isBoundaryEdge(e) && M.isLocked(M.from(h)) && M.isLocked(M.to(h)))
    return false; // a seam edge: its copy on the other side would not follow
  if (M.numVertices() >= MaxV)
  {
    S.hitVertexCap = true;
    return false;
  }
  if (M.numVertices() >= RoundMaxV)
    return false; // the escalation round's budget (run())
  // Refinement depth: a split vertex is one generation younger than the edge it splits. Bisection
  // alone does not raise angles, so past a few generations more splits only feed a runaway
  // refinement (seen at 40 degrees); the depth bound makes splits finite wherever they happen.
  Generation.resize(M.vertexCapacity(), 0);
  const int gen = 1 + std::max(Generation[M.from(h)], Generation[M.to(h)]);
  if (gen > MaxGeneration)
  {
    S.hitRefinementDepth = true;
    return false;
  }
  if (tryFlip(e, 1e-3))
    return true;
  // A split at the midpoint leaves the surface as it is: each new face is a part of an old one, so
  // its distance to the input is at most the old face's certified bound, and the two halves of an old
  // face together are that face, so every input certificate that named it stays true when it names
  // both halves. No certificate needs computing (the paper: the split's trigger is always true);
  // moving the new vertex afterwards is an ordinary, certified relocation.
  const int a = M.from(h), b = M.to(h);
  const Vec3 mid = 0.5 * (M.position(a) + M.position(b));
  {
    // That holds for the midpoint as computed only where its rounding is negligible: far from the
    // origin (coordinates 2^48 times the surface's size, found by the fuzzer) the rounded midpoint
    // moved the surface by a good part of delta and made crossings. The sum's rounding error, exact
    // by TwoSum, bounds how far the computed midpoint is from the true one.
    double dev = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double x = M.position(a)[k], y = M.position(b)[k], sum = x + y, yy = sum - x;
      dev = std::max(dev, 0.5 * std::abs((x - (sum - yy)) + (y - yy)));
    }
    if (dev > 1e-6 * Delta)
    {
      S.hitPrecisionLimit = true;
      return false;
    }
  }
  const int fh = M.face(2 * e), fo = M.face(2 * e + 1);
  // Two faces with the same apex (a closed two-face "pillow"): the split would join v to the apex twice.
  if (fh != Invalid && fo != Invalid && M.to(M.next(2 * e)) == M.to(M.next(2 * e + 1)))
    return false;
  if (Recording)
  {
    // what the split changes: the two faces (their corners' rings), the input faces that name them
    // as witnesses (which get the halves too) and those witnesses
    for (int parent : { fh, fo })
      if (parent != Invalid)
      {
        addFace(*Recording, parent);
        for (int t : Refs[parent])
        {
          addInputFace(*Recording, t);
          for (int w : InWit[t])
            addFace(*Recording, w);
        }
      }
  }
  const VInfo vi = queryNear(mid, VI[a].F, VI[b].F);
  const int v = M.split(e, mid);
  VI.resize(M.vertexCapacity());
  VI[v] = vi;
  SplitFloor.resize(M.vertexCapacity(), -1.0);
  SplitFloor[v] = alpha;
  SplitCause.resize(M.vertexCapacity(), Invalid);
  Generation.resize(M.vertexCapacity(), 0);
  Generation[v] = gen;
  {
    const int nf = M.faceCapacity();
    FErr.resize(nf, 0.0);
    Refs.resize(nf);
    const auto& added = M.lastNewFaces(); // the half of fh (if any) first, then the half of fo
    size_t k = 0;
    for (int parent : { fh, fo })
    {
      if (parent == Invalid)
        continue;
      const int half = added[k++];
      FErr[half] = FErr[parent];
      gridRemove(parent);
      gridInsert(parent);
      gridInsert(half);
      std::vector<int> users;
      for (int t : Refs[parent])
      {
        auto& w = InWit[t];
        if (std::find(w.begin(), w.end(), parent) == w.end() ||
          std::find(w.begin(), w.end(), half) != w.end())
          continue;
        w.push_back(half);
        std::sort(w.begin(), w.end());
        users.push_back(t);
      }
      for (int t : users)
        Refs[half].push_back(t);
    }
    ++Ops;
  }
  ++S.splits;
  M.vertexFaces(v, TmpFaces);
  for (int g : TmpFaces)
    for (int u : M.faceVertices(g))
      markChanged(u);
  optimizeVertex(v, Theta);
  flipAround(v);
  if (!M.isDeletedFace(f))
    SplitCause[v] = f;
  return true;
}

// Flips the edges opposite v where that raises the two faces' min angle (fidelity checked).
void Remesher::flipAround(int v)
{
  if (!Opt.allowFlips)
    return;
  M.outgoing(v, TmpOut);
  std::vector<int> opp;
  for (int h : TmpOut)
    if (!M.isBoundaryHalfedge(h))
      opp.push_back(Mesh::edge(M.next(h)));
  for (int e : opp)
    if (!M.isDeletedEdge(e) && tryFlip(e, 1e-3))
      ;
}

// ================================================================================================
// Queues
void Remesher::pushFace(int f)
{
  if (M.isDeletedFace(f))
    return;
  if (static_cast<int>(Queued.size()) <= f)
    Queued.resize(M.faceCapacity(), -1);
  if (Queued[f] == M.faceVersion(f))
    return; // already waiting with this version
  double a = faceMinAngle(f);
  if (a < Theta)
  {
    FaceHeap.push({ a, f, M.faceVersion(f) });
    Queued[f] = M.faceVersion(f);
  }
}

void Remesher::pushEdgesAround(int v)
{
  M.vertexFaces(v, TmpFaces);
  for (int f : TmpFaces)
    for (int h : M.faceHalfedges(f))
    {
      int e = Mesh::edge(h);
      if (static_cast<int>(EdgeStamp.size()) <= e)
        EdgeStamp.resize(M.edgeCapacity(), 0);
      double l = (M.position(M.to(h)) - M.position(M.from(h))).norm();
      EdgeHeap.push({ l, e, ++EdgeStamp[e] });
    }
}

bool Remesher::reportProgress(double f)
{
  if (Aborted)
    return false;
  if (Opt.progress && !Opt.progress(ProgressLo + (ProgressHi - ProgressLo) * std::clamp(f, 0.0, 1.0)))
  {
    Aborted = true;
    S.aborted = true;
    return false;
  }
  return true;
}

// ================================================================================================
// Phase 2: fidelity-only simplification, shortest edge first. An edge is re-queued only when an
// applied collapse changed its neighbourhood (stamps), so each pop either discards a stale entry or
// attempts a collapse, and attempts are bounded by the edges plus, per collapse, three per face
// around the survivor: it terminates.
void Remesher::simplify()
{
  collapsePass(true);
}

// The edge queue of the simplification and of the coarsening: shortest edge first; the edges around
// a survivor are pushed anew (stamped, so older entries of an edge are stale). Terminates: every
// success removes a vertex, and only a success pushes entries.
void Remesher::collapsePass(bool simplifying)
{
  // coarsening quality: every angle of the new patch above theta, and above the simplification's
  // guard where theta is smaller (theta = 0 must not mean needles)
  const double need = std::max(Theta, Opt.simplificationAngleGuard);
  EdgeHeap = MinHeap(); // (an aborted pass leaves entries)
  EdgeStamp.assign(M.edgeCapacity(), 0);
  for (int e = 0; e < M.edgeCapacity(); ++e)
    if (!M.isDeletedEdge(e))
    {
      int h = 2 * e;
      double l = (M.position(M.to(h)) - M.position(M.from(h))).norm();
      EdgeHeap.push({ l, e, EdgeStamp[e] });
    }
  const double total = static_cast<double>(EdgeHeap.size());
  long long pops = 0;
  const double alpha = simplifying ? 0 : need;
  // (a report at the start too: a short pass would otherwise not report at all, and the callback
  // could not stop it)
  if (!reportProgress(0.0))
    return;
  auto stale = [&](const HeapEntry& en) { return M.isDeletedEdge(en.Id) || en.Stamp != EdgeStamp[en.Id]; };
  // The next entry that is not stale (false when none is left, or the progress callback stopped).
  bool stopped = false;
  auto next = [&](HeapEntry& en) {
    while (!EdgeHeap.empty())
    {
      en = EdgeHeap.top();
      EdgeHeap.pop();
      if ((++pops & 255) == 0 && !reportProgress(std::min(1.0, pops / (3.0 * total))))
      {
        stopped = true;
        return false;
      }
      if (!stale(en))
        return true;
    }
    return false;
  };
  auto made = [&](int keep) {
    ++(simplifying ? S.simplifyCollapses : S.coarseningCollapses);
    if (!simplifying)
      Survivors.push_back(keep);
    if (2 * M.numFaces() < GridFaces)
      gridRebuild();
    pushEdgesAround(keep);
  };
  // Batches: the next edges of the queue whose footprints are apart, win[0...nw), at most Batch
  // among Lookahead * Batch, are decided against the mesh as it is now (on every lane, each
  // decision alone on its lane). Then, in that order, a decision is kept if its edge is not stale
  // and the box of what it read (its edge's two rings, every position it tried, the input faces
  // and witnesses its certificates read) meets none of the boxes of what the collapses made
  // before it in the batch changed: then it is the decision that edge would get after those
  // collapses. A decision not kept puts its entry back into the queue, to be decided again in a
  // later batch. So the pass makes, in order, the collapses of one edge at a
  // time over the batches' order of edges (the queue's order but for the edges a batch's
  // collapses push, which wait for the next batch), and its result does not depend on the
  // number of lanes or on which lane decided what. Termination: every batch settles win[0] (its
  // decision is always kept: a collapse, or the edge is dropped), entries go back only as they
  // were (set aside, or decided again), and only a collapse pushes new ones: so every batch
  // either removes a vertex or leaves one entry fewer.
  HeapEntry win[Batch];
  while (next(win[0]))
  {
    int nw = 1;
    if (Batches)
    {
      // (each edge's footprint, the box of its two rings, is where its decision's box starts)
      CB[0].Read = Box();
      addTwoRings(M.from(2 * win[0].Id), M.to(2 * win[0].Id), Op[0], CB[0].Read);
      int na = 0, looked = 1;
      HeapEntry en;
      while (nw < Batch && looked < Lookahead * Batch && next(en))
      {
        ++looked;
        // (first the box of the edge's one rings, inside that of its two rings: where it meets a
        // footprint already, so does the footprint)
        Box b;
        addOneRings(M.from(2 * en.Id), M.to(2 * en.Id), TmpOut, b);
        bool apart = apartFromBatch(b, nw);
        if (apart)
        {
          addTwoRings(M.from(2 * en.Id), M.to(2 * en.Id), Op[0], b);
          apart = apartFromBatch(b, nw);
        }
        if (apart)
        {
          win[nw] = en;
          CB[nw++].Read = b;
        }
        else
          Aside[na++] = en;
      }
      for (int k = 0; k < na; ++k)
        EdgeHeap.push(Aside[k]);
    }
    if (stopped)
      return;
    if (nw == 1)
    {
      const int keep = tryCollapse(2 * win[0].Id, alpha, simplifying);
      if (keep != Invalid)
        made(keep);
      continue;
    }
    int decided[Batch] = {}; // 1 no collapse, 2 a collapse
    ++BatchesRun;
    auto decide = [&](int i, OpScratch& x) {
      return queryCollapse(2 * win[i].Id, alpha, simplifying, x, CB[i], i > 0);
    };
    decideAll(nw, decided, decide);
    Wrote.clear();
    for (int i = 0; i < nw; ++i)
    {
      if (stale(win[i]))
        continue; // (an earlier collapse of the batch removed the edge or pushed it anew)
      if (!stillHolds(i))
      {
        EdgeHeap.push(win[i]);
        continue;
      }
      if (i > 0)
        ++LaterKept;
      if (decided[i] == 2)
      {
        Wrote.emplace_back();
        made(actCollapse(CB[i], &Wrote.back()));
      }
    }
  }
}

// ================================================================================================
// Phase 3: the dynamic priority queue of small angles (paper, section 2). Stale entries (deleted face
// or changed version) are skipped at pop; every face an operator changes or creates is pushed anew,
// and so is the popped face if it survived unchanged (a split elsewhere). A face on which every
// operator fails is dropped until an operator changes it; a face id is treated at most MaxTreatments
// times by collapses, flips and relocations. Termination: splits are bounded by the vertex cap and
// the generation limit, collapses by the vertices ever created, and every flip or relocation is a
// treatment of some face id, of which there are finitely many (ids are created only by splits);
// iterations are capped by MaxOps anyway.
void Remesher::anglePass()
{
  struct Marking
  {
    bool& Flag;
    explicit Marking(bool& f)
      : Flag(f)
    {
      Flag = true;
    }
    ~Marking() { Flag = false; }
  } marking(MarkChanges);
  gridRebuild();
  for (int f = 0; f < M.faceCapacity(); ++f)
    pushFace(f);
  const double initial = std::max<double>(1.0, static_cast<double>(FaceHeap.size()));
  std::vector<int> before;
  // A face taken from the queue: its entry, smallest angle, shortest edge (the halfedge opposite
  // the smallest angle) and what its decision found (Kind: 0 nothing, 1 a collapse of H, 2 a flip
  // of the edge of halfedge H, 3 a relocation of V).
  struct Job
  {
    HeapEntry En;
    double Alpha;
    int H, Kind, FlipH, V;
  };
  Job jobs[Batch];
  // The cheap operators of a face, in order (the decision of job i, in CB[i]): a collapse of the
  // shortest edge, a flip of one of the two others (longest first), a relocation of a vertex of the
  // short edge, then of the apex of the small angle.
  auto decide = [&](int i, OpScratch& x) {
    Job& j = jobs[i];
    Decision& q = CB[i];
    const bool track = i > 0;
    j.Kind = 0;
    if (queryCollapse(j.H, j.Alpha, false, x, q, track))
    {
      j.Kind = 1;
      return true;
    }
    if (Opt.allowFlips)
    {
      int others[2], n = 0;
      for (int h : M.faceHalfedges(M.face(j.H)))
        if (h != j.H)
          others[n++] = h;
      const double l0 = (M.position(M.to(others[0])) - M.position(M.from(others[0]))).squaredNorm();
      const double l1 = (M.position(M.to(others[1])) - M.position(M.from(others[1]))).squaredNorm();
      if (l1 > l0)
        std::swap(others[0], others[1]);
      for (int h : others)
        if (queryFlip(Mesh::edge(h), 1e-3, x, q, track))
        {
          j.Kind = 2;
          j.FlipH = h;
          return true;
        }
    }
    for (int v : { M.from(j.H), M.to(j.H), M.to(M.next(j.H)) })
      if (queryRelocation(v, 0.1, x, q, track))
      {
        j.Kind = 3;
        j.V = v;
        return true;
      }
    return false;
  };
  // Batches (Batches; else one face at a time): from the queue, the next faces below theta whose
  // footprints (the boxes of their corners' two rings) are apart, at most Batch of them among
  // Lookahead * Batch, are decided against the mesh as it is now (on every lane). Then, in the
  // queue's order, a face is treated if nothing made before it in the batch changed what its
  // decision read (the boxes, as in collapsePass()): its decided operator is made; where none was
  // found, the boundary-corner test and the split run then, one at a time against the mesh as it
  // is, recording what they change. A face whose decision is not kept goes back to the queue. The
  // first face of a batch is always treated, so every batch is at least one iteration of the pass.
  // Termination: every treatment is an iteration, capped by MaxOps (see above for why the pass
  // ends before that).
  while (!FaceHeap.empty())
  {
    int nw = 0, na = 0, looked = 0;
    const int most = Batches ? Batch : 1;
    while (nw < most && looked < Lookahead * most && !FaceHeap.empty())
    {
      const HeapEntry en = FaceHeap.top();
      FaceHeap.pop();
      const int f = en.Id;
      if (M.isDeletedFace(f) || en.Stamp != M.faceVersion(f))
        continue;
      ++looked;
      // A face that operators have already treated MaxTreatments times without getting it above
      // theta is left as it is: other operators keep undoing the improvement (a cycle of
      // relocation, split and collapse around it, seen on the bunny at 40 degrees). This bounds the
      // work per face id.
      if (static_cast<int>(Treated.size()) <= f)
        Treated.resize(M.faceCapacity(), 0);
      const double alpha = faceMinAngle(f);
      if (Treated[f] >= MaxTreatments || alpha >= Theta)
      {
        S.hitTreatmentCap = S.hitTreatmentCap || Treated[f] >= MaxTreatments;
        Queued[f] = -1;
        continue;
      }
      const auto fv = M.faceVertices(f);
      Box b;
      if (Batches)
      {
        addTwoRings(fv[0], fv[1], Op[0], b);
        addTwoRings(fv[2], Invalid, Op[0], b);
        if (!apartFromBatch(b, nw))
        {
          Aside[na++] = en;
          continue;
        }
      }
      // the halfedge opposite the smallest angle is the face's shortest edge
      int hmin = Invalid;
      double lmin = Inf;
      for (int h : M.faceHalfedges(f))
      {
        const double l = (M.position(M.to(h)) - M.position(M.from(h))).squaredNorm();
        if (l < lmin)
        {
          lmin = l;
          hmin = h;
        }
      }
      CB[nw].Read = b;
      jobs[nw++] = { en, alpha, hmin, 0, Invalid, Invalid };
    }
    for (int k = 0; k < na; ++k)
      FaceHeap.push(Aside[k]);
    if (nw == 0)
      continue;
    int decided[Batch] = {};
    if (nw > 1)
      ++BatchesRun;
    decideAll(nw, decided, decide);
    Wrote.clear();
    for (int i = 0; i < nw; ++i)
    {
      Job& j = jobs[i];
      const int f = j.En.Id;
      if (M.isDeletedFace(f) || j.En.Stamp != M.faceVersion(f) || !stillHolds(i))
      {
        // decided again later, if it is still below theta (queued anew, unless an earlier
        // treatment of the batch queued it already)
        if (Queued[f] == j.En.Stamp)
          Queued[f] = -1;
        pushFace(f);
        continue;
      }
      Queued[f] = -1;
      if (i > 0)
        ++LaterKept;
      if (++S.iterations > MaxOps)
      {
        S.hitOperationCap = true;
        return;
      }
      if ((S.iterations & 63) == 0 &&
        !reportProgress(1.0 - std::min(1.0, static_cast<double>(FaceHeap.size()) / initial)))
        return;
      Wrote.emplace_back();
      Box& wrote = Wrote.back();
      const auto fv = M.faceVertices(f);
      bool done = true, splitDone = false;
      int touched[3] = { Invalid, Invalid, Invalid };
      if (j.Kind == 1)
      {
        touched[0] = actCollapse(CB[i], &wrote);
        ++S.collapses;
      }
      else if (j.Kind == 2)
      {
        touched[0] = M.from(j.FlipH);
        touched[1] = M.to(j.FlipH);
        actFlip(CB[i], &wrote);
      }
      else if (j.Kind == 3)
      {
        actRelocation(CB[i], &wrote);
        ++S.relocations;
        touched[0] = j.V;
      }
      else
      {
        // A boundary corner whose faces together span less than theta (a sharp corner of the
        // input's boundary, which the bound keeps in place): no face there can reach theta, and
        // splits would only add faces with smaller angles at it (seen on single input triangles
        // with a needle corner, split up to the vertex cap). Collapses and relocations above may
        // still move it.
        const int apex = M.to(M.next(j.H));
        if (M.isBoundaryVertex(apex) && M.nextCopy(apex) == apex) // (not a seam: only one side here)
        {
          M.vertexFaces(apex, before);
          double total = 0;
          for (int g : before)
          {
            const auto gv = M.faceVertices(g);
            const int k = gv[0] == apex ? 0 : gv[1] == apex ? 1 : 2;
            total += angleAt(M.position(gv[k]), M.position(gv[(k + 1) % 3]), M.position(gv[(k + 2) % 3]));
          }
          if (total < Theta)
          {
            ++S.failedFaces;
            continue;
          }
        }
        const int vcap = M.vertexCapacity();
        Recording = &wrote; // (what the split and its flips and relocation change)
        done = splitLongestSide(f, j.Alpha);
        Recording = nullptr;
        if (done)
        {
          splitDone = true;
          // the new vertex (if any) is the last one; flips may have happened around it
          if (M.vertexCapacity() > vcap)
            touched[0] = M.vertexCapacity() - 1;
          else
          {
            touched[0] = fv[0];
            touched[1] = fv[1];
            touched[2] = fv[2];
          }
        }
      }
      if (Trace > 1)
        std::fprintf(stderr, "it %lld f %d alpha %.3f -> %s c%lld f%lld r%lld s%lld V%d\n", S.iterations, f,
          j.Alpha, done ? "ok" : "fail", S.collapses, S.flips, S.relocations, S.splits, M.numVertices());
      if (!done)
      {
        ++S.failedFaces;
        continue;
      }
      // splits are bounded on their own (vertex cap, generations) and a long sliver needs many
      if (!splitDone)
        ++Treated[f]; // (sized for f when it was taken)
      // re-queue: faces around every touched vertex and their neighbours, and f itself
      for (int v : touched)
      {
        if (v == Invalid || M.isDeletedVertex(v))
          continue;
        M.outgoing(v, TmpOut);
        std::vector<int> ring;
        for (int h : TmpOut)
          ring.push_back(M.to(h));
        ring.push_back(v);
        for (int u : ring)
        {
          M.vertexFaces(u, before);
          for (int g : before)
            pushFace(g);
        }
      }
      pushFace(f);
    }
  }
}

// ================================================================================================
// Phase 4: the angle pass leaves vertices that the bound and theta no longer need (its splits are
// local, and its relocations and flips make room): the coarsening collapses every edge whose
// collapse keeps each angle of the patch above theta (and the guard) within the bound, shortest
// first; the relocation pass then raises angles, which lets a second coarsening remove more; a last
// relocation pass follows, local to what the second coarsening changed. The coarsening changes the
// whole surface, as the simplification does: it runs only with it. Progress goes from lo to hi.
void Remesher::finishingPasses(double lo, double hi)
{
  const bool coarsen = Opt.coarsening && Opt.initialSimplification;
  const double w = hi - lo;
  Survivors.clear();
  if (coarsen && !Aborted)
  {
    ProgressLo = lo;
    ProgressHi = lo + 0.3 * w;
    collapsePass(false);
  }
  if (coarsen && Opt.finalRelocation && !Aborted)
  {
    ProgressLo = lo + 0.3 * w;
    ProgressHi = lo + 0.55 * w;
    finalRelocation(Scope::Everywhere);
    if (!Aborted)
    {
      ProgressLo = lo + 0.55 * w;
      ProgressHi = lo + 0.7 * w;
      Survivors.clear();
      collapsePass(false);
    }
    // the whole mesh was relocated just before: the last pass relocates where the second
    // coarsening changed it (the survivors and their neighbours)
    if (!Aborted)
    {
      ProgressLo = lo + 0.7 * w;
      ProgressHi = hi;
      finalRelocation(Scope::AroundSurvivors);
    }
  }
  else if (Opt.finalRelocation && !Aborted)
  {
    // (after the simplification the whole surface has changed anyway; without it, only where the
    // angle pass changed faces)
    ProgressLo = lo;
    ProgressHi = hi;
    finalRelocation(Opt.initialSimplification ? Scope::Everywhere : Scope::WhereChanged);
  }
}

// Final relocation, smallest incident angle first, when it raises the ring's min angle by at least
// 0.1 degree within the bound, over the vertices of `scope`.
void Remesher::finalRelocation(Scope scope)
{
  std::vector<std::pair<double, int>> order;
  std::vector<char> take;
  const bool local = scope != Scope::Everywhere;
  if (scope == Scope::WhereChanged)
  {
    take = Changed;
    take.resize(M.vertexCapacity(), 0);
  }
  else if (local)
  {
    take.assign(M.vertexCapacity(), 0);
    for (int k : Survivors)
      if (!M.isDeletedVertex(k) && !M.isIsolated(k))
      {
        take[k] = 1;
        M.outgoing(k, TmpOut);
        for (int h : TmpOut)
          take[M.to(h)] = 1;
      }
  }
  for (int v = 0; v < M.vertexCapacity(); ++v)
  {
    if (M.isDeletedVertex(v) || M.isIsolated(v) || M.isLocked(v) || (local && !take[v]))
      continue;
    order.emplace_back(ringMinAngle(v), v);
  }
  std::sort(order.begin(), order.end());
  size_t end = 0; // (the vertices with an angle below 60 degrees)
  while (end < order.size() && order[end].first < 60.0 - 1e-9)
    ++end;
  // Batches (Batches, as collapsePass() makes them): from the first vertex of the order not yet
  // done, the next ones whose footprints (the boxes of their two rings) are apart, at most Batch
  // of them among Lookahead * Batch, are decided against the mesh as it is now (on every lane).
  // Then, in the order, a decision is kept (its vertex done) if the box of what it read meets none
  // of the boxes of what the relocations made before it in the batch changed: then it is the
  // decision that vertex would get after those. A vertex whose decision is not kept is decided
  // again in a later batch. The first decision of a batch is always kept, so every batch marks a
  // vertex done and the pass ends. Without batches, one vertex at a time in the order.
  std::vector<char> done(end, 0);
  size_t first = 0, report = 0;
  while (true)
  {
    while (first < end && done[first])
      ++first;
    if (first >= end)
      break;
    if (first >= report)
    {
      if (!reportProgress(static_cast<double>(first) / order.size()))
        return;
      report = first + 256;
    }
    if (!Batches)
    {
      if (relocateForQuality(order[first].second, 0.1))
        ++S.finalRelocations;
      done[first] = 1;
      continue;
    }
    size_t sel[Batch];
    int nw = 0, looked = 0;
    for (size_t j = first; j < end && nw < Batch && looked < Lookahead * Batch; ++j)
    {
      if (done[j])
        continue;
      ++looked;
      const int v = order[j].second;
      Box b;
      addTwoRings(v, Invalid, Op[0], b);
      if (apartFromBatch(b, nw))
      {
        CB[nw].Read = b;
        sel[nw++] = j;
      }
    }
    int decided[Batch] = {};
    if (nw > 1)
      ++BatchesRun;
    auto decide = [&](int k, OpScratch& x) {
      return queryRelocation(order[sel[k]].second, 0.1, x, CB[k], k > 0);
    };
    decideAll(nw, decided, decide);
    Wrote.clear();
    for (int k = 0; k < nw; ++k)
    {
      if (!stillHolds(k))
        continue;
      if (k > 0)
        ++LaterKept;
      done[sel[k]] = 1;
      if (decided[k] == 2)
      {
        Wrote.emplace_back();
        actRelocation(CB[k], &Wrote.back());
        ++S.finalRelocations;
      }
    }
  }
}

// ================================================================================================
// Phase 5: output. Seam copies (locked vertices with one input id) become one point again. The
// reported errors are the certificates refined to 5% of delta (unrefined after an abort).
void Remesher::extract()
{
  std::vector<int> map(M.vertexCapacity(), Invalid);
  std::vector<int> origMap(InP.size(), Invalid);
  Res.points.clear();
  for (int v = 0; v < M.vertexCapacity(); ++v)
  {
    if (M.isDeletedVertex(v) || M.isIsolated(v))
      continue;
    int o = M.originalVertex(v);
    if (M.isLocked(v) && o >= 0)
    {
      if (origMap[o] == Invalid)
      {
        origMap[o] = static_cast<int>(Res.points.size());
        Res.points.push_back(M.position(v));
      }
      map[v] = origMap[o];
    }
    else
    {
      map[v] = static_cast<int>(Res.points.size());
      Res.points.push_back(M.position(v));
    }
  }
  const double tol = 0.05 * Delta;
  double r2i = 0, omin = 180;
  Res.triangles.clear();
  Res.faceMinAngle.clear();
  Res.faceError.clear();
  // remesh -> input: each face's certificate refined to tol, as tasks (each writes its own entry)
  std::vector<int> live;
  for (int f = 0; f < M.faceCapacity(); ++f)
    if (!M.isDeletedFace(f))
      live.push_back(f);
  std::vector<double> refined(live.size());
  {
    constexpr int FacesPerTask = 32;
    const int n = static_cast<int>(live.size()), nt = (n + FacesPerTask - 1) / FacesPerTask;
    Lanes->run(nt, [&](int j, int lane) {
      for (int k = j * FacesPerTask; k < std::min(n, (j + 1) * FacesPerTask); ++k)
      {
        const int f = live[k];
        auto fv = M.faceVertices(f);
        // after an abort the certificates are reported as they stand (valid, less tight):
        // refining them would cost as much as a phase on a large mesh
        double e = FErr[f];
        if (!Aborted)
          e = std::min(e, boundRemeshTriangle(M.position(fv[0]), M.position(fv[1]), M.position(fv[2]),
            VI[fv[0]], VI[fv[1]], VI[fv[2]], Inf, tol, lane));
        refined[k] = e;
      }
      return true;
    });
  }
  for (size_t k = 0; k < live.size(); ++k)
  {
    const int f = live[k];
    auto fv = M.faceVertices(f);
    Res.triangles.push_back({ map[fv[0]], map[fv[1]], map[fv[2]] });
    double a = faceMinAngle(f);
    Res.faceMinAngle.push_back(a);
    omin = std::min(omin, a);
    const double e = refined[k];
    Res.faceError.push_back(e);
    r2i = std::max(r2i, e);
    if (a < Theta - 1e-9)
      ++S.facesBelowMinAngle;
  }
  // input -> remesh: tighten the certificates against their witnesses and their neighbours, largest
  // first. Only the maximum is reported, and a face whose certificate is already at most the
  // maximum so far cannot raise it, nor can any after it: the result is that of refining every face.
  double i2r = 0;
  std::vector<Cand> cands;
  std::vector<int> wit;
  std::vector<int> order(InT.size());
  for (size_t t = 0; t < InT.size(); ++t)
    order[t] = static_cast<int>(t);
  std::sort(order.begin(), order.end(),
    [&](int a, int b) { return InErr[a] > InErr[b] || (InErr[a] == InErr[b] && a < b); });
  for (int t : order)
  {
    if (Aborted)
    {
      i2r = std::max(i2r, InErr[t]);
      continue;
    }
    if (InErr[t] <= i2r)
      break;
    cands.clear();
    OpScratch& x = Op[0];
    x.fit(M.faceCapacity(), M.vertexCapacity(), static_cast<int>(InT.size()));
    ++x.FaceStampNow;
    for (int w : InWit[t])
      for (int v : M.faceVertices(w))
        addFacesAround(v, x.FaceStampNow, cands, x);
    double b = boundInputTriangle(t, cands, Inf, tol, wit, 0);
    i2r = std::max(i2r, std::min(b, InErr[t]));
  }
  S.outputVertices = static_cast<int>(Res.points.size());
  S.outputFaces = static_cast<int>(Res.triangles.size());
  S.outputMinAngle = Res.triangles.empty() ? 0 : omin;
  S.maxErrorRemeshToInput = r2i;
  S.maxErrorInputToRemesh = i2r;
  S.maxError = std::max(r2i, i2r);
  S.reachedMinAngle = S.facesBelowMinAngle == 0;
}

bool Remesher::run()
{
  auto t0 = std::chrono::steady_clock::now();
  if (!(Opt.maxError > 0) || !std::isfinite(Opt.maxError))
  {
    Res.message = "the error bound must be a positive finite distance";
    return false;
  }
  if (!(Opt.minAngle >= 0 && Opt.minAngle < 60))
  {
    Res.message = "the minimal angle must lie in [0, 60) degrees";
    return false;
  }
  Opt.certifyDepth = std::clamp(Opt.certifyDepth, 0, 40);
  {
    // (more threads than the machine has would only spin against each other: at most its hardware
    // threads, where it tells them)
    const int hardware = static_cast<int>(std::thread::hardware_concurrency());
    int threads = Opt.threads;
    if (threads <= 0)
      threads = std::clamp(hardware, 1, 2);
    threads = std::clamp(threads, 1, std::min(MaxThreads, hardware > 0 ? hardware : MaxThreads));
    Lanes = std::make_unique<TaskLanes>(threads);
    threads = Lanes->lanes(); // (fewer if the system refused a thread)
    S.threads = threads;
    LockQuery = threads > 1;
    Sc.resize(threads);
    Op.resize(threads);
    for (int k = 0; k < threads; ++k)
      Op[k].Lane = k;
  }
  if (!setUp())
    return false;
  auto last = t0;
  auto lap = [&](const char* what) {
    if (!Trace)
      return;
    auto now = std::chrono::steady_clock::now();
    std::fprintf(stderr, "phase %s: %.3f s, certify calls %lld (fail: screen %lld vertex %lld r2i %lld i2r %lld), V %d\n", what,
      std::chrono::duration<double>(now - last).count(), osum(&OpScratch::CertifyCalls), osum(&OpScratch::FailScreen), osum(&OpScratch::FailVertex), osum(&OpScratch::FailR2I), osum(&OpScratch::FailI2R), M.numVertices());
    std::fprintf(stderr, "   angle-pass iterations %lld, rejected for crossing %lld, batches of collapses or relocations %lld (later decisions kept %lld)\n", S.iterations, osum(&OpScratch::FailCrossing), BatchesRun, LaterKept);
    std::fprintf(stderr, "   remesh-to-input bounds %lld, bisections %lld, proven violations %lld, budget exhausted %lld, wedge bounds %lld (certified %lld), prism bounds %lld (certified %lld)\n", isum(&Scratch::RCalls), isum(&Scratch::RSplits), isum(&Scratch::RViol), isum(&Scratch::RExhaust), isum(&Scratch::RFans), isum(&Scratch::RFanWins), isum(&Scratch::RPrisms), isum(&Scratch::RPrismWins));
    std::fprintf(stderr, "   seconds: vertex %.3f screening %.3f bounds and crossings (tasks) %.3f\n", osec(0), osec(1), osec(2));
    std::fprintf(stderr, "   input-to-remesh quick %lld, bounds %lld, bisections %lld, entries %lld exact %lld, wedge bounds %lld (certified %lld), local %lld\n", isum(&Scratch::IQuick), isum(&Scratch::ICalls), isum(&Scratch::ISplits), isum(&Scratch::IEntries), isum(&Scratch::IExact), isum(&Scratch::IFans), isum(&Scratch::IFanWins), isum(&Scratch::ILocal));
    last = now;
  };
  lap("setup");
  if (Opt.initialSimplification)
  {
    ProgressLo = 0.0;
    ProgressHi = 0.4;
    simplify();
  }
  lap("simplify");
  // What the angle pass starts from, to return if it ends below the smallest angle it started with
  // (with a tiny bound the splits can leave smaller angles than they meant to remove: a
  // tetrahedron at 45 degrees and delta 1e-9 went from 35.3 to 30 degrees, found by the fuzzer).
  // The whole state extract() reads; small after the simplification.
  struct Start
  {
    Mesh Mesh_;
    std::vector<double> FErr_, InErr_;
    std::vector<VInfo> VI_;
    // (the witness lists flat, one input face's after the other's: one copy of the data instead of
    // an allocation per input face, which was most of the snapshot's time; rebuilt only to restore)
    std::vector<size_t> WitStart_;
    std::vector<int> Wit_;
    double MinAngle = 180;
  };
  std::unique_ptr<Start> start;
  if (!Aborted)
  {
    start = std::make_unique<Start>();
    start->Mesh_ = M;
    start->FErr_ = FErr;
    start->InErr_ = InErr;
    start->VI_ = VI;
    size_t total = 0;
    for (const auto& w : InWit)
      total += w.size();
    start->WitStart_.reserve(InWit.size() + 1);
    start->Wit_.reserve(total);
    for (const auto& w : InWit)
    {
      start->WitStart_.push_back(start->Wit_.size());
      start->Wit_.insert(start->Wit_.end(), w.begin(), w.end());
    }
    start->WitStart_.push_back(start->Wit_.size());
    start->MinAngle = meshMinAngle();
  }
  if (!Aborted)
  {
    ProgressLo = 0.4;
    ProgressHi = 0.85;
    anglePass();
  }
  lap("angle");
  if (!Aborted)
    finishingPasses(0.85, 1.0);
  lap("final");
  extract();
  lap("extract");
  // Escalation: where faces are left below theta and the split depth refused a split, the angle pass
  // runs again with 4 more generations allowed, fresh treatment counts and a budget of new vertices
  // (on the CAD corners of fandisk or max planck a sliver can need one or two more levels than
  // elsewhere). At most EscalationRounds rounds, each a terminating angle pass. The result is kept
  // only if its smallest angle is larger; otherwise the mesh from before is returned.
  if (!Aborted && !S.reachedMinAngle && S.hitRefinementDepth && !S.hitVertexCap && !S.hitOperationCap)
  {
    const Result before = Res;
    const int start = M.numVertices();
    RoundMaxV = start + std::max(200, start / 4);
    ProgressLo = ProgressHi = 1.0; // (the progress stays at its end; the callback can still abort)
    for (int round = 0; round < EscalationRounds && !Aborted && anyFaceBelowTheta() &&
         M.numVertices() < RoundMaxV && !S.hitOperationCap;
         ++round)
    {
      MaxGeneration += 4;
      std::fill(Treated.begin(), Treated.end(), 0);
      anglePass();
    }
    if (!Aborted)
      finishingPasses(1.0, 1.0);
    S.facesBelowMinAngle = 0;
    extract();
    lap("escalation");
    if (Aborted || !(S.outputMinAngle > before.stats.outputMinAngle))
    {
      Res = before;
      S.aborted = Aborted; // an abort during the escalation is still reported (found by the fuzzer)
    }
  }
  if (start && !Aborted && !S.reachedMinAngle && S.outputMinAngle < start->MinAngle - 1e-9)
  {
    std::ostringstream w;
    w << "the angle pass ended at " << S.outputMinAngle << " degrees, below the " << start->MinAngle
      << " it started from: the output is the mesh it started from";
    M = std::move(start->Mesh_);
    FErr = std::move(start->FErr_);
    InErr = std::move(start->InErr_);
    VI = std::move(start->VI_);
    InWit.assign(start->WitStart_.size() - 1, {});
    for (size_t t = 0; t + 1 < start->WitStart_.size(); ++t)
      InWit[t].assign(start->Wit_.begin() + start->WitStart_[t], start->Wit_.begin() + start->WitStart_[t + 1]);
    S.facesBelowMinAngle = 0;
    extract();
    S.keptStart = true;
    Res.warnings.push_back(w.str());
  }
  if (S.hitVertexCap)
    Res.warnings.push_back("the vertex cap stopped some splits (Options::maxVertices)");
  if (S.hitOperationCap)
    Res.warnings.push_back("the operation cap ended the angle pass (Options::maxOperations)");
  if (S.hitTreatmentCap)
    Res.warnings.push_back("some faces were left after 16 treatments that other operators undid");
  if (S.hitRefinementDepth)
    Res.warnings.push_back("some splits were refused: local refinement reached its depth limit");
  if (S.hitPrecisionLimit)
    Res.warnings.push_back("some splits were refused: the coordinates are too far from the origin "
                           "for the error bound (their rounding is not negligible); translate the "
                           "surface towards the origin");
  if (!S.reachedMinAngle && !Aborted)
  {
    std::ostringstream w;
    w << S.facesBelowMinAngle << " face(s) keep an angle below " << Theta
      << " degrees (achieved minimum " << S.outputMinAngle
      << "): no operator could improve them within the error bound";
    Res.warnings.push_back(w.str());
  }
  if (Aborted)
    Res.warnings.push_back("aborted: the output is the valid mesh reached so far");
  S.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}
} // namespace

Result remesh(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& tris,
  const ClosestPointQuery& query, const Options& options)
{
  Result res;
  for (const auto& t : tris)
    for (int v : t)
      if (v < 0 || v >= static_cast<int>(points.size()))
      {
        res.message = "a triangle indexes a point that does not exist";
        return res;
      }
  // Non-finite coordinates would poison every distance and the crossing grid's cell indices.
  for (const auto& t : tris)
    for (int v : t)
      if (!points[v].allFinite())
      {
        res.message = "a triangle uses a point with a NaN or infinite coordinate";
        return res;
      }
  // Angles and distances multiply up to four lengths: outside this range of sizes they overflow or
  // underflow in double precision and the reported angles and bounds would be wrong.
  if (!tris.empty())
  {
    Vec3 lo = points[tris[0][0]], hi = lo;
    for (const auto& t : tris)
      for (int v : t)
      {
        lo = lo.cwiseMin(points[v]);
        hi = hi.cwiseMax(points[v]);
      }
    const double diagonal = (hi - lo).norm();
    if (std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()) > MaxCoordinate ||
      diagonal < MinDiagonal)
    {
      std::ostringstream m;
      m << "the surface's size is out of range: coordinates must lie within +-" << MaxCoordinate
        << " and the bounding-box diagonal (here " << diagonal << ") be at least " << MinDiagonal
        << "; scale the input";
      res.message = m.str();
      return res;
    }
  }
  if (tris.empty())
  {
    res.ok = true;
    res.stats.reachedMinAngle = true;
    return res;
  }
  // An input whose every angle is already at least theta needs no change: the angle pass finds no
  // work, and the simplification and final relocation, which would change the whole surface, are
  // skipped, so the output is the input (validated, consistently oriented, unused points left out).
  // Not for theta = 0, which every mesh meets: there the phases run as the options ask.
  Options opt = options;
  bool perfect = opt.minAngle > 0;
  for (size_t i = 0; perfect && i < tris.size(); ++i)
    perfect = minAngle(points[tris[i][0]], points[tris[i][1]], points[tris[i][2]]) >= opt.minAngle;
  if (perfect)
  {
    opt.initialSimplification = false;
    opt.coarsening = false;
    opt.finalRelocation = false;
  }
  Remesher r(points, tris, query, opt, res);
  res.ok = r.run();
  return res;
}
} // namespace ebr
