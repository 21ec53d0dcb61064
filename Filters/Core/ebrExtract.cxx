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
  std::vector<int> map(Remesh.vertexCapacity(), Invalid);
  std::vector<int> origMap(InputPoints.size(), Invalid);
  Res.points.clear();
  for (int v = 0; v < Remesh.vertexCapacity(); ++v)
  {
    if (Remesh.isDeletedVertex(v) || Remesh.isIsolated(v))
      continue;
    int o = Remesh.originalVertex(v);
    if (Remesh.isLocked(v) && o >= 0)
    {
      if (origMap[o] == Invalid)
      {
        origMap[o] = static_cast<int>(Res.points.size());
        Res.points.push_back(Remesh.position(v));
      }
      map[v] = origMap[o];
    }
    else
    {
      map[v] = static_cast<int>(Res.points.size());
      Res.points.push_back(Remesh.position(v));
    }
  }
  const double tol = 0.05 * Delta;
  double r2i = 0, omin = 180;
  Res.triangles.clear();
  Res.faceMinAngle.clear();
  Res.faceError.clear();
  // remesh -> input: each face's certificate refined to tol, as tasks (each writes its own entry)
  std::vector<int> live;
  for (int f = 0; f < Remesh.faceCapacity(); ++f)
    if (!Remesh.isDeletedFace(f))
      live.push_back(f);
  std::vector<double> refined(live.size());
  {
    constexpr int FacesPerTask = 32;
    const int n = static_cast<int>(live.size()), nt = (n + FacesPerTask - 1) / FacesPerTask;
    Lanes->run(nt, [&](int j, int lane) {
      for (int k = j * FacesPerTask; k < std::min(n, (j + 1) * FacesPerTask); ++k)
      {
        const int f = live[k];
        auto fv = Remesh.faceVertices(f);
        // after an abort the certificates are reported as they stand (valid, less tight):
        // refining them would cost as much as a phase on a large mesh
        double e = Certs.faceBound(f);
        if (!Aborted)
          e = std::min(e, boundRemeshTriangle(Remesh.position(fv[0]), Remesh.position(fv[1]), Remesh.position(fv[2]),
            Certs.vertex(fv[0]), Certs.vertex(fv[1]), Certs.vertex(fv[2]), Inf, tol, lane));
        refined[k] = e;
      }
      return true;
    });
  }
  reportProgress(1.0); // (a progress event on a large mesh; an abort now skips the tightening below)
  for (size_t k = 0; k < live.size(); ++k)
  {
    const int f = live[k];
    auto fv = Remesh.faceVertices(f);
    Res.triangles.push_back({ map[fv[0]], map[fv[1]], map[fv[2]] });
    double a = faceMinAngle(f);
    Res.faceMinAngle.push_back(a);
    omin = std::min(omin, a);
    const double e = refined[k];
    Res.faceError.push_back(e);
    r2i = std::max(r2i, e);
    if (a < Theta - 1e-9)
      ++Statistics.facesBelowMinAngle;
  }
  // input -> remesh: tighten the certificates against their witnesses and their neighbours, largest
  // first. Only the maximum is reported, and a face whose certificate is already at most the
  // maximum so far cannot raise it, nor can any after it: the result is that of refining every face.
  double i2r = 0;
  std::vector<Cand> cands;
  std::vector<int> wit;
  std::vector<int> order(Aborted ? 0 : InputTris.size());
  if (Aborted) // (the certificates as they stand; no sort of a million bounds after an abort)
    for (size_t t = 0; t < InputTris.size(); ++t)
      i2r = std::max(i2r, Certs.inputBound(static_cast<int>(t)));
  for (size_t t = 0; t < order.size(); ++t)
    order[t] = static_cast<int>(t);
  std::sort(order.begin(), order.end(),
    [&](int a, int b) { return Certs.inputBound(a) > Certs.inputBound(b) || (Certs.inputBound(a) == Certs.inputBound(b) && a < b); });
  for (int t : order)
  {
    if (Aborted)
    {
      i2r = std::max(i2r, Certs.inputBound(t));
      continue;
    }
    if (Certs.inputBound(t) <= i2r)
      break;
    cands.clear();
    OpScratch& x = DecideScratch[0];
    x.fit(Remesh.faceCapacity(), Remesh.vertexCapacity(), static_cast<int>(InputTris.size()));
    ++x.FaceStampNow;
    for (int w : Certs.witnesses(t))
      for (int v : Remesh.faceVertices(w))
        addFacesAround(v, x.FaceStampNow, cands, x);
    double b = boundInputTriangle(t, cands, Inf, tol, wit, 0);
    i2r = std::max(i2r, std::min(b, Certs.inputBound(t)));
  }
  Res.featureEdges.clear();
  for (const auto& ab : Remesh.featureEdges())
  {
    const int a = map[ab[0]], b = map[ab[1]];
    Res.featureEdges.push_back({ std::min(a, b), std::max(a, b) });
  }
  std::sort(Res.featureEdges.begin(), Res.featureEdges.end());
  Statistics.outputVertices = static_cast<int>(Res.points.size());
  Statistics.outputFaces = static_cast<int>(Res.triangles.size());
  Statistics.outputMinAngle = Res.triangles.empty() ? 0 : omin;
  Statistics.maxErrorRemeshToInput = r2i;
  Statistics.maxErrorInputToRemesh = i2r;
  Statistics.maxError = std::max(r2i, i2r);
  Statistics.reachedMinAngle = Statistics.facesBelowMinAngle == 0;
}
} // namespace detail
} // namespace ebr
