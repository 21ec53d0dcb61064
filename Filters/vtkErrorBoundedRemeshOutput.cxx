// SPDX-License-Identifier: BSD-3-Clause
//
// The output side of vtkErrorBoundedRemesh (steps 5 to 7 of its RequestData): the remeshed
// geometry and its angles, the input's arrays carried over, the quality arrays, the run summary.
#include "vtkErrorBoundedRemeshSteps.h"

#include "vtkErrorBoundedRemesh.h"

namespace ebrvtk
{
void addFieldValue(vtkFieldData* fd, const char* name, double v)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, v);
  fd->AddArray(a);
}

// The surface handed to the core: the input's points (by input point id; in local coordinates from
// step 3 on, those no triangle uses at the origin), which of them the triangles use, the triangles
// in the core's point ids (after welding), and for each the input cell it comes from and its input
// point ids (before welding), for carrying the arrays.

void triangleWeights(
  const double p[3], const double a[3], const double b[3], const double c[3], double w[3])
{
  double e0[3], e1[3], d[3];
  for (int k = 0; k < 3; ++k)
  {
    e0[k] = b[k] - a[k];
    e1[k] = c[k] - a[k];
    d[k] = p[k] - a[k];
  }
  auto dot = [](const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  const double d00 = dot(e0, e0), d01 = dot(e0, e1), d11 = dot(e1, e1);
  const double den = d00 * d11 - d01 * d01; // |e0 x e1|^2
  if (den > 1e-12 * d00 * d11)
  {
    const double d20 = dot(d, e0), d21 = dot(d, e1);
    w[1] = std::max(0.0, (d11 * d20 - d01 * d21) / den);
    w[2] = std::max(0.0, (d00 * d21 - d01 * d20) / den);
    w[0] = std::max(0.0, 1.0 - w[1] - w[2]);
    const double sum = w[0] + w[1] + w[2];
    for (int k = 0; k < 3; ++k)
      w[k] /= sum;
    return;
  }
  const double* q[3] = { a, b, c };
  int i = 0;
  double longest = -1;
  for (int k = 0; k < 3; ++k)
  {
    double e[3] = { q[(k + 1) % 3][0] - q[k][0], q[(k + 1) % 3][1] - q[k][1], q[(k + 1) % 3][2] - q[k][2] };
    if (dot(e, e) > longest)
    {
      longest = dot(e, e);
      i = k;
    }
  }
  const int j = (i + 1) % 3;
  double e[3] = { q[j][0] - q[i][0], q[j][1] - q[i][1], q[j][2] - q[i][2] };
  double f[3] = { p[0] - q[i][0], p[1] - q[i][1], p[2] - q[i][2] };
  const double t = longest > 0 ? std::clamp(dot(f, e) / longest, 0.0, 1.0) : 0.0;
  w[i] = 1.0 - t;
  w[j] = t;
  w[3 - i - j] = 0.0;
}

// How an array is named in the warnings: by its name, or by its index when it has none.
std::string arrayLabel(const char* kind, int index, vtkAbstractArray* a)
{
  return a->GetName() ? std::string(kind) + " array " + a->GetName()
                      : std::string("unnamed ") + kind + " array #" + std::to_string(index);
}

// How the arrays of `in` reach the output: point data interpolated, cell data copied.
enum class Carry
{
  InterpolatedPointData,
  CopiedCellData
};

// Copies into `out` the arrays of `in` that can be carried (shared, not copied), with their attribute
// roles. Arrays named in `reserved` are the filter's own (listed in `replaced`); the others that
// cannot be carried are listed, with the reason, in `skipped`: wrong length, not interpolable, ghost
// flags, an attribute role `target` (the output's attributes) does not copy or interpolate (VTK's
// flags, e.g. global ids), or the name of an array already carried (adding a second one by name
// would replace it; the first that can be carried is). Unnamed arrays are carried.
void selectArrays(vtkDataSetAttributes* in, vtkIdType tuples, Carry carry,
  const std::set<std::string>& reserved, vtkDataSetAttributes* target, vtkDataSetAttributes* out,
  std::vector<std::string>& skipped, std::vector<std::string>& replaced)
{
  const bool interpolated = carry == Carry::InterpolatedPointData;
  const char* kind = interpolated ? "point" : "cell";
  const int ctype = interpolated ? vtkDataSetAttributes::INTERPOLATE : vtkDataSetAttributes::COPYTUPLE;
  std::set<std::string> carried;
  for (int i = 0; i < in->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = in->GetAbstractArray(i);
    if (!a)
      continue;
    const std::string label = arrayLabel(kind, i, a);
    if (a->GetName() && reserved.count(a->GetName()))
    {
      replaced.push_back(label);
      continue;
    }
    std::ostringstream why;
    std::vector<int> roles;
    for (int role = 0; role < vtkDataSetAttributes::NUM_ATTRIBUTES; ++role)
      if (in->GetAbstractAttribute(role) == a)
        roles.push_back(role);
    if (a->GetName() && carried.count(a->GetName()))
      why << "an earlier array with that name is carried";
    else if (a->GetNumberOfTuples() != tuples)
      why << a->GetNumberOfTuples() << " tuples for " << tuples << " " << kind << "s";
    else if (interpolated && !vtkDataArray::SafeDownCast(a))
      why << "a " << a->GetClassName() << " cannot be interpolated";
    else if (a->GetName() && a->GetName() == std::string(vtkDataSetAttributes::GhostArrayName()))
      why << "ghost flags do not survive remeshing";
    else
      for (int role : roles)
        if (!target->GetCopyAttribute(role, ctype))
        {
          why << "VTK does not carry " << vtkDataSetAttributes::GetAttributeTypeAsString(role)
              << " attributes";
          break;
        }
    if (!why.str().empty())
    {
      skipped.push_back(label + " (" + why.str() + ")");
      continue;
    }
    const int at = out->AddArray(a);
    for (int role : roles)
      out->SetActiveAttribute(at, role);
    if (a->GetName())
      carried.insert(a->GetName());
  }
}

// Names the arrays of `from` that `to` did not allocate: a safety net behind selectArrays, which
// leaves out what VTK's flags say it does not carry (unnamed arrays cannot be looked up here).
void notAllocated(vtkDataSetAttributes* from, vtkDataSetAttributes* to, const char* kind,
  std::vector<std::string>& skipped)
{
  for (int i = 0; i < from->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = from->GetAbstractArray(i);
    if (!a || !a->GetName() || to->GetAbstractArray(a->GetName()))
      continue;
    const int role = from->IsArrayAnAttribute(i);
    skipped.push_back(std::string(kind) + " array " + a->GetName() + " (VTK does not carry " +
      (role >= 0 ? std::string(vtkDataSetAttributes::GetAttributeTypeAsString(role)) + " attributes"
                 : std::string("it")) +
      ")");
  }
}

std::string joined(const std::vector<std::string>& v)
{
  std::string s;
  for (size_t i = 0; i < v.size(); ++i)
    s += (i ? ", " : "") + v[i];
  return s;
}

// The core names its caps after its options; the user knows them as properties.

// ---- 5. output geometry ------------------------------------------------------------------------

// Step 5: the remeshed points (centre added back) and triangles, as the output's geometry.
void writeGeometry(const ebr::Result& result, const ebr::Vec3& centre, vtkPolyData* output)
{
  const vtkIdType nOutPts = static_cast<vtkIdType>(result.points.size());
  const vtkIdType nOutTris = static_cast<vtkIdType>(result.triangles.size());
  vtkNew<vtkPoints> outPts;
  outPts->SetDataTypeToDouble();
  outPts->SetNumberOfPoints(nOutPts);
  for (vtkIdType i = 0; i < nOutPts; ++i)
  {
    const ebr::Vec3 x = result.points[i] + centre;
    outPts->SetPoint(i, x.data());
  }
  vtkNew<vtkCellArray> outCells;
  outCells->AllocateExact(nOutTris, 3 * nOutTris);
  for (const auto& t : result.triangles)
  {
    const vtkIdType c[3] = { t[0], t[1], t[2] };
    outCells->InsertNextCell(3, c);
  }
  output->SetPoints(outPts);
  output->SetPolys(outCells);
}

// The second output: the crease lines of the feature-preserving mode, one line cell per crease
// edge, on the points of the surface output (shared).
void writeFeatureLines(const ebr::Result& result, vtkPolyData* surface, vtkPolyData* lines)
{
  if (!lines)
    return;
  lines->Initialize();
  lines->SetPoints(surface->GetPoints());
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(result.featureEdges.size()),
    2 * static_cast<vtkIdType>(result.featureEdges.size()));
  for (const auto& e : result.featureEdges)
  {
    const vtkIdType c[2] = { e[0], e[1] };
    cells->InsertNextCell(2, c);
  }
  lines->SetLines(cells);
}

