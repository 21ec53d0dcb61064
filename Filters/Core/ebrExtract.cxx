// SPDX-License-Identifier: BSD-3-Clause
//
// Phase 5: the output.
#include "ebrDriver.h"


namespace ebr
{
namespace detail
{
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
} // namespace detail
} // namespace ebr
