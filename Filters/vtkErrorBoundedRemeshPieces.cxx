// SPDX-License-Identifier: BSD-3-Clause
//
// vtkErrorBoundedRemesh on several processes (MPI ranks of pvserver or pvbatch): the surface comes
// in pieces, one per process, and the guarantees are about the whole surface, so the pieces are
// gathered on process 0 and remeshed there as one surface:
//  1. each process copies its piece without its ghost cells (a ghost layer repeats a neighbour's
//     cells) and without the ghost arrays;
//  2. Gather on process 0, which appends the pieces; the points the pieces share along their seams
//     are copies with identical coordinates, welded by the serial run's cleaning step (forced on);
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
#include "vtkUnsignedCharArray.h"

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
} // namespace

//------------------------------------------------------------------------------
int vtkErrorBoundedRemesh::RemeshPieces(vtkPolyData* piece, vtkPolyData* output)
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
      for (const auto& p : pieces)
      {
        auto* pd = vtkPolyData::SafeDownCast(p);
        if (pd && pd->GetNumberOfPoints() > 0)
          append->AddInputData(pd);
      }
      vtkSmartPointer<vtkPolyData> whole = vtkSmartPointer<vtkPolyData>::New();
      if (append->GetNumberOfInputConnections(0) > 0)
      {
        append->Update();
        whole->ShallowCopy(append->GetOutput());
      }
      whole->GetFieldData()->ShallowCopy(mine->GetFieldData());
      // the seams' points are copies in every piece that has them: weld them, whatever the user's
      // setting (member assignment: no Modified(), the next update does not re-execute for it)
      const bool weld = this->WeldDuplicatePoints;
      this->WeldDuplicatePoints = true;
      const int ok = this->RemeshSurface(whole, output);
      this->WeldDuplicatePoints = weld;
      results[0] = ok;
      results[1] = this->AchievedMinimumAngle;
      results[2] = this->AchievedMaximumError;
      results[3] = this->AbsoluteErrorBound;
      results[4] = this->ReachedMinimumAngle ? 1 : 0;
    }
  }

  // 4: every process reports process 0's run
  controller->Broadcast(results, 5, 0);
  this->AchievedMinimumAngle = results[1];
  this->AchievedMaximumError = results[2];
  this->AbsoluteErrorBound = results[3];
  this->ReachedMinimumAngle = results[4] != 0;
  return results[0] != 0 ? 1 : 0;
}