// The smallest angle of each output triangle, in degrees, and over all of them.
OutputAngles measureAngles(vtkErrorBoundedRemesh* self, const ebr::Result& result,
  const ebr::Vec3& centre, double minimumAngle)
{
  const vtkIdType nOutTris = static_cast<vtkIdType>(result.triangles.size());
  OutputAngles angles;
  angles.Face.resize(static_cast<size_t>(nOutTris));
  double roundingDeficit = 0;
  int belowByRounding = 0;
  for (vtkIdType i = 0; i < nOutTris; ++i)
  {
    const auto& t = result.triangles[i];
    const double a = ebr::minAngle(
      result.points[t[0]] + centre, result.points[t[1]] + centre, result.points[t[2]] + centre);
    angles.Face[i] = a;
    angles.Minimum = std::min(angles.Minimum, a);
    if (a < minimumAngle - 1e-9)
    {
      ++angles.Below;
      if (result.faceMinAngle[i] >= minimumAngle - 1e-9)
      {
        ++belowByRounding;
        roundingDeficit = std::max(roundingDeficit, minimumAngle - a);
      }
    }
  }
  if (nOutTris == 0)
    angles.Minimum = 0;
  if (belowByRounding > 0)
  {
    vtkWarningWithObjectMacro(
      self, << belowByRounding << " face(s) fall below " << minimumAngle << " degrees, by at most "
            << roundingDeficit
            << ", only by rounding the output points to world coordinates (the surface "
               "lies far from the origin for its size).");
  }
  return angles;
}

