// SPDX-License-Identifier: BSD-3-Clause
#include "ebrMesh.h"
#include "ebrGeometry.h" // closestOnSegment

#include <algorithm>
#include <limits>
#include <numeric>
#include <sstream>

namespace ebr
{

// ------------------------------------------------------------------------------------------------
int Mesh::newVertex(const Vec3& p, int orig)
{
  VPos.push_back(p);
  VOut.push_back(Invalid);
  VOrig.push_back(orig);
  VCopy.push_back(static_cast<int>(VPos.size()) - 1);
  VDeleted.push_back(0);
  VLocked.push_back(0);
  ++NumV;
  return static_cast<int>(VPos.size()) - 1;
}

int Mesh::newEdge(int a, int b)
{
  int h = static_cast<int>(HTo.size());
  HTo.push_back(b);
  HTo.push_back(a);
  for (int i = 0; i < 2; ++i)
  {
    HNext.push_back(Invalid);
    HPrev.push_back(Invalid);
    HFace.push_back(Invalid);
  }
  EDeleted.push_back(0);
  ++NumE;
  return h;
}

int Mesh::newFace()
{
  FHalfedge.push_back(Invalid);
  FVersion.push_back(0);
  FDeleted.push_back(0);
  ++NumF;
  return static_cast<int>(FHalfedge.size()) - 1;
}

// ------------------------------------------------------------------------------------------------
int Mesh::valence(int v) const
{
  int h = VOut[v];
  if (h == Invalid)
    return 0;
  int n = 0, s = h;
  do
  {
    ++n;
    h = rotate(h);
  } while (h != s);
  return n;
}

void Mesh::outgoing(int v, std::vector<int>& out) const
{
  out.clear();
  int h = VOut[v];
  if (h == Invalid)
    return;
  int s = h;
  do
  {
    out.push_back(h);
    h = rotate(h);
  } while (h != s);
}

void Mesh::vertexFaces(int v, std::vector<int>& out) const
{
  out.clear();
  int h = VOut[v];
  if (h == Invalid)
    return;
  int s = h;
  do
  {
    if (HFace[h] != Invalid)
      out.push_back(HFace[h]);
    h = rotate(h);
  } while (h != s);
}

int Mesh::findHalfedge(int a, int b) const
{
  int h = VOut[a];
  if (h == Invalid)
    return Invalid;
  int s = h;
  do
  {
    if (HTo[h] == b)
      return h;
    h = rotate(h);
  } while (h != s);
  return Invalid;
}

int Mesh::boundaryLoopLength(int h, int limit) const
{
  int n = 0, s = h;
  do
  {
    ++n;
    h = HNext[h];
  } while (h != s && n <= limit);
  return n;
}

void Mesh::adjustOutgoing(int v)
{
  int h = VOut[v];
  if (h == Invalid)
    return;
  int s = h;
  do
  {
    if (HFace[h] == Invalid)
    {
      VOut[v] = h;
      return;
    }
    h = rotate(h);
  } while (h != s);
}

// ------------------------------------------------------------------------------------------------
bool Mesh::isCollapseOk(int h) const
{
  if (EDeleted[h >> 1])
    return false;
  const int o = h ^ 1;
  const int v0 = HTo[o], v1 = HTo[h];
  if (VLocked[v0])
  {
    // a chain vertex may go along one of its feature edges, joining the two
    int far;
    std::vector<Vec3> line;
    if (!featureChainAfterCollapse(h, far, line))
      return false;
  }
  int vl = Invalid, vr = Invalid;
  if (HFace[h] != Invalid)
  {
    int h1 = HNext[h], h2 = HNext[h1];
    vl = HTo[h1];
    if (HFace[h1 ^ 1] == Invalid && HFace[h2 ^ 1] == Invalid)
      return false;
  }
  if (HFace[o] != Invalid)
  {
    int o1 = HNext[o], o2 = HNext[o1];
    vr = HTo[o1];
    if (HFace[o1 ^ 1] == Invalid && HFace[o2 ^ 1] == Invalid)
      return false;
  }
  if (vl == vr || (vl != Invalid && vr != Invalid && sameSurfaceVertex(vl, vr)))
    return false;
  const bool b0 = isBoundaryVertex(v0), b1 = isBoundaryVertex(v1);
  const bool be = isBoundaryEdge(h >> 1);
  if (b0 && b1 && !be)
    return false;
  // An interior survivor becomes a boundary vertex. Where it has copies (a non-manifold point, or
  // a seam), the glued surface's boundary would then reach a point other sheets share: on a fin
  // standing on a fan, a face under the fin vanished and two boundary loops became one (fuzzer).
  if (b0 && !b1 && VCopy[v1] != v1)
    return false;
  if (be)
  {
    int bh = HFace[h] == Invalid ? h : o;
    if (boundaryLoopLength(bh, 4) <= 3)
      return false;
  }
  // an interior vertex of valence 3 beside the edge would drop to valence 2
  if (vl != Invalid && !isBoundaryVertex(vl) && valence(vl) <= 3)
    return false;
  if (vr != Invalid && !isBoundaryVertex(vr) && valence(vr) <= 3)
    return false;
  // link condition: the common neighbours of v0 and v1 are exactly vl and vr. On the glued surface
  // (seam copies identified) v1's neighbours are those of all its copies, and v0 must not already be
  // joined to another copy of v1 (the collapse would make a face with v1 twice).
  int a = VOut[v0], sa = a;
  do
  {
    int w = HTo[a];
    if (w != v1 && sameSurfaceVertex(w, v1))
      return false;
    if (w != v1 && w != vl && w != vr && surfaceNeighbours(v1, w))
      return false;
    a = rotate(a);
  } while (a != sa);
  // glued, no face may repeat another's corners (two sheets of a cut would then hold one triangle)
  if (VCopy[v1] != v1)
  {
    a = VOut[v0];
    do
    {
      const int x = HTo[a], y = HTo[HNext[a]];
      if (HFace[a] != Invalid && x != v1 && y != v1 && gluedFaceExists(v1, x, y))
        return false;
      a = rotate(a);
    } while (a != sa);
  }
  return true;
}

void Mesh::collapse(int h)
{
  const int o = h ^ 1;
  const int v0 = HTo[o], v1 = HTo[h];
  {
    int far;
    std::vector<Vec3> line;
    if (featureChainAfterCollapse(h, far, line))
    {
      Features.erase(vertexPairKey(v0, v1));
      Features.erase(vertexPairKey(v0, far));
      setFeatureLine(v1, far, std::move(line));
    }
  }
  const int hn = HNext[h], hp = HPrev[h], on = HNext[o], op = HPrev[o];
  const int fh = HFace[h], fo = HFace[o];

  // halfedges into v0 now end at v1
  {
    int g = VOut[v0], s = g;
    do
    {
      HTo[g ^ 1] = v1;
      g = rotate(g);
    } while (g != s);
  }
  // take the edge out of both loops
  link(hp, hn);
  link(op, on);
  if (fh != Invalid)
    FHalfedge[fh] = hn;
  if (fo != Invalid)
    FHalfedge[fo] = on;
  if (VOut[v1] == o)
    VOut[v1] = hn;
  adjustOutgoing(v1);
  VOut[v0] = Invalid;
  VDeleted[v0] = 1;
  --NumV;
  EDeleted[h >> 1] = 1;
  --NumE;
  // the faces of the edge are now two-sided loops
  if (fh != Invalid && HNext[HNext[hn]] == hn)
    removeLoop(hn);
  if (fo != Invalid && HNext[HNext[on]] == on)
    removeLoop(on);
  // every face around v1 changed
  int g = VOut[v1], s = g;
  do
  {
    if (HFace[g] != Invalid)
      ++FVersion[HFace[g]];
    g = rotate(g);
  } while (g != s);
}

void Mesh::removeLoop(int h0)
{
  const int h1 = HNext[h0];
  const int o0 = h0 ^ 1, o1 = h1 ^ 1;
  const int va = HTo[h0], vb = HTo[h1];
  const int fh = HFace[h0], fo = HFace[o0];
  // h1 replaces o0 in the loop on the other side
  link(h1, HNext[o0]);
  link(HPrev[o0], h1);
  HFace[h1] = fo;
  VOut[va] = h1;
  adjustOutgoing(va);
  VOut[vb] = o1;
  adjustOutgoing(vb);
  if (fo != Invalid && FHalfedge[fo] == o0)
    FHalfedge[fo] = h1;
  FDeleted[fh] = 1;
  --NumF;
  EDeleted[h0 >> 1] = 1;
  --NumE;
}

// ------------------------------------------------------------------------------------------------
bool Mesh::isFlipOk(int e) const
{
  if (EDeleted[e] || isBoundaryEdge(e) || isGluedEdge(e) || isFeatureEdge(e))
    return false;
  const int h = 2 * e, o = h ^ 1;
  const int va = HTo[o], vb = HTo[h];
  const int vc = HTo[HNext[h]], vd = HTo[HNext[o]];
  if (sameSurfaceVertex(vc, vd) || surfaceNeighbours(vc, vd))
    return false;
  if (gluedFaceExists(vc, vd, va) || gluedFaceExists(vd, vc, vb))
    return false; // (glued, a face would repeat another's corners)
  auto minValence = [&](int v) { return isBoundaryVertex(v) ? 2 : 3; };
  if (valence(va) <= minValence(va) || valence(vb) <= minValence(vb))
    return false;
  return true;
}

bool Mesh::gluedFaceExists(int a, int b, int c) const
{
  if (VCopy[a] == a || VCopy[b] == b || VCopy[c] == c)
    return false; // (a corner without copies is in one sheet only: a second face of it would repeat edges)
  int ca = a;
  do
  {
    if (VOut[ca] != Invalid)
    {
      int h = VOut[ca], s = h;
      do
      {
        if (HFace[h] != Invalid)
        {
          const int x = HTo[h], y = HTo[HNext[h]];
          if ((sameSurfaceVertex(x, b) && sameSurfaceVertex(y, c)) || (sameSurfaceVertex(x, c) && sameSurfaceVertex(y, b)))
            return true;
        }
        h = rotate(h);
      } while (h != s);
    }
    ca = VCopy[ca];
  } while (ca != a);
  return false;
}

bool Mesh::isGluedEdge(int e) const
{
  const int a = HTo[2 * e + 1], b = HTo[2 * e];
  if (!VLocked[a] || !VLocked[b] || (VCopy[a] == a && VCopy[b] == b))
    return false;
  int ca = a;
  do
  {
    if (VOut[ca] != Invalid)
    {
      int h = VOut[ca], s = h;
      do
      {
        if (h >> 1 != e && sameSurfaceVertex(HTo[h], b))
          return true;
        h = rotate(h);
      } while (h != s);
    }
    ca = VCopy[ca];
  } while (ca != a);
  return false;
}

bool Mesh::surfaceNeighbours(int a, int b) const
{
  int ca = a;
  do
  {
    if (VOut[ca] != Invalid)
    {
      int h = VOut[ca], s = h;
      do
      {
        if (sameSurfaceVertex(HTo[h], b))
          return true;
        h = rotate(h);
      } while (h != s);
    }
    ca = VCopy[ca];
  } while (ca != a);
  return false;
}

void Mesh::flip(int e)
{
  const int a0 = 2 * e, b0 = a0 ^ 1;
  const int a1 = HNext[a0], a2 = HNext[a1];
  const int b1 = HNext[b0], b2 = HNext[b1];
  const int va0 = HTo[a0], va1 = HTo[a1];
  const int vb0 = HTo[b0], vb1 = HTo[b1];
  const int fa = HFace[a0], fb = HFace[b0];
  HTo[a0] = va1;
  HTo[b0] = vb1;
  link(a0, a2);
  link(a2, b1);
  link(b1, a0);
  link(b0, b2);
  link(b2, a1);
  link(a1, b0);
  HFace[a1] = fb;
  HFace[b1] = fa;
  FHalfedge[fa] = a0;
  FHalfedge[fb] = b0;
  if (VOut[va0] == b0)
    VOut[va0] = a1;
  if (VOut[vb0] == a0)
    VOut[vb0] = b1;
  ++FVersion[fa];
  ++FVersion[fb];
}

void Mesh::markFeatureEdge(int e)
{
  const int a = HTo[2 * e], b = HTo[2 * e + 1];
  setFeatureLine(a, b, { VPos[a], VPos[b] });
  setLocked(a, true);
  setLocked(b, true);
}

void Mesh::setFeatureLine(int a, int b, std::vector<Vec3> line)
{
  if (a > b)
    std::reverse(line.begin(), line.end());
  Features[vertexPairKey(a, b)] = std::move(line);
}

std::vector<Vec3> Mesh::featureLine(int a, int b) const
{
  auto it = Features.find(vertexPairKey(a, b));
  if (it == Features.end())
    return {};
  std::vector<Vec3> line = it->second;
  if (a > b)
    std::reverse(line.begin(), line.end());
  return line;
}

void Mesh::setChainVertex(int v)
{
  if (static_cast<int>(VChain.size()) <= v)
    VChain.resize(static_cast<size_t>(v) + 1, 0);
  VChain[v] = 1;
}

std::vector<std::array<int, 2>> Mesh::featureEdges() const
{
  std::vector<std::array<int, 2>> out;
  out.reserve(Features.size());
  for (const auto& kv : Features)
    out.push_back({ static_cast<int>(kv.first >> 32), static_cast<int>(kv.first & 0xffffffffu) });
  std::sort(out.begin(), out.end());
  return out;
}

bool Mesh::featureChainAfterCollapse(int h, int& far, std::vector<Vec3>& line) const
{
  const int v0 = from(h), v1 = to(h);
  if (!isChainVertex(v0) || !isFeaturePair(v0, v1))
    return false;
  far = Invalid;
  int g = VOut[v0], s = g;
  do
  {
    const int w = HTo[g];
    if (w != v1 && isFeaturePair(v0, w))
    {
      far = w;
      break;
    }
    g = rotate(g);
  } while (g != s);
  if (far == Invalid || isFeaturePair(v1, far))
    return false;
  line = featureLine(v1, v0);
  const std::vector<Vec3> rest = featureLine(v0, far);
  line.insert(line.end(), rest.begin() + 1, rest.end()); // (v0's anchor once)
  return true;
}

void Mesh::featureSplitLines(int e, const Vec3& mid, std::vector<Vec3>& toMid, std::vector<Vec3>& fromMid) const
{
  const int a = HTo[2 * e + 1], b = HTo[2 * e];
  const std::vector<Vec3> line = featureLine(a, b);
  toMid.clear();
  fromMid.clear();
  if (line.empty())
    return;
  // m's anchor: the point of the line closest to mid (the first of equals), on its piece `best`
  size_t best = 0;
  Vec3 anchor = line.front();
  double d2 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < line.size(); ++i)
  {
    const Vec3 q = closestOnSegment(mid, line[i], line[i + 1]);
    const double qd = (q - mid).squaredNorm();
    if (qd < d2)
    {
      d2 = qd;
      best = i;
      anchor = q;
    }
  }
  toMid.assign(line.begin(), line.begin() + static_cast<long>(best) + 1);
  if (!(toMid.back() == anchor))
    toMid.push_back(anchor);
  fromMid.push_back(anchor);
  fromMid.insert(fromMid.end(), line.begin() + static_cast<long>(best) + 1, line.end());
  if (fromMid.size() > 1 && fromMid[0] == fromMid[1])
    fromMid.erase(fromMid.begin());
}

