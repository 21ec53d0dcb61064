// SPDX-License-Identifier: BSD-3-Clause
//
// vtkErrorBoundedRemesh on several processes (MPI ranks of pvserver or pvbatch): the surface comes
// in pieces, one per process, and the guarantees are about the whole surface, so the pieces are
// gathered on process 0 and remeshed there as one surface:
//  1. each process copies its piece without its ghost cells (a ghost layer repeats a neighbour's
//     cells) and without the ghost arrays;
//  2. Gather on process 0, which appends the pieces; the points the pieces share along their seams
//     are copies, welded by the serial run's cleaning step (forced on) where identical, and moved
//     onto each other first where they differ in the last bits (snapSeamCopies);
//  3. process 0 runs the serial steps (RemeshSurface) on the whole; the others' outputs are empty;
//  4. process 0 broadcasts whether it succeeded and the results of the run, so that every
//     process's getters and return value agree.
// This is correct by construction (the serial run's guarantees on the whole input), not a parallel
// algorithm: the remeshing runs on process 0 alone. Why not remesh each piece with its seam locked
// and move the seams afterwards (ParMmg's way): the minimum angle is a property of the triangles
// on the seams too, which a locked seam cannot give; that needs seam migration between processes.
#include "vtkErrorBoundedRemesh.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnsignedCharArray.h"

#if defined(EBR_WAIT_IN_MPI_RECEIVE)
#include "vtkMPICommunicator.h"
#endif

#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

namespace
{
// Step 1: the piece as this process contributes it: its points and point data as they are (shared,
// not copied; points no cell uses are ignored later), its cells but the ghost ones, with their cell
// data. The input is only read: its cell arrays are walked with their own iterators.
vtkSmartPointer<vtkPolyData> contribution(vtkPolyData* piece)
{
  auto mine = vtkSmartPointer<vtkPolyData>::New();
  if (!piece)
    return mine;
  vtkUnsignedCharArray* ghosts = piece->GetCellGhostArray();
  if (!ghosts || ghosts->GetNumberOfTuples() < piece->GetNumberOfCells())
  {
    mine->ShallowCopy(piece);
  }
  else
  {
    mine->SetPoints(piece->GetPoints());
    mine->GetPointData()->ShallowCopy(piece->GetPointData());
    mine->GetFieldData()->ShallowCopy(piece->GetFieldData());
    vtkCellData* cellsIn = piece->GetCellData();
    vtkCellData* cellsOut = mine->GetCellData();
    cellsOut->CopyAllocate(cellsIn);
    // the cell order of vtkPolyData: vertices, lines, polygons, strips
    vtkCellArray* kinds[4] = { piece->GetVerts(), piece->GetLines(), piece->GetPolys(),
      piece->GetStrips() };
    vtkNew<vtkCellArray> kept[4];
    vtkIdType in = 0, out = 0;
    const unsigned char ghostBits = vtkDataSetAttributes::DUPLICATECELL;
    for (int k = 0; k < 4; ++k)
    {
      if (!kinds[k])
        continue;
      auto it = vtk::TakeSmartPointer(kinds[k]->NewIterator());
      for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++in)
      {
        if (ghosts->GetValue(in) & ghostBits)
          continue;
        vtkIdType n;
        const vtkIdType* ids;
        it->GetCurrentCell(n, ids);
        kept[k]->InsertNextCell(n, ids);
        cellsOut->CopyData(cellsIn, in, out++);
      }
    }
    mine->SetVerts(kept[0]);
    mine->SetLines(kept[1]);
    mine->SetPolys(kept[2]);
    mine->SetStrips(kept[3]);
  }
  // (carried to the output, a ghost array would mark its cells as ghosts and hide them)
  mine->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  mine->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  return mine;
}

// Step 2's seam welding. A source that makes its pieces itself (vtkSphereSource, for one) computes
// the points of a seam in each piece on its own, and the copies can differ in the last bits (the
// sphere's meridian at 2 pi against 0): welded only where identical, the seam would stay open. So a
// point of a later piece that lies within SeamTolerance of the diagonal of a point of an earlier
// piece is moved onto it (then the exact weld merges them); points within one piece are left to the
// serial rules. `firstPoint[k]` is the first point of piece k in `points` (the appended pieces).
constexpr double SeamTolerance = 1e-12;