// ---- 6. per-point and per-cell arrays ----------------------------------------------------------

// The names of the run summary's field data arrays (step 7); the input's field data arrays of
// these names are replaced.
const char* const SummaryNames[] = { "MinimumAngleTarget", "HausdorffDistanceBound",
  "AchievedMinimumAngle", "AchievedMaximumError", "InputMinimumAngle", "InputVertices",
  "OutputVertices", "WeldedPoints", "SimplificationCollapses", "Collapses", "Relocations", "Splits",
  "Flips", "CoarseningCollapses", "FacesBelowMinimumAngle", "ElapsedSeconds", "Threads", "NonManifoldEdges",
  "NonManifoldPoints", "FeatureEdges", "OutputFeatureEdges" };

// After an abort, point and cell data are not carried: that is a closest-point query per output
// point and cell (about 20 ms on genus2's 5k faces, seconds on a million), and the user asked
// to stop. Field data is copied (no work). This warns where the input has point or cell arrays.
void warnArraysNotCarriedAfterAbort(vtkErrorBoundedRemesh* self, vtkPolyData* input)
{
  if (input->GetPointData()->GetNumberOfArrays() > 0 ||
    input->GetCellData()->GetNumberOfArrays() > 0)
  {
    vtkWarningWithObjectMacro(
      self, << "Aborted: the input's point and cell arrays are not carried to the output.");
  }
}

