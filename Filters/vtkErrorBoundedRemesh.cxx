// SPDX-License-Identifier: BSD-3-Clause
//
// vtkErrorBoundedRemesh: a thin adapter around the VTK-free core in Core/ (namespace ebr).
// RequestData runs these steps, each a function of namespace ebrvtk (vtkErrorBoundedRemeshSteps.h):
// steps 1-3 in vtkErrorBoundedRemeshInput.cxx, 4 below, 5-7 in vtkErrorBoundedRemeshOutput.cxx.
//  1. convertInput: check the parameters, collect the surface triangles (polygons and strips
//     triangulated, vertices and lines dropped; each triangle remembers its input cell and input
//     point ids) and check that the points they use are finite.
//  2. cleanSurface: weld points with identical coordinates, drop triangles that repeat a point or
//     repeat another triangle, with warnings.
//  3. setUpLocalFrame: the error bound in world units; recentre on the surface's bounding box, on
//     each axis where that is exact (the core then works in local coordinates, so a surface far
//     from the origin keeps its precision, and points the core does not move come back bit for
//     bit). Then a vtkStaticCellLocator on the triangles (locatorSurface, LocatorQuery), built
//     once, answers every closest-point query.
//  4. runCore: run ebr::remesh() with the options mapped from the properties (coreOptions);
//     progress and abort are forwarded.
//  5. writeGeometry: write the remeshed triangles (centre added back); measureAngles: their angles
//     as written.
//  6. carryInputArrays: carry the input's arrays over (closest point on the input);
//     writeQualityArrays: the MinimumAngle and ApproximationError cell arrays.
//  7. writeSummary: the run summary as field data; then the results of the run (the getters).
// On several processes (vtkErrorBoundedRemeshPieces.cxx) the pieces are gathered on process 0 first,
// which runs these steps on the whole surface; the results are then shared with the others.
// The input is only read (no InitTraversal on its cell arrays), so it is never modified.
#include "vtkErrorBoundedRemesh.h"
#include "vtkErrorBoundedRemeshSteps.h"


#include "ebrGeometry.h"
#include "ebrRemesher.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkSMPTools.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSmartPointer.h"
#include "vtkMultiProcessController.h"
#include "vtkStaticCellLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVersionMacros.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkErrorBoundedRemesh);

