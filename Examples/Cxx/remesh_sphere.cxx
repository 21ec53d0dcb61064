// remesh_sphere: the smallest useful C++ program on top of an installed ErrorBoundedRemesh.
// Remeshes a file (.ply or .vtp) or, without arguments, a UV sphere with bad pole triangles, prints
// what the filter reports and checks it: exit code 0 only when every certified cell error is within
// the bound and, when the filter says the angle was reached, every cell's MinimumAngle is >= target.
#include "vtkErrorBoundedRemesh.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <string>

int main(int argc, char* argv[])
{
  vtkNew<vtkErrorBoundedRemesh> remesh;
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPLYReader> ply;
  vtkNew<vtkXMLPolyDataReader> vtp;
  if (argc > 1)
  {
    const std::string in = argv[1];
    if (in.size() > 4 && in.substr(in.size() - 4) == ".ply")
    {
      ply->SetFileName(in.c_str());
      remesh->SetInputConnection(ply->GetOutputPort());
    }
    else
    {
      vtp->SetFileName(in.c_str());
      remesh->SetInputConnection(vtp->GetOutputPort());
    }
  }
  else
  {
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(8);
    remesh->SetInputConnection(sphere->GetOutputPort());
  }
  remesh->SetMinimumAngle(30.0);
  remesh->SetHausdorffDistanceModeToRelative();
  remesh->SetMaximumHausdorffDistance(0.002);
  remesh->Update();

  vtkPolyData* out = remesh->GetOutput();
  vtkDataArray* angle = out->GetCellData()->GetArray(vtkErrorBoundedRemesh::MinimumAngleArrayName());
  vtkDataArray* error =
    out->GetCellData()->GetArray(vtkErrorBoundedRemesh::ApproximationErrorArrayName());
  std::printf("cells %lld, reached %d, min angle %.4f, max error %.6g <= bound %.6g\n",
    static_cast<long long>(out->GetNumberOfCells()), remesh->GetReachedMinimumAngle() ? 1 : 0,
    remesh->GetAchievedMinimumAngle(), remesh->GetAchievedMaximumError(),
    remesh->GetAbsoluteErrorBound());
  if (!angle || !error || out->GetNumberOfCells() == 0)
  {
    std::fprintf(stderr, "FAIL: no output or missing MinimumAngle/ApproximationError arrays\n");
    return 1;
  }
  int bad = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    if (error->GetTuple1(c) > remesh->GetAbsoluteErrorBound())
      ++bad;
    if (remesh->GetReachedMinimumAngle() && angle->GetTuple1(c) < remesh->GetMinimumAngle())
      ++bad;
  }
  if (bad)
  {
    std::fprintf(stderr, "FAIL: %d cell(s) break the reported guarantees\n", bad);
    return 1;
  }
  if (argc > 2)
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(argv[2]);
    writer->SetInputData(out);
    if (!writer->Write())
      return 1;
  }
  std::printf("ok\n");
  return 0;
}