// Point data: interpolated at each output point's closest point on the input triangle, in the
// triangle's input point ids; none after an abort.
void carryPointData(vtkPolyData* input, vtkPolyData* output, const Surface& surface,
  const ebr::Result& result, const LocatorQuery& query, bool aborted,
  std::vector<std::string>& skipped, std::vector<std::string>& replaced)
{
  vtkNew<vtkPointData> fromPD;
  if (!aborted)
    selectArrays(input->GetPointData(), input->GetNumberOfPoints(), Carry::InterpolatedPointData,
      {}, output->GetPointData(), fromPD, skipped, replaced);
  if (fromPD->GetNumberOfArrays() == 0)
    return;
  const vtkIdType nOutPts = static_cast<vtkIdType>(result.points.size());
  const std::vector<ebr::Vec3>& pts = surface.Points;
  vtkPointData* outPD = output->GetPointData();
  outPD->InterpolateAllocate(fromPD, nOutPts);
  vtkNew<vtkIdList> ids;
  ids->SetNumberOfIds(3);
  for (vtkIdType i = 0; i < nOutPts; ++i)
  {
    double x[3] = { result.points[i][0], result.points[i][1], result.points[i][2] }, cp[3], w[3];
    const vtkIdType t = query.nearest(x, cp);
    const auto& tri = surface.Tris[t];
    triangleWeights(cp, pts[tri[0]].data(), pts[tri[1]].data(), pts[tri[2]].data(), w);
    for (int k = 0; k < 3; ++k)
      ids->SetId(k, surface.InputIds[t][k]);
    outPD->InterpolatePoint(fromPD, i, ids, w);
  }
  notAllocated(fromPD, outPD, "point", skipped);
}

// Cell data: copied from the input cell whose triangle is closest to each output cell's centroid;
// none after an abort.
void carryCellData(vtkPolyData* input, vtkPolyData* output, const Surface& surface,
  const ebr::Result& result, const LocatorQuery& query, bool aborted,
  std::vector<std::string>& skipped, std::vector<std::string>& replaced)
{
  vtkNew<vtkCellData> fromCD;
  if (!aborted)
    selectArrays(input->GetCellData(), input->GetNumberOfCells(), Carry::CopiedCellData,
      { vtkErrorBoundedRemesh::MinimumAngleArrayName(),
        vtkErrorBoundedRemesh::ApproximationErrorArrayName() },
      output->GetCellData(), fromCD, skipped, replaced);
  if (fromCD->GetNumberOfArrays() == 0)
    return;
  const vtkIdType nOutTris = static_cast<vtkIdType>(result.triangles.size());
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyAllocate(fromCD, nOutTris);
  for (vtkIdType c = 0; c < nOutTris; ++c)
  {
    const auto& t = result.triangles[c];
    const ebr::Vec3 g = (result.points[t[0]] + result.points[t[1]] + result.points[t[2]]) / 3.0;
    double x[3] = { g[0], g[1], g[2] }, cp[3];
    outCD->CopyData(fromCD, surface.InputCell[query.nearest(x, cp)], c);
  }
  notAllocated(fromCD, outCD, "cell", skipped);
}

// Field data: copied; the run summary replaces the arrays of its names.
void copyFieldData(vtkPolyData* input, vtkPolyData* output, std::vector<std::string>& skipped,
  std::vector<std::string>& replaced)
{
  const std::set<std::string> summary(std::begin(SummaryNames), std::end(SummaryNames));
  vtkFieldData* inFD = input->GetFieldData();
  std::set<std::string> fieldNames;
  for (int i = 0; inFD && i < inFD->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = inFD->GetAbstractArray(i);
    if (!a)
      continue;
    if (a->GetName() && summary.count(a->GetName()))
      replaced.push_back(arrayLabel("field", i, a));
    else if (a->GetName() && !fieldNames.insert(a->GetName()).second)
      skipped.push_back(
        arrayLabel("field", i, a) + " (an earlier array with that name is carried)");
    else
      output->GetFieldData()->AddArray(a);
  }
}