namespace ebrvtk
{
std::string withPropertyNames(std::string w)
{
  const std::pair<const char*, const char*> names[] = { { "Options::maxVertices",
                                                          "MaximumNumberOfVertices" },
    { "Options::maxOperations", "MaximumNumberOfIterations" },
    { "refuseNonManifold", "RefuseNonManifoldInput" } };
  for (const auto& n : names)
  {
    const auto at = w.find(n.first);
    if (at != std::string::npos)
      w.replace(at, std::string(n.first).size(), n.second);
  }
  return w;
}

bool abortRequested(vtkAlgorithm* self)
{
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
  return self->CheckAbort();
#else
  return self->GetAbortExecute() != 0;
#endif
}


// NumberOfThreads 0: what VTK's SMP tools are set to. A sequential backend that nobody chose (the
// default of Debian's and ParaView 5.11's VTK, where STDThread is built too) says nothing about the
// user's wish: then the hardware threads (the core's 0), or VTK_SMP_MAX_THREADS where set. Chosen
// by VTK_SMP_BACKEND_IN_USE=Sequential, it is one thread.
int defaultThreads()
{
  const char* backend = vtkSMPTools::GetBackend();
  if (backend && std::string(backend) != "Sequential")
    return std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  const char* chosen = std::getenv("VTK_SMP_BACKEND_IN_USE");
  if (chosen && std::string(chosen) == "Sequential")
    return 1;
  const char* limit = std::getenv("VTK_SMP_MAX_THREADS");
  const int n = limit ? std::atoi(limit) : 0;
  return n > 0 ? n : 0;
}

ebr::Options coreOptions(const CoreProperties& p, double errorBound, const Surface& surface)
{
  ebr::Options opt;
  opt.minAngle = p.MinimumAngle;
  opt.maxError = errorBound;
  opt.initialSimplification = p.InitialSimplification;
  opt.simplificationAngleGuard = p.SimplificationAngleGuard;
  opt.allowFlips = p.AllowFlips;
  opt.refuseNonManifold = p.RefuseNonManifoldInput;
  opt.coarsening = p.Coarsening;
  opt.finalRelocation = p.FinalRelocation;
  opt.maxVertices = p.MaximumNumberOfVertices;
  // the core's default cap, 4 x (input vertices) + 1000, would overflow an int past 536 million
  if (opt.maxVertices == 0 &&
    std::count(surface.Used.begin(), surface.Used.end(), 1) > (VTK_INT_MAX - 1000) / 4)
    opt.maxVertices = VTK_INT_MAX;
  opt.maxOperations = static_cast<long long>(p.MaximumNumberOfIterations);
  opt.certifyDepth = p.CertificationDepth;
  opt.threads = p.NumberOfThreads > 0 ? p.NumberOfThreads : defaultThreads();
  opt.featureAngle = p.FeatureAngle;
  opt.featureEdges = surface.CreaseEdges;
  return opt;
}

// Step 4: runs ebr::remesh() on the surface with progress and abort forwarded (`aborted` tells
// whether the user stopped it), and passes the core's warnings on, named after the properties.
// False, with an error, where the core refuses the surface.
bool runCore(vtkErrorBoundedRemesh* self, ebr::Options options, const Surface& surface,
  vtkIdType welded, const LocatorQuery& query, ebr::Result& result, bool& aborted)
{
  aborted = false; // the core stops exactly when this callback says so
  options.progress = [self, &aborted](double f) {
    self->UpdateProgress(f);
    aborted = aborted || abortRequested(self);
    return !aborted;
  };
  result = ebr::remesh(surface.Points, surface.Tris, query, options);
  if (!result.ok)
  {
    std::ostringstream hint;
    if (welded > 0 && result.message.find("non-manifold") != std::string::npos)
      hint << " (after welding " << welded
           << " duplicate point(s); WeldDuplicatePoints off keeps coincident points apart)";
    vtkErrorWithObjectMacro(
      self, << "Cannot remesh this input: " << result.message << hint.str() << ".");
    return false;
  }
  if (result.stats.ignoredFeatureEdges > 0)
  {
    vtkWarningWithObjectMacro(self, << result.stats.ignoredFeatureEdges
                                    << " segment(s) of the input's lines are no edge of the surface"
                                       " (or run along a non-manifold or seam edge) and are no creases"
                                       " (CreasesFromInputLines).");
  }
  for (const auto& w : result.warnings)
  {
    vtkWarningWithObjectMacro(self, << withPropertyNames(w) << ".");
  }
  query.prepare(); // (the output's closest points need the locator; the core built it, if it ran)
  return true;
}

} // namespace ebrvtk

using namespace ebrvtk;

//------------------------------------------------------------------------------
vtkErrorBoundedRemesh::vtkErrorBoundedRemesh()
{
  this->SetNumberOfOutputPorts(2); // the surface, and its crease lines (FeatureAngle)
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkErrorBoundedRemesh::~vtkErrorBoundedRemesh()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
vtkCxxSetObjectMacro(vtkErrorBoundedRemesh, Controller, vtkMultiProcessController);

//------------------------------------------------------------------------------
// Any piece of any partition is fine: RequestData gathers them all.
int vtkErrorBoundedRemesh::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
    outputVector->GetInformationObject(port)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkErrorBoundedRemesh::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* creases = vtkPolyData::GetData(outputVector, 1);
  if (creases)
    creases->Initialize();
  if (this->Controller && this->Controller->GetNumberOfProcesses() > 1)
    return this->RemeshPieces(input, output, creases);
  return this->RemeshSurface(input, output, creases);
}

