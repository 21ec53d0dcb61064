// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebrCertificateStore.h
 * @brief The certificates of the current remesh M_R against the input M_I, in both directions, and
 *        the one path by which operators change them.
 *
 * What is stored:
 *  - per remesh vertex, its distance to the input and the closest input face (a hint for the
 *    descents of ebrDistanceToInput.cxx);
 *  - per remesh face f, a certified bound of max_{x in f} d(x, M_I) (remesh to input);
 *  - per input face t, a certified bound of max_{x in t} d(x, M_R) (input to remesh) and its
 *    witnesses: remesh faces such that the bound holds with M_R replaced by them alone;
 *  - per remesh face, the input faces that may name it as a witness (back-references; they may be
 *    stale or repeated, isWitness() tells).
 *
 * Invariants (validate()): every live face's bound and every input face's bound is finite, at least
 * 0 and at most the bound the run certifies; every input face has at least one witness, each a live
 * face, its list sorted without repeats and named back by that face; every vertex has a finite
 * distance and an input face. (That a face's bound was written at all, rather than left at 0 when
 * the store grew, is not something the store can see: the sampling checks of the tests can.) Hence the two-sided Hausdorff distance of
 * M_R and M_I is at most the largest stored bound. An operator keeps them by commit() with a
 * certificate that re-bounds every face it makes and every input face that named a face it
 * replaces; a split by commitSplit(), which needs no new bound (its halves are parts of the faces
 * they split).
 */
#ifndef ebrCertificateStore_h
#define ebrCertificateStore_h

#include "ebrMesh.h"
#include "ebrProposal.h"

#include <string>
#include <vector>

namespace ebr
{
namespace detail
{
class CertificateStore
{
public:
  /// The remesh is a copy of the input (face ids equal): every face is its own input face's only
  /// witness, every bound 0, every vertex on the input at a face around it.
  void start(const Mesh& remesh, int inputFaces);

  const InputDistance& vertex(int v) const { return VertexDistance[v]; }
  double faceBound(int f) const { return FaceBound[f]; }
  double inputBound(int t) const { return InputBound[t]; }
  const std::vector<int>& witnesses(int t) const { return InputWitnesses[t]; }
  /// The input faces that may name f as a witness (stale and repeated entries included).
  const std::vector<int>& witnessOf(int f) const { return WitnessOf[f]; }
  bool isWitness(int t, int f) const;
  int inputFaces() const { return static_cast<int>(InputBound.size()); }

  /// After an operator made the proposal p in `remesh` (a collapse, flip or relocation): the new
  /// triangles take their bounds, the moved vertex its distance, the affected input faces their
  /// bounds and witnesses (a candidate reference resolved to the face id it names now), and the
  /// witnesses their back-references.
  void commit(const Mesh& remesh, const Proposal& p, const Certificate& c);

  /// A midpoint split of the edge between faces Parents[0] and Parents[1] (Invalid where the edge
  /// is on the boundary): Halves[k] is the new half of Parents[k], NewVertex the midpoint.
  struct Split
  {
    int Parents[2] = { Invalid, Invalid };
    int Halves[2] = { Invalid, Invalid };
    int NewVertex = Invalid;
    InputDistance NewVertexDistance;
  };
  /// After the split s was made in `remesh`: each half inherits its parent's bound, and each input
  /// face that names a parent names its half too (the two halves together are the parent).
  void commitSplit(const Mesh& remesh, const Split& s);

  /// The whole state a run may return to (run(): the angle pass's start); the witness lists flat.
  struct Snapshot
  {
    std::vector<InputDistance> VertexDistance;
    std::vector<double> FaceBound, InputBound;
    std::vector<size_t> WitnessStart;
    std::vector<int> Witnesses;
  };
  Snapshot snapshot() const;
  /// Back to s (with the mesh it was taken with); the back-references are rebuilt from it.
  void restore(Snapshot&& s);

  /// Checks the invariants above against the mesh with `bound` the largest bound allowed; empty
  /// when they hold, else what is wrong (the first few violations).
  std::string validate(const Mesh& remesh, double bound) const;

private:
  void fit(const Mesh& remesh);
  std::vector<InputDistance> VertexDistance;
  std::vector<double> FaceBound;
  std::vector<std::vector<int>> InputWitnesses;
  std::vector<double> InputBound;
  std::vector<std::vector<int>> WitnessOf;
};
} // namespace detail
} // namespace ebr

#endif
