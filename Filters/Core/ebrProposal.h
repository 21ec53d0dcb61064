// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebrProposal.h
 * @brief What an operator proposes and what certifies it: the faces it replaces and the triangles
 *        that replace them (Proposal), the bounds that make it safe (Certificate), and the candidate
 *        remesh triangles of an input face's bound (Candidate).
 */
#ifndef ebrProposal_h
#define ebrProposal_h

#include "ebrGeometry.h"
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace ebr
{
namespace detail
{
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

// Most bisections one triangle's certificate may use. Refinement concentrates where the bound is tight
// (along a fold or a split line), so a deep limit stays cheap; a triangle that needs more is not
// certified, which only costs a rejected operator.
constexpr int PieceBudget = 2048;
constexpr double CertificationMargin = 1e-3;

// A candidate's reference (Candidate::Ref, Certificate::Witnesses): an existing face id (>= 0), or
// the k-th triangle of the proposal (Proposal::Tris[k]), which gets its face id when it is made.
constexpr int newTriangleRef(int k)
{
  return -k - 1;
}
constexpr bool isNewTriangleRef(int ref)
{
  return ref < 0;
}
constexpr int newTriangleIndex(int ref)
{
  return -ref - 1;
}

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

/// Contacts of faces (trianglesMeet(): crossing, touching, overlapping or closer than the contact
/// tolerance) and, among them, proper crossings (trianglesCross()).
struct Contacts
{
  int Meets = 0, Crossings = 0;
};

struct InputDistance
{
  double D = 0; // distance to the input (exact, from the query)
  int F = Invalid; // closest input triangle
};

// Candidate remesh triangle for certifying an input face.
struct Cand
{
  Vec3 A, B, C;
  int Ref; // an existing face id, or a new triangle (newTriangleRef())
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

struct Certificate
{
  std::vector<double> TriBound;            // per Proposal::Tris, remesh-to-input bound
  std::vector<int> Affected;               // input faces re-certified
  std::vector<double> AffectedBound;       // their bounds
  std::vector<std::vector<int>> Witnesses; // their witnesses (candidate references: newTriangleRef())
  InputDistance MovedInfo;
};
} // namespace detail
} // namespace ebr

#endif