int Mesh::split(int e, const Vec3& p)
{
  LastNewFaces.clear();
  const int h0 = 2 * e, o0 = h0 ^ 1;
  const int vb = HTo[h0];
  const int va = HTo[o0];
  const bool feature = isFeatureEdge(e);
  std::vector<Vec3> toMid, fromMid;
  if (feature)
  {
    featureSplitLines(e, p, toMid, fromMid);
    Features.erase(vertexPairKey(va, vb));
  }
  const int fh = HFace[h0], fo = HFace[o0];
  const int hn = HNext[h0], hp = HPrev[h0], on = HNext[o0], op = HPrev[o0];
  const int v = newVertex(p, Invalid);
  const int t1 = newEdge(v, vb), o1 = t1 ^ 1; // t1: v -> vb
  HTo[h0] = v;                               // h0: va -> v, o0: v -> va
  if (fh != Invalid)
  {
    const int vc = HTo[hn];
    const int ea = newEdge(v, vc), eb = ea ^ 1;
    const int f2 = newFace();
    link(h0, ea);
    link(ea, hp);
    link(hp, h0);
    HFace[ea] = fh;
    FHalfedge[fh] = h0;
    link(t1, hn);
    link(hn, eb);
    link(eb, t1);
    HFace[t1] = HFace[hn] = HFace[eb] = f2;
    FHalfedge[f2] = t1;
    LastNewFaces.push_back(f2);
    ++FVersion[fh];
  }
  else
  {
    link(h0, t1);
    link(t1, hn);
  }
  if (fo != Invalid)
  {
    const int vd = HTo[on];
    const int ec = newEdge(v, vd), ed = ec ^ 1;
    const int f3 = newFace();
    link(o0, on);
    link(on, ed);
    link(ed, o0);
    HFace[ed] = fo;
    FHalfedge[fo] = o0;
    link(o1, ec);
    link(ec, op);
    link(op, o1);
    HFace[o1] = HFace[ec] = HFace[op] = f3;
    FHalfedge[f3] = o1;
    LastNewFaces.push_back(f3);
    ++FVersion[fo];
  }
  else
  {
    link(op, o1);
    link(o1, o0);
  }
  VOut[v] = (fo == Invalid) ? o0 : t1;
  if (VOut[vb] == o0)
    VOut[vb] = o1;
  if (feature)
  {
    setFeatureLine(va, v, std::move(toMid));
    setFeatureLine(v, vb, std::move(fromMid));
    setLocked(v, true);
    setChainVertex(v);
  }
  return v;
}

