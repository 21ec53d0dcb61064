// SPDX-License-Identifier: BSD-3-Clause
//
// The certificate store: its one commit path for operators and for splits, and its validator.
#include "ebrCertificateStore.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ebr
{
namespace detail
{
void CertificateStore::start(const Mesh& remesh, int inputFaces)
{
  const int nt = inputFaces;
  FaceBound.assign(remesh.faceCapacity(), 0.0);
  WitnessOf.assign(remesh.faceCapacity(), {});
  InputWitnesses.assign(nt, {});
  InputBound.assign(nt, 0.0);
  for (int f = 0; f < nt; ++f)
  {
    InputWitnesses[f].push_back(f);
    WitnessOf[f].push_back(f);
  }
  VertexDistance.assign(remesh.vertexCapacity(), InputDistance());
  std::vector<int> faces;
  for (int v = 0; v < remesh.vertexCapacity(); ++v)
  {
    remesh.vertexFaces(v, faces);
    VertexDistance[v].D = 0;
    VertexDistance[v].F = faces.empty() ? Invalid : faces[0];
  }
}

bool CertificateStore::isWitness(int t, int f) const
{
  const auto& w = InputWitnesses[t];
  return std::find(w.begin(), w.end(), f) != w.end();
}

void CertificateStore::fit(const Mesh& remesh)
{
  const int nf = remesh.faceCapacity();
  if (static_cast<int>(FaceBound.size()) < nf)
  {
    FaceBound.resize(nf, 0.0);
    WitnessOf.resize(nf);
  }
  if (static_cast<int>(VertexDistance.size()) < remesh.vertexCapacity())
    VertexDistance.resize(remesh.vertexCapacity());
}

void CertificateStore::commit(const Mesh& remesh, const Proposal& p, const Certificate& c)
{
  fit(remesh);
  auto resolve = [&](int ref) { return isNewTriangleRef(ref) ? p.Tris[newTriangleIndex(ref)].Id : ref; };
  for (int f : p.OldFaces)
    WitnessOf[f].clear();
  for (size_t k = 0; k < p.Tris.size(); ++k)
    FaceBound[p.Tris[k].Id] = c.TriBound[k];
  if (p.Moved != Invalid)
    VertexDistance[p.Moved] = c.MovedInfo;
  for (size_t i = 0; i < c.Affected.size(); ++i)
  {
    const int t = c.Affected[i];
    auto& w = InputWitnesses[t];
    w.clear();
    for (int r : c.Witnesses[i])
      w.push_back(resolve(r));
    std::sort(w.begin(), w.end());
    w.erase(std::unique(w.begin(), w.end()), w.end());
    InputBound[t] = c.AffectedBound[i];
    for (int f : w)
      if (WitnessOf[f].empty() || WitnessOf[f].back() != t)
        WitnessOf[f].push_back(t);
  }
}

void CertificateStore::commitSplit(const Mesh& remesh, const Split& s)
{
  fit(remesh);
  VertexDistance[s.NewVertex] = s.NewVertexDistance;
  for (int k = 0; k < 2; ++k)
  {
    const int parent = s.Parents[k], half = s.Halves[k];
    if (parent == Invalid)
      continue;
    FaceBound[half] = FaceBound[parent];
    std::vector<int> users;
    for (int t : WitnessOf[parent])
    {
      auto& w = InputWitnesses[t];
      if (std::find(w.begin(), w.end(), parent) == w.end() || std::find(w.begin(), w.end(), half) != w.end())
        continue; // (a stale back-reference, or one repeated)
      w.push_back(half);
      std::sort(w.begin(), w.end());
      users.push_back(t);
    }
    for (int t : users)
      WitnessOf[half].push_back(t);
  }
}

CertificateStore::Snapshot CertificateStore::snapshot() const
{
  Snapshot s;
  s.FaceBound = FaceBound;
  s.InputBound = InputBound;
  s.VertexDistance = VertexDistance;
  // (flat: one copy of the data instead of an allocation per input face, which was most of the
  // snapshot's time; rebuilt only to restore)
  size_t total = 0;
  for (const auto& w : InputWitnesses)
    total += w.size();
  s.WitnessStart.reserve(InputWitnesses.size() + 1);
  s.Witnesses.reserve(total);
  for (const auto& w : InputWitnesses)
  {
    s.WitnessStart.push_back(s.Witnesses.size());
    s.Witnesses.insert(s.Witnesses.end(), w.begin(), w.end());
  }
  s.WitnessStart.push_back(s.Witnesses.size());
  return s;
}

void CertificateStore::restore(Snapshot&& s)
{
  FaceBound = std::move(s.FaceBound);
  InputBound = std::move(s.InputBound);
  VertexDistance = std::move(s.VertexDistance);
  InputWitnesses.assign(s.WitnessStart.size() - 1, {});
  for (size_t t = 0; t + 1 < s.WitnessStart.size(); ++t)
    InputWitnesses[t].assign(s.Witnesses.begin() + s.WitnessStart[t], s.Witnesses.begin() + s.WitnessStart[t + 1]);
  WitnessOf.assign(FaceBound.size(), {});
  for (size_t t = 0; t < InputWitnesses.size(); ++t)
    for (int f : InputWitnesses[t])
      WitnessOf[f].push_back(static_cast<int>(t));
}

std::string CertificateStore::validate(const Mesh& remesh, double bound) const
{
  std::ostringstream err;
  int problems = 0;
  auto fail = [&]() -> std::ostringstream& {
    ++problems;
    return err;
  };
  auto inRange = [&](double b) { return std::isfinite(b) && b >= 0 && b <= bound; };
  const int nf = remesh.faceCapacity(), nv = remesh.vertexCapacity(), nt = inputFaces();
  if (static_cast<int>(FaceBound.size()) < nf || static_cast<int>(WitnessOf.size()) < nf ||
    static_cast<int>(VertexDistance.size()) < nv || static_cast<int>(InputWitnesses.size()) != nt)
    return "the store's arrays do not cover the mesh";
  for (int f = 0; f < nf && problems < 8; ++f)
    if (!remesh.isDeletedFace(f) && !inRange(FaceBound[f]))
      fail() << "face " << f << " has bound " << FaceBound[f] << "; ";
  for (int v = 0; v < nv && problems < 8; ++v)
    // (a vertex's distance is a hint for the descents, not a bound: a split's midpoint is measured,
    // not certified, and may lie a rounding past the bound)
    if (!remesh.isDeletedVertex(v) && !remesh.isIsolated(v) &&
      (!std::isfinite(VertexDistance[v].D) || VertexDistance[v].D < 0 || VertexDistance[v].F < 0 ||
        VertexDistance[v].F >= nt))
      fail() << "vertex " << v << " has distance " << VertexDistance[v].D << " to input face "
             << VertexDistance[v].F << "; ";
  for (int t = 0; t < nt && problems < 8; ++t)
  {
    const auto& w = InputWitnesses[t];
    if (!inRange(InputBound[t]))
      fail() << "input face " << t << " has bound " << InputBound[t] << "; ";
    if (w.empty())
      fail() << "input face " << t << " has no witness; ";
    if (!std::is_sorted(w.begin(), w.end()) || std::adjacent_find(w.begin(), w.end()) != w.end())
      fail() << "input face " << t << "'s witnesses are not sorted and unique; ";
    for (int f : w)
    {
      if (f < 0 || f >= nf || remesh.isDeletedFace(f))
      {
        fail() << "input face " << t << " names face " << f << ", which is not in the remesh; ";
        continue;
      }
      const auto& back = WitnessOf[f];
      if (std::find(back.begin(), back.end(), t) == back.end())
        fail() << "face " << f << " is a witness of input face " << t << " without a back-reference; ";
    }
  }
  return err.str();
}
} // namespace detail
} // namespace ebr
