// A C++ pipeline over the module: a built-in shape, scanned by the virtual scanner, written as
// PLY, and measured against the shape it came from.
//
//   ScanAndEvaluate [shape] [out.ply]     (shape: a name of vtkSampleShapeSource's)
#include "vtkPointCloudQuality.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointCloudWriter.h"
#include "vtkSampleShapeSource.h"
#include "vtkVirtualScanner.h"

#include "vtkNew.h"

#include <iostream>

int main(int argc, char* argv[])
{
  const char* shapeName = argc > 1 ? argv[1] : "trefoil";
  const char* output = argc > 2 ? argv[2] : "scan.ply";

  // ParaView's VTK runs vtkSMPTools loops on one thread unless a threaded backend is chosen.
  const int threads = vtkPointCloudUtilities::ConfigureThreads();

  vtkNew<vtkSampleShapeSource> shape;
  if (!shape->SetShapeByName(shapeName))
  {
    std::cerr << "unknown shape " << shapeName << "\n";
    return 2;
  }

  vtkNew<vtkVirtualScanner> scanner;
  scanner->SetInputConnection(shape->GetOutputPort());
  scanner->SetNumberOfViews(2);
  scanner->SetTargetNumberOfPoints(100000);
  scanner->SetDepthNoise(0.002);
  scanner->SetOutlierFraction(0.01);

  vtkNew<vtkPointCloudWriter> writer;
  writer->SetInputConnection(scanner->GetOutputPort());
  writer->SetFileName(output);
  if (!writer->Write())
  {
    return 1;
  }

  vtkNew<vtkPointCloudQuality> quality;
  quality->SetInputConnection(scanner->GetOutputPort());
  quality->SetReferenceConnection(shape->GetOutputPort());
  quality->Update();

  std::cout << shapeName << ": " << quality->GetNumberOfPoints() << " points on " << threads
            << " threads -> " << output << "\n"
            << "accuracy median " << quality->GetAccuracyMedian() << ", outlier residue "
            << quality->GetOutlierResidue() << ", completeness (1 %) "
            << quality->GetCompleteness(1) << " (fractions of the diagonal)\n";
  return 0;
}