// Step 6, the input's part (PassInputArrays): its point and cell data carried (not after an
// abort) and its field data copied, with warnings naming the arrays not carried and those the
// filter's own replace.
void carryInputArrays(vtkErrorBoundedRemesh* self, vtkPolyData* input, vtkPolyData* output,
  const Surface& surface, const ebr::Result& result, const LocatorQuery& query, bool aborted)
{
  std::vector<std::string> skipped, replaced;
  carryPointData(input, output, surface, result, query, aborted, skipped, replaced);
  carryCellData(input, output, surface, result, query, aborted, skipped, replaced);
  copyFieldData(input, output, skipped, replaced);
  if (!skipped.empty())
  {
    vtkWarningWithObjectMacro(
      self, << "Input arrays not carried to the output: " << joined(skipped) << ".");
  }
  if (!replaced.empty())
  {
    vtkWarningWithObjectMacro(self,
      << "Input arrays replaced by the filter's own of the same name: " << joined(replaced) << ".");
  }
}

// Step 6, the filter's part: the MinimumAngle (active scalars) and ApproximationError cell arrays.
void writeQualityArrays(const OutputAngles& angles, const ebr::Result& result, vtkPolyData* output)
{
  const vtkIdType nOutTris = static_cast<vtkIdType>(result.triangles.size());
  vtkNew<vtkDoubleArray> minimumAngles, errors;
  minimumAngles->SetName(vtkErrorBoundedRemesh::MinimumAngleArrayName());
  errors->SetName(vtkErrorBoundedRemesh::ApproximationErrorArrayName());
  minimumAngles->SetNumberOfTuples(nOutTris);
  errors->SetNumberOfTuples(nOutTris);
  for (vtkIdType i = 0; i < nOutTris; ++i)
  {
    minimumAngles->SetValue(i, angles.Face[i]);
    errors->SetValue(i, result.faceError[i]);
  }
  output->GetCellData()->AddArray(minimumAngles);
  output->GetCellData()->AddArray(errors);
  output->GetCellData()->SetActiveScalars(vtkErrorBoundedRemesh::MinimumAngleArrayName());
}

// ---- 7. field data -----------------------------------------------------------------------------

// Step 7: the run summary, one field data array of one value for each of SummaryNames.
void writeSummary(double minimumAngleTarget, double errorBound, vtkIdType welded,
  const OutputAngles& angles, const ebr::Stats& s, size_t featureEdgesOut, vtkPolyData* output)
{
  const double values[] = { minimumAngleTarget, errorBound, angles.Minimum, s.maxError,
    s.inputMinAngle, static_cast<double>(s.inputVertices), static_cast<double>(s.outputVertices),
    static_cast<double>(welded), static_cast<double>(s.simplifyCollapses),
    static_cast<double>(s.collapses), static_cast<double>(s.relocations + s.finalRelocations),
    static_cast<double>(s.splits), static_cast<double>(s.flips),
    static_cast<double>(s.coarseningCollapses), static_cast<double>(angles.Below), s.seconds,
    static_cast<double>(s.threads), static_cast<double>(s.nonManifoldEdges),
    static_cast<double>(s.nonManifoldVertices), static_cast<double>(s.featureEdges),
    static_cast<double>(featureEdgesOut) };
  static_assert(
    sizeof(values) / sizeof(values[0]) == sizeof(SummaryNames) / sizeof(SummaryNames[0]),
    "one value per summary name");
  for (size_t i = 0; i < sizeof(values) / sizeof(values[0]); ++i)
    addFieldValue(output->GetFieldData(), SummaryNames[i], values[i]);
}
} // namespace ebrvtk
