// The whole method as a C++ VTK pipeline: read a raw scan, consolidate it, write the result.
//
//   ConsolidateFile in.xyz out.ply [--augmented] [--iterations N] [--threads N]
//
// The input is any file vtkPointCloudReader reads (.ply .xyz .txt .pts .csv .pcd .vtp .vtu .off
// .obj), the output .ply, .xyz or .vtp (with the normals). Exit status 0 ok, 1 bad input, 2 bad
// usage.
#include "vtkIterativeConsolidation.h"
#include "vtkPointCloudReader.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointCloudWriter.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cstdlib>
#include <cstring>
#include <iostream>

int main(int argc, char* argv[])
{
  const char* input = nullptr;
  const char* output = nullptr;
  bool augmented = false;
  int iterations = 10;
  int threads = 0;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--augmented"))
    {
      augmented = true;
    }
    else if (!std::strcmp(argv[i], "--iterations") && i + 1 < argc)
    {
      iterations = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
    {
      threads = std::atoi(argv[++i]);
    }
    else if (argv[i][0] != '-' && !input)
    {
      input = argv[i];
    }
    else if (argv[i][0] != '-' && !output)
    {
      output = argv[i];
    }
    else
    {
      input = nullptr;
      break;
    }
  }
  if (!input || !output || iterations < 1 || threads < 0)
  {
    std::cerr << "usage: " << argv[0]
              << " in.xyz out.ply [--augmented] [--iterations N] [--threads N]\n";
    return 2;
  }

  // ParaView's VTK runs vtkSMPTools loops on one thread unless a threaded backend is chosen
  // (VTK_SMP_BACKEND_IN_USE in the environment, when set, wins).
  const int used = vtkPointCloudUtilities::ConfigureThreads(threads);

  vtkNew<vtkPointCloudReader> reader;
  reader->SetFileName(input);

  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputConnection(reader->GetOutputPort());
  consolidation->SetMaximumNumberOfIterations(iterations);
  if (augmented)
  {
    consolidation->SetOutputModeToAugmented();
  }
  // Every length is automatic; the values used are reported after the update.
  consolidation->Update();
  vtkPolyData* result = consolidation->GetOutput();
  if (result->GetNumberOfPoints() == 0)
  {
    // The reader or the filter has said why (vtkErrorMacro on stderr).
    return 1;
  }

  vtkNew<vtkPointCloudWriter> writer;
  writer->SetInputConnection(consolidation->GetOutputPort());
  writer->SetFileName(output);
  if (!writer->Write())
  {
    return 1;
  }

  std::cout << reader->GetOutput()->GetNumberOfPoints() << " points in, "
            << result->GetNumberOfPoints() << " out (" << output << ") on " << used << " threads\n"
            << consolidation->GetNumberOfIterationsRun() << " passes, support radius "
            << consolidation->GetComputedSupportRadius() << ", "
            << consolidation->GetNumberOfOutlierPoints() << " outliers removed, "
            << consolidation->GetNumberOfMergedPoints() << " points merged into holes\n";
  // Per-pass counts: the field data of the output.
  if (vtkDataArray* merged = result->GetFieldData()->GetArray("PassMerged"))
  {
    std::cout << "merged per pass:";
    for (vtkIdType pass = 0; pass < merged->GetNumberOfTuples(); ++pass)
    {
      std::cout << " " << merged->GetTuple1(pass);
    }
    std::cout << "\n";
  }
  return 0;
}