vtkIdType snapSeamCopies(vtkPolyData* whole, const std::vector<vtkIdType>& firstPoint)
{
  vtkPoints* points = whole->GetPoints();
  if (!points || firstPoint.size() < 2 || points->GetNumberOfPoints() == 0)
    return 0;
  double b[6];
  points->GetBounds(b);
  const double dx = b[1] - b[0], dy = b[3] - b[2], dz = b[5] - b[4];
  const double radius = SeamTolerance * std::sqrt(dx * dx + dy * dy + dz * dz);
  if (!(radius > 0) || !std::isfinite(radius))
    return 0;
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(whole);
  locator->BuildLocator();
  vtkNew<vtkIdList> near;
  vtkIdType snapped = 0;
  size_t piece = 1;
  for (vtkIdType i = firstPoint[1]; i < points->GetNumberOfPoints(); ++i)
  {
    while (piece + 1 < firstPoint.size() && i >= firstPoint[piece + 1])
      ++piece;
    double x[3];
    points->GetPoint(i, x);
    if (!std::isfinite(x[0] + x[1] + x[2]))
      continue;
    locator->FindPointsWithinRadius(radius, x, near);
    vtkIdType target = -1;
    for (vtkIdType k = 0; k < near->GetNumberOfIds(); ++k)
    {
      const vtkIdType j = near->GetId(k);
      if (j < firstPoint[piece] && (target < 0 || j < target))
        target = j;
    }
    if (target < 0)
      continue;
    double y[3];
    points->GetPoint(target, y); // (already moved, if it was itself a copy: j < i)
    if (x[0] != y[0] || x[1] != y[1] || x[2] != y[2])
    {
      points->SetPoint(i, y);
      ++snapped;
    }
  }
  if (snapped)
    points->Modified();
  return snapped;
}

// Step 4: process 0's results to every process. The others wait the whole remeshing for them; an
// MPI broadcast would have them spin on a core meanwhile (Open MPI polls), which took a core from
// process 0's threads: the bunny on 2 ranks of this 2-core machine ran 2x slower than alone. In the
// ParaView plugin (EBR_WAIT_IN_MPI_RECEIVE, Filters/CMakeLists.txt) they wait in a non-blocking
// receive tested every 2 ms instead.
constexpr int ResultsTag = 0x45425200; // ("EBR")

void shareResults(vtkMultiProcessController* controller, double* results, int n)
{
#if defined(EBR_WAIT_IN_MPI_RECEIVE)
  if (auto* mpi = vtkMPICommunicator::SafeDownCast(controller->GetCommunicator()))
  {
    const int rank = controller->GetLocalProcessId();
    if (rank == 0)
    {
      for (int r = 1; r < controller->GetNumberOfProcesses(); ++r)
        mpi->Send(results, n, r, ResultsTag);
      return;
    }
    vtkMPICommunicator::Request request;
    if (mpi->NoBlockReceive(results, n, 0, ResultsTag, request))
    {
      while (!request.Test())
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      return;
    }
  }
#endif
  controller->Broadcast(results, n, 0);
}
} // namespace

//------------------------------------------------------------------------------
int vtkErrorBoundedRemesh::RemeshPieces(vtkPolyData* piece, vtkPolyData* output, vtkPolyData* creases)
{
  vtkMultiProcessController* controller = this->Controller;
  const int rank = controller->GetLocalProcessId();
  if (output)
    output->Initialize();

  // 1, 2: gather the pieces on process 0
  vtkSmartPointer<vtkPolyData> mine = contribution(piece);
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  const int gathered = controller->Gather(mine, pieces, 0);

  // 3: remesh the whole on process 0
  double results[5] = { 0, 0, 0, 0, 0 };
  if (rank == 0)
  {
    if (!gathered)
      vtkErrorMacro("Could not gather the pieces of the surface on process 0.");
    else
    {
      vtkNew<vtkAppendPolyData> append;
      std::vector<vtkIdType> firstPoint;
      vtkIdType appended = 0;
      for (const auto& p : pieces)
      {
        auto* pd = vtkPolyData::SafeDownCast(p);
        if (pd && pd->GetNumberOfPoints() > 0)
        {
          append->AddInputData(pd);
          firstPoint.push_back(appended);
          appended += pd->GetNumberOfPoints();
        }
      }
      vtkSmartPointer<vtkPolyData> whole = vtkSmartPointer<vtkPolyData>::New();
      if (append->GetNumberOfInputConnections(0) > 0)
      {
        append->Update();
        whole->ShallowCopy(append->GetOutput()); // (the append's own new arrays)
        snapSeamCopies(whole, firstPoint);
      }
      whole->GetFieldData()->ShallowCopy(mine->GetFieldData());
      // the seams' points are copies in every piece that has them: weld them, whatever the user's
      // setting (member assignment: no Modified(), the next update does not re-execute for it)
      const bool weld = this->WeldDuplicatePoints;
      this->WeldDuplicatePoints = true;
      const int ok = this->RemeshSurface(whole, output, creases);
      this->WeldDuplicatePoints = weld;
      results[0] = ok;
      results[1] = this->AchievedMinimumAngle;
      results[2] = this->AchievedMaximumError;
      results[3] = this->AbsoluteErrorBound;
      results[4] = this->ReachedMinimumAngle ? 1 : 0;
    }
  }

  // 4: every process reports process 0's run
  shareResults(controller, results, 5);
  this->AchievedMinimumAngle = results[1];
  this->AchievedMaximumError = results[2];
  this->AbsoluteErrorBound = results[3];
  this->ReachedMinimumAngle = results[4] != 0;
  return results[0] != 0 ? 1 : 0;
}