//------------------------------------------------------------------------------
int vtkErrorBoundedRemesh::RemeshSurface(vtkPolyData* input, vtkPolyData* output, vtkPolyData* creases)
{
  this->AchievedMinimumAngle = 0;
  this->AchievedMaximumError = 0;
  this->AbsoluteErrorBound = 0;
  this->ReachedMinimumAngle = false;
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }
  output->Initialize();

  // 1. convert the input: its surface triangles and the points they use
  Surface surface;
  if (!convertInput(this, input, this->MinimumAngle, this->SimplificationAngleGuard,
        this->CreasesFromInputLines, surface))
    return 0;
  // 2. clean: weld duplicate points, drop triangles that repeat a point or a triangle
  // (progress events between the steps: on a large input each takes a good part of a second)
  this->UpdateProgress(0.0);
  const vtkIdType welded = cleanSurface(this, this->WeldDuplicatePoints, surface);
  this->UpdateProgress(0.0);
  if (surface.Tris.empty())
  {
    // empty input: empty output, no error
    this->ReachedMinimumAngle = true;
    return 1;
  }
  // 3. the error bound, local coordinates, the locator
  LocalFrame frame;
  if (!setUpLocalFrame(
        this, this->MaximumHausdorffDistance, this->HausdorffDistanceMode, surface, frame))
    return 0;
  this->AbsoluteErrorBound = frame.ErrorBound;
  this->UpdateProgress(0.0);
  const vtkSmartPointer<vtkPolyData> triangles = locatorSurface(surface);
  LocatorQuery query(triangles, 4.0 * frame.ErrorBound);
  // 4. run the core
  const CoreProperties properties{ this->MinimumAngle, this->InitialSimplification,
    this->SimplificationAngleGuard, this->AllowFlips, this->RefuseNonManifoldInput, this->Coarsening, this->FinalRelocation,
    this->MaximumNumberOfVertices, this->MaximumNumberOfIterations, this->CertificationDepth,
    this->NumberOfThreads, this->FeatureAngle };
  ebr::Result result;
  bool aborted = false;
  if (!runCore(this, coreOptions(properties, frame.ErrorBound, surface), surface, welded, query,
        result, aborted))
    return 0;
  // 5. output geometry, and its angles as written
  writeGeometry(result, frame.Centre, output);
  writeFeatureLines(result, output, creases);
  this->UpdateProgress(1.0);
  const OutputAngles angles = measureAngles(this, result, frame.Centre, this->MinimumAngle);
  this->UpdateProgress(1.0);
  // 6. per-point and per-cell arrays: the input's, then the filter's own
  if (this->PassInputArrays && aborted)
    warnArraysNotCarriedAfterAbort(this, input);
  if (this->PassInputArrays)
    carryInputArrays(this, input, output, surface, result, query, aborted);
  this->UpdateProgress(1.0);
  writeQualityArrays(angles, result, output);
  // 7. field data: the run summary, and the results of the run
  writeSummary(this->MinimumAngle, frame.ErrorBound, welded, angles, result.stats,
    result.featureEdges.size(), output);
  this->AchievedMinimumAngle = angles.Minimum;
  this->AchievedMaximumError = result.stats.maxError;
  this->ReachedMinimumAngle = angles.Below == 0;
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkErrorBoundedRemesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "MaximumHausdorffDistance: " << this->MaximumHausdorffDistance << "\n";
  os << indent << "HausdorffDistanceMode: "
     << (this->HausdorffDistanceMode == ABSOLUTE_DISTANCE ? "Absolute" : "RelativeToDiagonal") << "\n";
  os << indent << "InitialSimplification: " << this->InitialSimplification << "\n";
  os << indent << "WeldDuplicatePoints: " << this->WeldDuplicatePoints << "\n";
  os << indent << "RefuseNonManifoldInput: " << this->RefuseNonManifoldInput << "\n";
  os << indent << "PassInputArrays: " << this->PassInputArrays << "\n";
  os << indent << "SimplificationAngleGuard: " << this->SimplificationAngleGuard << "\n";
  os << indent << "AllowFlips: " << this->AllowFlips << "\n";
  os << indent << "Coarsening: " << this->Coarsening << "\n";
  os << indent << "FinalRelocation: " << this->FinalRelocation << "\n";
  os << indent << "MaximumNumberOfVertices: " << this->MaximumNumberOfVertices << "\n";
  os << indent << "MaximumNumberOfIterations: " << this->MaximumNumberOfIterations << "\n";
  os << indent << "CertificationDepth: " << this->CertificationDepth << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "CreasesFromInputLines: " << this->CreasesFromInputLines << "\n";
  os << indent << "AchievedMinimumAngle: " << this->AchievedMinimumAngle << "\n";
  os << indent << "AchievedMaximumError: " << this->AchievedMaximumError << "\n";
  os << indent << "AbsoluteErrorBound: " << this->AbsoluteErrorBound << "\n";
  os << indent << "ReachedMinimumAngle: " << this->ReachedMinimumAngle << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}
