// SPDX-License-Identifier: BSD-3-Clause
//
// Phase 3: the dynamic priority queue of small angles.
#include "ebrBatches.h"


namespace ebr
{
namespace detail
{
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
  Grid.rebuild(Remesh);
  if (!reportProgress(0.0)) // (the rebuild and the count take a tenth of a second on a large mesh)
    return;
  // (the splits' room below the input's contacts: none to count where the input has none)
  RemeshContacts = CountedContacts = InputContacts.Meets > 0 ? countContacts() : Contacts();
  if (!reportProgress(0.0))
    return;
  for (int f = 0; f < Remesh.faceCapacity(); ++f)
    pushFace(f);
  const double initial = std::max<double>(1.0, static_cast<double>(FaceHeap.size()));
  AngleJob jobs[BatchSize];
  auto decide = [&](int i, OpScratch& x) { return decideCheapOperator(jobs[i], BatchDecision[i], x, i > 0); };
  // Batches (with UseBatches; else one face at a time): from the queue, the next faces below theta
  // whose footprints (the boxes of their corners' two rings) are apart, at most BatchSize of them
  // among BatchLookahead * BatchSize, are decided against the mesh as it is now (on every lane).
  // Then, in the queue's order, a face is treated if nothing made before it in the batch changed
  // what its decision read (the boxes, as in collapsePass()): its decided operator is made; where
  // none was found, the boundary-corner test and the split run then, one at a time against the
  // mesh as it is, recording what they change. A face whose decision is not kept goes back to the
  // queue. The first face of a batch is always treated, so every batch is at least one iteration
  // of the pass. Termination: every treatment is an iteration, capped by MaxOps (see above for why
  // the pass ends before that).
  while (!FaceHeap.empty())
  {
    const int nw = selectAngleBatch(jobs);
    if (nw == 0)
      continue;
    Verdict decided[BatchSize] = {};
    if (nw > 1)
      ++BatchesRun;
    decideAll(nw, decided, decide);
    if (Aborted)
      return;
    Wrote.clear();
    for (int i = 0; i < nw; ++i)
    {
      AngleJob& j = jobs[i];
      const int f = j.En.Id;
      if (Remesh.isDeletedFace(f) || j.En.Stamp != Remesh.faceVersion(f) || !stillHolds(i))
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
      if (++Statistics.iterations > MaxOps)
      {
        Statistics.hitOperationCap = true;
        return;
      }
      if ((Statistics.iterations & 63) == 0 &&
        !reportProgress(1.0 - std::min(1.0, static_cast<double>(FaceHeap.size()) / initial)))
        return;
      Wrote.emplace_back();
      treatFace(j, BatchDecision[i], Wrote.back());
    }
  }
}

// The next faces of the queue for one batch (see anglePass()): stale entries and faces no longer
// below theta, or treated MaxTreatments times, leave the queue; faces whose footprints meet the
// batch's are set aside and go back. Returns how many jobs it filled.
int Remesher::selectAngleBatch(AngleJob* jobs)
{
  int nw = 0, na = 0, looked = 0;
  const int most = UseBatches ? BatchSize : 1;
  while (nw < most && looked < BatchLookahead * most && !FaceHeap.empty())
  {
    const HeapEntry en = FaceHeap.top();
    FaceHeap.pop();
    const int f = en.Id;
    if (Remesh.isDeletedFace(f) || en.Stamp != Remesh.faceVersion(f))
      continue;
    ++looked;
    // A face that operators have already treated MaxTreatments times without getting it above
    // theta is left as it is: other operators keep undoing the improvement (a cycle of
    // relocation, split and collapse around it, seen on the bunny at 40 degrees). This bounds the
    // work per face id.
    if (static_cast<int>(Treated.size()) <= f)
      Treated.resize(Remesh.faceCapacity(), 0);
    const double alpha = faceMinAngle(f);
    if (Treated[f] >= MaxTreatments || alpha >= Theta)
    {
      Statistics.hitTreatmentCap = Statistics.hitTreatmentCap || Treated[f] >= MaxTreatments;
      Queued[f] = -1;
      continue;
    }
    const auto fv = Remesh.faceVertices(f);
    Box b;
    if (UseBatches)
    {
      addTwoRings(fv[0], fv[1], DecideScratch[0], b);
      addTwoRings(fv[2], Invalid, DecideScratch[0], b);
      if (!apartFromBatch(b, nw))
      {
        Aside[na++] = en;
        continue;
      }
    }
    // the halfedge opposite the smallest angle is the face's shortest edge
    int hmin = Invalid;
    double lmin = Inf;
    for (int h : Remesh.faceHalfedges(f))
    {
      const double l = (Remesh.position(Remesh.to(h)) - Remesh.position(Remesh.from(h))).squaredNorm();
      if (l < lmin)
      {
        lmin = l;
        hmin = h;
      }
    }
    BatchDecision[nw].Read = b;
    jobs[nw++] = { en, alpha, hmin, CheapOperator::None, Invalid, Invalid };
  }
  for (int k = 0; k < na; ++k)
    FaceHeap.push(Aside[k]);
  return nw;
}

// The cheap operators of a face, in order (its decision, in q): a collapse of the shortest edge, a
// flip of one of the two others (longest first), a relocation of a vertex of the short edge, then
// of the apex of the small angle. Like the queries it calls, it changes nothing but j, q and x.
bool Remesher::decideCheapOperator(AngleJob& j, Decision& q, OpScratch& x, bool track)
{
  j.Kind = CheapOperator::None;
  if (queryCollapse(j.H, j.Alpha, false, x, q, track))
  {
    j.Kind = CheapOperator::Collapse;
    return true;
  }
  if (Opt.allowFlips)
  {
    int others[2], n = 0;
    for (int h : Remesh.faceHalfedges(Remesh.face(j.H)))
      if (h != j.H)
        others[n++] = h;
    const double l0 = (Remesh.position(Remesh.to(others[0])) - Remesh.position(Remesh.from(others[0]))).squaredNorm();
    const double l1 = (Remesh.position(Remesh.to(others[1])) - Remesh.position(Remesh.from(others[1]))).squaredNorm();
    if (l1 > l0)
      std::swap(others[0], others[1]);
    for (int h : others)
      if (queryFlip(Mesh::edge(h), 1e-3, x, q, track))
      {
        j.Kind = CheapOperator::Flip;
        j.FlipH = h;
        return true;
      }
  }
  for (int v : { Remesh.from(j.H), Remesh.to(j.H), Remesh.to(Remesh.next(j.H)) })
    if (queryRelocation(v, 0.1, x, q, track))
    {
      j.Kind = CheapOperator::Relocation;
      j.V = v;
      return true;
    }
  return false;
}

// A boundary corner whose faces together span less than theta (a sharp corner of the input's
// boundary, which the bound keeps in place): no face there can reach theta, and splits would only
// add faces with smaller angles at it (seen on single input triangles with a needle corner, split
// up to the vertex cap). Collapses and relocations may still move it.
bool Remesher::isSharpBoundaryCorner(int apex)
{
  if (!Remesh.isBoundaryVertex(apex) || Remesh.nextCopy(apex) != apex) // (not a seam: only one side here)
    return false;
  Remesh.vertexFaces(apex, TmpFaces);
  double total = 0;
  for (int g : TmpFaces)
  {
    const auto gv = Remesh.faceVertices(g);
    const int k = gv[0] == apex ? 0 : gv[1] == apex ? 1 : 2;
    total += angleAt(Remesh.position(gv[k]), Remesh.position(gv[(k + 1) % 3]), Remesh.position(gv[(k + 2) % 3]));
  }
  return total < Theta;
}

// The treatment of a kept job: its decided operator, or else the split of its longest side; then
// the faces around what changed go back to the queue. `wrote` grows by what it changes.
void Remesher::treatFace(AngleJob& j, Decision& q, Box& wrote)
{
  const int f = j.En.Id;
  const auto fv = Remesh.faceVertices(f);
  bool done = true, splitDone = false;
  int touched[3] = { Invalid, Invalid, Invalid };
  switch (j.Kind)
  {
    case CheapOperator::Collapse:
      touched[0] = actCollapse(q, &wrote);
      ++Statistics.collapses;
      break;
    case CheapOperator::Flip:
      touched[0] = Remesh.from(j.FlipH);
      touched[1] = Remesh.to(j.FlipH);
      actFlip(q, &wrote);
      break;
    case CheapOperator::Relocation:
      actRelocation(q, &wrote);
      ++Statistics.relocations;
      touched[0] = j.V;
      break;
    case CheapOperator::None:
    {
      if (isSharpBoundaryCorner(Remesh.to(Remesh.next(j.H))))
      {
        ++Statistics.failedFaces;
        return;
      }
      const int vcap = Remesh.vertexCapacity();
      Recording = &wrote; // (what the split and its flips and relocation change)
      done = splitLongestSide(f, j.Alpha);
      Recording = nullptr;
      if (done)
      {
        splitDone = true;
        // the new vertex (if any) is the last one; flips may have happened around it
        if (Remesh.vertexCapacity() > vcap)
          touched[0] = Remesh.vertexCapacity() - 1;
        else
        {
          touched[0] = fv[0];
          touched[1] = fv[1];
          touched[2] = fv[2];
        }
      }
      break;
    }
  }
  if (Trace > 1)
    std::fprintf(stderr, "it %lld f %d alpha %.3f -> %s c%lld f%lld r%lld s%lld V%d\n", Statistics.iterations, f,
      j.Alpha, done ? "ok" : "fail", Statistics.collapses, Statistics.flips, Statistics.relocations, Statistics.splits, Remesh.numVertices());
  if (!done)
  {
    ++Statistics.failedFaces;
    return;
  }
  // splits are bounded on their own (vertex cap, generations) and a long sliver needs many
  if (!splitDone)
    ++Treated[f]; // (sized for f when it was taken)
  requeueAround(touched, f);
}

// Re-queues the faces around every touched vertex and its neighbours, and f itself.
void Remesher::requeueAround(const int touched[3], int f)
{
  std::vector<int> faces, ring;
  for (int k = 0; k < 3; ++k)
  {
    const int v = touched[k];
    if (v == Invalid || Remesh.isDeletedVertex(v))
      continue;
    Remesh.outgoing(v, TmpOut);
    ring.clear();
    for (int h : TmpOut)
      ring.push_back(Remesh.to(h));
    ring.push_back(v);
    for (int u : ring)
    {
      Remesh.vertexFaces(u, faces);
      for (int g : faces)
        pushFace(g);
    }
  }
  pushFace(f);
}
} // namespace detail
} // namespace ebr