// ------------------------------------------------------------------------------------------------
std::string Mesh::validate() const
{
  std::ostringstream err;
  const int nh = halfedgeCapacity();
  int liveV = 0, liveF = 0, liveE = 0;
  for (int h = 0; h < nh; ++h)
  {
    if (EDeleted[h >> 1])
      continue;
    if (HNext[h] == Invalid || HPrev[h] == Invalid)
      return (err << "halfedge " << h << " has no next/prev", err.str());
    if (EDeleted[HNext[h] >> 1])
      return (err << "halfedge " << h << " links to deleted halfedge " << HNext[h], err.str());
    if (HPrev[HNext[h]] != h)
      return (err << "prev(next(" << h << ")) != " << h, err.str());
    if (HTo[HPrev[h]] != from(h))
      return (err << "halfedge " << h << " does not start where its prev ends", err.str());
    if (HTo[h] == from(h))
      return (err << "halfedge " << h << " is a loop at vertex " << HTo[h], err.str());
    if (VDeleted[HTo[h]])
      return (err << "halfedge " << h << " points to deleted vertex " << HTo[h], err.str());
    if (HFace[h] != Invalid)
    {
      if (FDeleted[HFace[h]])
        return (err << "halfedge " << h << " has deleted face " << HFace[h], err.str());
      if (HNext[HNext[HNext[h]]] != h)
        return (err << "face " << HFace[h] << " is not a triangle", err.str());
      if (HFace[HNext[h]] != HFace[h])
        return (err << "face loop of halfedge " << h << " mixes faces", err.str());
    }
    else if (HFace[HNext[h]] != Invalid)
      return (err << "boundary halfedge " << h << " continues into a face", err.str());
    if (HFace[h] == Invalid && HFace[h ^ 1] == Invalid)
      return (err << "edge " << (h >> 1) << " has no face", err.str());
  }
  for (int e = 0; e < edgeCapacity(); ++e)
    liveE += EDeleted[e] ? 0 : 1;
  for (int f = 0; f < faceCapacity(); ++f)
  {
    if (FDeleted[f])
      continue;
    ++liveF;
    int h = FHalfedge[f];
    if (EDeleted[h >> 1] || HFace[h] != f)
      return (err << "face " << f << " has a bad halfedge", err.str());
    auto fv = faceVertices(f);
    if (fv[0] == fv[1] || fv[1] == fv[2] || fv[0] == fv[2])
      return (err << "face " << f << " repeats a vertex", err.str());
  }
  std::vector<int> out, mark(vertexCapacity(), -1);
  for (int v = 0; v < vertexCapacity(); ++v)
  {
    if (VDeleted[v])
      continue;
    ++liveV;
    int h = VOut[v];
    if (h == Invalid)
      continue;
    if (EDeleted[h >> 1] || from(h) != v)
      return (err << "vertex " << v << " has a bad outgoing halfedge", err.str());
    outgoing(v, out);
    if (static_cast<int>(out.size()) > nh)
      return (err << "vertex " << v << " does not close its fan", err.str());
    int boundaries = 0;
    for (int g : out)
    {
      if (from(g) != v)
        return (err << "rotation around vertex " << v << " leaves it", err.str());
      if (HFace[g] == Invalid)
        ++boundaries;
      if (mark[HTo[g]] == v)
        return (err << "two edges join vertices " << v << " and " << HTo[g], err.str());
      mark[HTo[g]] = v;
    }
    if (boundaries > 1)
      return (err << "vertex " << v << " is non-manifold (" << boundaries << " boundary gaps)", err.str());
    if (boundaries == 1 && HFace[h] != Invalid)
      return (err << "boundary vertex " << v << " does not point at its boundary halfedge", err.str());
  }
  // every live halfedge must be reachable by rotation around its origin
  std::vector<uint8_t> seen(nh, 0);
  for (int v = 0; v < vertexCapacity(); ++v)
  {
    if (VDeleted[v] || VOut[v] == Invalid)
      continue;
    outgoing(v, out);
    for (int g : out)
      seen[g] = 1;
  }
  for (int h = 0; h < nh; ++h)
    if (!EDeleted[h >> 1] && !seen[h])
      return (err << "halfedge " << h << " is not in the fan of vertex " << from(h)
                  << " (non-manifold vertex)",
        err.str());
  if (liveV != NumV || liveF != NumF || liveE != NumE)
    return (err << "element counts out of date", err.str());
  for (const auto& ab : featureEdges())
  {
    if (ab[0] >= vertexCapacity() || ab[1] >= vertexCapacity() || VDeleted[ab[0]] || VDeleted[ab[1]] ||
      findHalfedge(ab[0], ab[1]) == Invalid)
      return (err << "feature edge " << ab[0] << "-" << ab[1] << " is not an edge", err.str());
    if (!isLocked(ab[0]) || !isLocked(ab[1]))
      return (err << "feature edge " << ab[0] << "-" << ab[1] << " has an unlocked vertex", err.str());
  }
  return std::string();
}
} // namespace ebr
