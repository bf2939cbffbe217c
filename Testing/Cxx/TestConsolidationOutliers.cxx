// vtkIterativeConsolidation on a small scan with outliers: the consolidated cloud must hold fewer
// points off the surface than the raw scan, not more. Found by the plugin tests on a 25k-point
// sphere scan with 1 % box outliers (raw residue 0.92 %, consolidated 2.18 %, 79 of 2009 final
// particles beyond 1 % of the diagonal). The stray points were not scan outliers that slipped
// through (the mean shift removes every outlier particle, TestMeanShiftOutlierRemoval): the same
// happens without any outlier. They are particles the repulsion carried into the band the two
// views miss, along an APSS fitted with PCA normals that lean inwards at the open boundary of the
// scanned patch (7.9 degrees mean at the edge row on that scan, 0.5 inside): the fitted spheres are
// too flat there, and each pass extrapolates them farther out (radius 1.04 - 1.08 by pass 3).
#include "TestHelpers.h"
#include "vtkIterativeConsolidation.h"

#include "vtkNew.h"
#include "vtkPointCloudQuality.h"
#include "vtkPolyData.h"
#include "vtkSampleShapeSource.h"
#include "vtkSmartPointer.h"
#include "vtkVirtualScanner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using pcc::testing::ErrorCounter;

namespace
{

vtkSmartPointer<vtkPointCloudQuality> Evaluate(
  vtkPolyData* points, vtkPolyData* reference, vtkPolyData* raw)
{
  auto quality = vtkSmartPointer<vtkPointCloudQuality>::New();
  quality->SetInputData(points);
  quality->SetReferenceData(reference);
  quality->SetRawInputData(raw);
  quality->Update();
  return quality;
}

void Print(const char* label, vtkPointCloudQuality* q)
{
  std::cout << "[ " << label << " ] points " << q->GetNumberOfPoints() << ", accuracy mean "
            << 100 * q->GetAccuracyMean() << " %, p95 " << 100 * q->GetAccuracyP95()
            << " %, residue " << 100 * q->GetOutlierResidue() << " %, hole fill "
            << 100 * q->GetHoleFill() << " %, NN CV " << q->GetUniformityCV() << "\n";
}

} // namespace

// A 10k-point two-view scan of the unit sphere (vtkVirtualScanner defaults), 1 % box outliers,
// seed 3: 2000 particles (20 %), h = 0.20, the coarse regime of the plugin's 25k scan. Measured
// with the PCA normals: raw residue 0.94 %, consolidated 0.50 % but 1.87 % of the final particles
// beyond 1 % of the diagonal, p95 distance 0.167 % -> 0.225 %. With normals from a second-order
// fit: 0 % and 0 %, p95 0.043 %, hole fill 21 % -> 26 %. Those figures predate the wake
// (WakeFactor 2, the default since): with it the PCA normals are far worse (residue 29 %, 15 % of
// the particles beyond 1 %, p95 2.39 %), and the quadric fit (vtkOrientedNormalEstimation
// QUADRIC_FIT, on the particles) gives residue 0 % and 0 %, mean 0.038 %, hole fill 100 %, but p95
// 0.129 %: the band the two views miss is filled now, by extrapolation, and less accurately than
// the scanned part (without the wake the quadric fit gives p95 0.043 % at 23 % fill). So the p95
// must improve on the raw scan's, not halve it. Since the reach (ReachFactor 1.5): mean 0.030 %,
// p95 0.092 %, hole fill 77.6 %. The quadric repulsion leaves this scan as it was (its fits are
// isotropic, so the sphere moves the particles); moving every particle along the quadric instead
// gave residue 0.05 %, p95 0.174 %: this test failed. Two projections a repulsion step: mean
// 0.030 %, p95 0.091 %, hole fill 76.7 %.
TEST(ConsolidationOutliers, SmallSphereScanEndsCleanerThanItStarts)
{
  vtkNew<vtkSampleShapeSource> sphere;
  sphere->SetShapeToSphere();
  sphere->Update();
  vtkNew<vtkVirtualScanner> scanner;
  scanner->SetInputConnection(sphere->GetOutputPort());
  scanner->SetTargetNumberOfPoints(10000);
  scanner->SetOutlierFraction(0.01);
  scanner->SetRandomSeed(3);
  scanner->Update();
  vtkPolyData* raw = scanner->GetOutput();
  const auto before = Evaluate(raw, sphere->GetOutput(), raw);
  Print("raw         ", before);
  ASSERT_GT(before->GetOutlierResidue(), 0.005);

  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(raw);
  ErrorCounter errors(consolidation);
  consolidation->Update();
  EXPECT_EQ(errors.Count, 0);
  const auto after = Evaluate(consolidation->GetOutput(), sphere->GetOutput(), raw);
  const auto particles = Evaluate(consolidation->GetOutput(1), sphere->GetOutput(), raw);
  Print("consolidated", after);
  Print("particles   ", particles);
  EXPECT_LE(after->GetOutlierResidue(), 0.001);
  EXPECT_LE(particles->GetOutlierResidue(), 0.002);
  EXPECT_LT(after->GetAccuracyP95(), 0.85 * before->GetAccuracyP95());
  EXPECT_LT(after->GetAccuracyMean(), 0.5 * before->GetAccuracyMean());
}
