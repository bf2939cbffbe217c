// vtkIterativeConsolidation: the whole method on a two-view scan of the two-legged shape (quality
// against the true surface, and the hole fill with and without the repulsion), its bookkeeping,
// the reach on an open sheet, determinism and bad input.
#include "TestHelpers.h"
#include "vtkIterativeConsolidation.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointCloudQuality.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSampleShapeSource.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVirtualScanner.h"

#include "Kernels/Random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

using pcc::testing::ErrorCounter;

namespace
{

struct Scan
{
  vtkSmartPointer<vtkPolyData> Reference;
  vtkSmartPointer<vtkPolyData> Points;
};

// A scan of a built-in shape: depth noise 0.2 % of the diagonal, uniform (box) outliers and
// near-surface outliers as fractions of the surface points; two views unless told.
Scan MakeScan(const char* shape, vtkIdType points, double outliers, double nearOutliers = 0.0,
  int views = 2, double elevation = 0.0)
{
  vtkNew<vtkSampleShapeSource> source;
  EXPECT_TRUE(source->SetShapeByName(shape));
  source->Update();
  vtkNew<vtkVirtualScanner> scanner;
  scanner->SetInputConnection(source->GetOutputPort());
  scanner->SetTargetNumberOfPoints(points);
  scanner->SetDepthNoise(0.002);
  scanner->SetOutlierFraction(outliers);
  scanner->SetNearOutlierFraction(nearOutliers);
  scanner->SetNumberOfViews(views);
  scanner->SetElevation(elevation);
  scanner->SetRandomSeed(3);
  scanner->Update();
  Scan scan;
  scan.Reference = vtkSmartPointer<vtkPolyData>::New();
  scan.Reference->ShallowCopy(source->GetOutput());
  scan.Points = vtkSmartPointer<vtkPolyData>::New();
  scan.Points->ShallowCopy(scanner->GetOutput());
  return scan;
}

vtkSmartPointer<vtkPointCloudQuality> Evaluate(vtkPolyData* points, const Scan& scan)
{
  auto quality = vtkSmartPointer<vtkPointCloudQuality>::New();
  quality->SetInputData(points);
  quality->SetReferenceData(scan.Reference);
  quality->SetRawInputData(scan.Points);
  quality->Update();
  return quality;
}

// The quality of the consolidation's output on `scan`, after an update that must raise no error.
vtkSmartPointer<vtkPointCloudQuality> RunAndEvaluate(
  vtkIterativeConsolidation* consolidation, const Scan& scan)
{
  ErrorCounter errors(consolidation);
  consolidation->Update();
  EXPECT_EQ(errors.Count, 0);
  return Evaluate(consolidation->GetOutput(), scan);
}

void Print(const char* label, vtkPointCloudQuality* q)
{
  std::cout << "[ " << label << " ] points " << q->GetNumberOfPoints() << ", accuracy mean "
            << 100 * q->GetAccuracyMean() << " %, residue " << 100 * q->GetOutlierResidue()
            << " %, completeness(1 %) " << 100 * q->GetCompleteness(1) << " %, hole fill "
            << 100 * q->GetHoleFill() << " %, NN CV " << q->GetUniformityCV() << "\n";
}

// Points of `pd` inside the axis-aligned box (xmin, xmax, ymin, ymax, zmin, zmax).
vtkIdType CountInBox(vtkPolyData* pd, const std::array<double, 6>& box)
{
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double x[3];
    pd->GetPoint(i, x);
    count += x[0] > box[0] && x[0] < box[1] && x[1] > box[2] && x[1] < box[3] && x[2] > box[4] &&
      x[2] < box[5];
  }
  return count;
}

} // namespace

// The main job: a 200k-point two-view scan of the two legs, depth noise 0.2 %, 2 % outliers,
// against the targets: residue <= 0.1 %, accuracy <= 0.1 %, NN CV <= 0.2, hole fill
// >= 0.8, completeness(1 %) >= 0.97. Measured (seed 3, 3 passes, WakeFactor 2): accuracy mean
// 0.070 % of the diagonal (raw 0.214 %), residue 0.007 % (raw 1.69 %), completeness(1 %) 99.99 %
// (raw 90.7 %), hole fill 99.9 %, NN CV 0.157 (raw 1.15); without the repulsion the hole fill is
// 3.5 %. On the demo's scan (seed 1): residue 0.027 %, hole fill 99.9 %, completeness 99.98 %.
// Before the dead particles near the front were woken (and merged particles were copied): seed
// 3 residue 0.036 %, hole fill 89.0 %; seed 1 residue 0.228 %, hole fill 93.8 %. With the
// quadric fit of the particle normals (seed 3): accuracy mean 0.033 %, residue 0 %, completeness
// 100 %, hole fill 100 %, NN CV 0.152, no point in the gap between the legs. With the quadric
// repulsion where the particles' surface is anisotropic (the legs are tubes): accuracy mean
// 0.028 %, residue 0.0002 %, completeness 100 %, hole fill 100 %, NN CV 0.153; the same with
// two projections a repulsion step (NN CV 0.154); with the fits weighted by the distance to the
// scan (ConfidenceScale) accuracy mean 0.025 %, NN CV 0.153, the rest the same.
TEST(IterativeConsolidation, TwoLegsScanIsCleanedAndItsHolesFilled)
{
  const Scan scan = MakeScan("twolegs", 200000, 0.02);
  const auto raw = Evaluate(scan.Points, scan);
  Print("raw      ", raw);

  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(scan.Points);
  ErrorCounter warnings(consolidation, vtkCommand::WarningEvent);
  consolidation->Update();
  EXPECT_EQ(warnings.Count, 0) << "the fronts converge here: no runaway warning";
  vtkPolyData* out = consolidation->GetOutput();
  ASSERT_GT(out->GetNumberOfPoints(), scan.Points->GetNumberOfPoints() / 2);
  EXPECT_EQ(out->GetNumberOfVerts(), out->GetNumberOfPoints());
  ASSERT_NE(out->GetPointData()->GetNormals(), nullptr);
  ASSERT_NE(out->GetPointData()->GetArray("Inserted"), nullptr);
  const auto q = Evaluate(out, scan);
  Print("repulsion", q);
  std::cout << "passes " << consolidation->GetNumberOfIterationsRun() << ", h "
            << consolidation->GetComputedSupportRadius() << ", outlier particles "
            << consolidation->GetNumberOfOutlierParticles() << ", outlier points "
            << consolidation->GetNumberOfOutlierPoints() << ", merged "
            << consolidation->GetNumberOfMergedPoints() << "\n";
  EXPECT_LT(q->GetAccuracyMean(), 0.001);
  EXPECT_LT(q->GetAccuracyMean(), 0.5 * raw->GetAccuracyMean());
  EXPECT_LT(q->GetOutlierResidue(), 0.001);
  EXPECT_LT(q->GetOutlierResidue(), 0.2 * raw->GetOutlierResidue());
  EXPECT_GE(q->GetCompleteness(1), 0.97);
  EXPECT_GE(q->GetHoleFill(), 0.8);
  EXPECT_LE(q->GetUniformityCV(), 0.2);
  // The legs stay apart: the extrapolation fills the hidden inner sides of the legs without
  // bridging the gap between them (vtkSampleShapeSource: leg surfaces at |x| = 0.05 from the
  // feet up to the crotch arch near z = 0.75). A sheet across the gap would put thousands of
  // points into this box; measured: 2 (seed 3) and 1 (seed 1), stray particles of box outliers
  // the mean-shift test kept (the raw scan has 49 points there).
  const vtkIdType inGap = CountInBox(out, { -0.035, 0.035, -0.12, 0.12, 0.05, 0.6 });
  std::cout << "points in the gap between the legs: " << inGap << "\n";
  EXPECT_LE(inGap, 5);

  // Field data: one entry per pass.
  vtkFieldData* fd = out->GetFieldData();
  ASSERT_NE(fd->GetArray("PassMerged"), nullptr);
  EXPECT_EQ(
    fd->GetArray("PassMerged")->GetNumberOfTuples(), consolidation->GetNumberOfIterationsRun());
  ASSERT_NE(fd->GetArray("StageSeconds"), nullptr);
  EXPECT_EQ(fd->GetArray("StageSeconds")->GetNumberOfComponents(), 6);

  // The paper's Fig. 2 contrast: WLOP and up-sampling alone stop at the border of the missed band.
  consolidation->EnableRepulsionOff();
  consolidation->Update();
  const auto without = Evaluate(consolidation->GetOutput(), scan);
  Print("none     ", without);
  EXPECT_LT(without->GetHoleFill(), 0.5 * q->GetHoleFill());
}

// The trefoil-knot tube (radius 0.25), two views, 2 % outliers, seed 3: the targets, the
// hardest of the test shapes. With the paper's 5 % particles h = 0.198 is 0.8 x the tube radius,
// and the bands the views missed are filled by extrapolating around the tube. How each change
// moved its figures is in docs/ALGORITHM.md ("The loop"): from residue 22.7 % (the first loop)
// through 0.157 % (isolated points removed, h = 2.25 Lavg) to, with the far particles projected
// onto the wide quadric after the last pass, 7 passes, residue 0.030 %, accuracy mean 0.045 %,
// completeness(1 %) 98.1 %, hole fill 90.1 %, NN CV 0.158, 231 particles projected (seeds 5 / 7
// / 9 / 11: residue 0.010 / 0.005 / 0 / 0.003 %; the bench's scans without outliers, seeds 1-4,
// 0.002-0.058 %). The run must also finish without the runaway warning (the reach stops the
// fronts). Those figures keep every fill (OnlyClosingFills off); by default the partial fills of
// the bands wider than the reach closes are taken back, and the rims left open end where their
// data end (measured: residue 0 %, accuracy mean 0.032 %, completeness 92.5 %, hole fill 65.4 %,
// NN CV 0.160; off: 0 %, 0.040 %, 97.0 %, 84.5 %, 0.159).
TEST(IterativeConsolidation, TrefoilScanMeetsTheTargets)
{
  const Scan scan = MakeScan("trefoil", 200000, 0.02);
  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(scan.Points);
  ErrorCounter errors(consolidation);
  ErrorCounter warnings(consolidation, vtkCommand::WarningEvent);
  consolidation->Update();
  EXPECT_EQ(errors.Count, 0);
  // The reach stops the fronts before the last pass: no runaway warning.
  EXPECT_EQ(warnings.Count, 0);
  vtkPolyData* out = consolidation->GetOutput();
  ASSERT_GT(out->GetNumberOfPoints(), scan.Points->GetNumberOfPoints() / 2);
  const auto q = Evaluate(out, scan);
  Print("trefoil  ", q);
  std::cout << "passes " << consolidation->GetNumberOfIterationsRun() << ", h "
            << consolidation->GetComputedSupportRadius() << ", far particles projected "
            << consolidation->GetNumberOfProjectedParticles() << "\n";
  EXPECT_GT(consolidation->GetNumberOfProjectedParticles(), 0);
  EXPECT_LT(q->GetAccuracyMedian(), 0.001);
  EXPECT_LE(q->GetAccuracyMean(), 0.001);
  EXPECT_LE(q->GetOutlierResidue(), 0.001);
  EXPECT_GE(q->GetCompleteness(1), 0.91);
  EXPECT_GE(q->GetHoleFill(), 0.6);
  EXPECT_LE(q->GetUniformityCV(), 0.2);
  EXPECT_GT(consolidation->GetNumberOfOpenFrontParticles(), 0);

  consolidation->OnlyClosingFillsOff();
  consolidation->Update();
  const auto all = Evaluate(consolidation->GetOutput(), scan);
  Print("all fills", all);
  EXPECT_EQ(consolidation->GetNumberOfOpenFrontParticles(), 0);
  EXPECT_LE(all->GetAccuracyMean(), 0.001);
  EXPECT_LE(all->GetOutlierResidue(), 0.001);
  EXPECT_GE(all->GetCompleteness(1), 0.97);
  EXPECT_GE(all->GetHoleFill(), 0.8);
}

// The paper's Fig. 10 mode: four views, 20 % near-surface outliers (within a band around the
// surface, so no distance threshold on the raw points removes them), 200k surface points.
// Measured (seed 3, 2 passes): accuracy mean 0.024 % of the diagonal, residue 0.046 %,
// completeness(1 %) 99.99 %, hole fill 99.6 % (3 % of the surface missed), NN CV 0.159; with the
// quadric repulsion 0.024 %, 0.051 %, 99.97 %, 99.2 %, 0.155; with two projections a repulsion
// step 0.023 %, 0.007 %, 100 %, 100 %, 0.156; with the fits weighted by the distance to the scan
// 0.022 %, 0.018 %, 100 %, 100 %, 0.155. The targets are asserted.
TEST(IterativeConsolidation, FourViewScanWithNearOutliersIsCleaned)
{
  const Scan scan = MakeScan("twolegs", 200000, 0.0, 0.2, 4);
  const auto raw = Evaluate(scan.Points, scan);
  Print("raw      ", raw);
  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(scan.Points);
  const auto q = RunAndEvaluate(consolidation, scan);
  Print("fig. 10  ", q);
  EXPECT_GT(raw->GetOutlierResidue(), 0.05) << "the scan must have outliers to remove";
  EXPECT_LE(q->GetOutlierResidue(), 0.001);
  EXPECT_LE(q->GetAccuracyMean(), 0.001);
  EXPECT_LE(q->GetUniformityCV(), 0.2);
  EXPECT_GE(q->GetCompleteness(1), 0.97);
  EXPECT_GE(q->GetHoleFill(), 0.8);
}

// An open sheet (1 x 0.6 in the plane y = 0) scanned from one side: its border is a real border,
// not a hole, but the repulsion cannot tell and extends it every pass. Without a reach the front
// never stops (10 passes, the output reaches |x| = 0.87); with the default reach every output
// point lies within ReachFactor x h of the scan, so no farther than that beyond the border (plus
// the final refinement's margin, a fraction of h), and the front stops by itself.
vtkSmartPointer<vtkPolyData> MakeSheet()
{
  const int nx = 100, nz = 60;
  vtkNew<vtkPoints> points;
  for (int j = 0; j <= nz; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      points->InsertNextPoint(-0.5 + i / static_cast<double>(nx), 0.0, -0.3 + 0.6 * j / nz);
    }
  }
  vtkNew<vtkCellArray> triangles;
  for (int j = 0; j < nz; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const vtkIdType a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
      const vtkIdType first[3] = { a, b, d };
      const vtkIdType second[3] = { a, d, c };
      triangles->InsertNextCell(3, first);
      triangles->InsertNextCell(3, second);
    }
  }
  auto sheet = vtkSmartPointer<vtkPolyData>::New();
  sheet->SetPoints(points);
  sheet->SetPolys(triangles);
  return sheet;
}

// The largest distance of a point of `set` beyond the sheet's border, in x or z.
double BeyondBorder(vtkPolyData* set)
{
  double beyond = -std::numeric_limits<double>::infinity();
  for (vtkIdType i = 0; i < set->GetNumberOfPoints(); ++i)
  {
    const double* x = set->GetPoint(i);
    beyond = std::max({ beyond, std::abs(x[0]) - 0.5, std::abs(x[2]) - 0.3 });
  }
  return beyond;
}

// A thin curved fin with a free rim, two views, 2 % outliers: past the rim the data lie on one
// side only, so the fronts do not grow flaps off it (SurroundEmptyAngle). The targets for
// thin parts: residue <= 0.1 % and no more than 0.05 points above the run without the
// repulsion, accuracy mean <= 0.05 % of the diagonal. Measured (60k points, seed 3): residue
// 0.0006 %, accuracy mean 0.021 %; without the repulsion 0 % and 0.014 %. Before the growth was
// bounded by the data, the fin's 200k two-view scan (seed 1) came out with residue 19.6 % and
// accuracy mean 0.41 % (docs/JOURNAL.md).
TEST(IterativeConsolidation, ThinFinGrowsNoFlaps)
{
  const Scan scan = MakeScan("fin", 60000, 0.02);
  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(scan.Points);
  const auto q = RunAndEvaluate(consolidation, scan);
  Print("fin      ", q);
  consolidation->EnableRepulsionOff();
  const auto still = RunAndEvaluate(consolidation, scan);
  Print("fin norep", still);
  EXPECT_LE(q->GetOutlierResidue(), 0.001);
  EXPECT_LE(q->GetOutlierResidue(), still->GetOutlierResidue() + 0.0005);
  EXPECT_LE(q->GetAccuracyMean(), 0.0005);
}

// Where the scan carries its sensors' positions (SensorPosition, as the scanner writes it), no
// surface grows where a sensor would have seen it. The eared head from two views at 60k points
// (h = 0.095, 3.3 times the ears' thickness): the V between the ears faces both views, bounded by
// the ears' rims and the head, so without the positions the fronts web it over (measured:
// residue 6.4 %, accuracy mean 0.29 % of D); with them the web goes (residue 0.03 %, accuracy
// 0.070 %) while the band between the views still fills (completeness 98.5 %).
TEST(IterativeConsolidation, WhatTheSensorsSawStaysEmpty)
{
  const Scan scan = MakeScan("earedhead", 60000, 0.02);
  ASSERT_NE(scan.Points->GetPointData()->GetArray("SensorPosition"), nullptr);
  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(scan.Points);
  const auto seen = RunAndEvaluate(consolidation, scan);
  Print("sensors  ", seen);
  EXPECT_EQ(consolidation->GetNumberOfSensors(), 2);
  EXPECT_LE(seen->GetOutlierResidue(), 0.001);
  EXPECT_LE(seen->GetAccuracyMean(), 0.001);
  EXPECT_GE(seen->GetCompleteness(1), 0.97);

  vtkNew<vtkPolyData> blind;
  blind->DeepCopy(scan.Points);
  blind->GetPointData()->RemoveArray("SensorPosition");
  consolidation->SetInputData(blind);
  const auto unseen = RunAndEvaluate(consolidation, scan);
  Print("no sensor", unseen);
  EXPECT_EQ(consolidation->GetNumberOfSensors(), 0);
  EXPECT_GT(unseen->GetOutlierResidue(), 10.0 * std::max(seen->GetOutlierResidue(), 0.0001));
}

// The fill past a rounded edge onto a face that no view saw (the mug's base and the top of its
// rim, from two level views) continues the edge's curve and lands off the face; with
// OnlyClosingFills (the default) those fronts, which cannot close within the reach, are taken
// back. Measured on this scan: residue 0.49 -> 0.12 % (what is left lies in the notch between the
// handle and the wall), accuracy mean 0.053 -> 0.034 % of D. A fill whose fronts met (the two
// legs' inner sides and crotch, from the same views) keeps all of it: hole fill 100 %.
TEST(IterativeConsolidation, OnlyClosingFillsTakeBackTheFrontsThatCannotClose)
{
  const Scan mug = MakeScan("mug", 200000, 0.02);
  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(mug.Points);
  EXPECT_TRUE(consolidation->GetOnlyClosingFills());
  const auto closing = RunAndEvaluate(consolidation, mug);
  Print("mug      ", closing);
  EXPECT_GT(consolidation->GetNumberOfOpenFrontParticles(), 0);
  EXPECT_LE(closing->GetOutlierResidue(), 0.0025);
  EXPECT_LE(closing->GetAccuracyMean(), 0.00045);
  consolidation->OnlyClosingFillsOff();
  const auto open = RunAndEvaluate(consolidation, mug);
  Print("all fills", open);
  EXPECT_GT(open->GetOutlierResidue(), 2.0 * closing->GetOutlierResidue());

  // Augmented: the inserted points of those fronts go with their particles (measured: 266 of
  // them, residue 0.072 -> 0.056 %), and the count of merged points with them.
  consolidation->SetOutputModeToAugmented();
  const auto augmented = RunAndEvaluate(consolidation, mug);
  consolidation->OnlyClosingFillsOn();
  const auto augmentedClosing = RunAndEvaluate(consolidation, mug);
  EXPECT_LT(augmentedClosing->GetNumberOfPoints() + 100, augmented->GetNumberOfPoints());
  EXPECT_LT(augmentedClosing->GetOutlierResidue(), augmented->GetOutlierResidue());
  const std::vector<unsigned char> inserted = vtkPointCloudUtilities::GetFlags(
    consolidation->GetOutput()->GetPointData()->GetArray("Inserted"),
    consolidation->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(
    std::count(inserted.begin(), inserted.end(), 1), consolidation->GetNumberOfMergedPoints());
  consolidation->SetOutputModeToConsolidated();

  const Scan legs = MakeScan("twolegs", 60000, 0.02);
  consolidation->SetInputData(legs.Points);
  const auto closed = RunAndEvaluate(consolidation, legs);
  Print("two legs ", closed);
  EXPECT_GE(closed->GetHoleFill(), 0.95);
  EXPECT_GE(closed->GetCompleteness(1), 0.99);
}

// More distinct sensor positions than MaximumSensors (a moving sensor, or an array that is no
// such thing) are not used, with a warning; positions that are not finite do not count.
TEST(IterativeConsolidation, SensorPositionsThatAreNoStationsAreNotUsed)
{
  const Scan scan = MakeScan("sphere", 20000, 0.0);
  vtkNew<vtkPolyData> moving;
  moving->DeepCopy(scan.Points);
  vtkDataArray* sensors = moving->GetPointData()->GetArray("SensorPosition");
  ASSERT_NE(sensors, nullptr);
  for (vtkIdType i = 0; i < sensors->GetNumberOfTuples(); ++i)
  {
    sensors->SetComponent(i, 2, sensors->GetComponent(i, 2) + 1e-3 * static_cast<double>(i));
  }
  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(moving);
  ErrorCounter warnings(consolidation, vtkCommand::WarningEvent);
  consolidation->Update();
  EXPECT_EQ(warnings.Count, 1);
  EXPECT_EQ(consolidation->GetNumberOfSensors(), 0);
  EXPECT_GT(consolidation->GetOutput()->GetNumberOfPoints(), 0);

  vtkNew<vtkPolyData> broken;
  broken->DeepCopy(scan.Points);
  sensors = broken->GetPointData()->GetArray("SensorPosition");
  for (vtkIdType i = 0; i < sensors->GetNumberOfTuples(); i += 2)
  {
    sensors->SetComponent(i, 0, std::numeric_limits<double>::quiet_NaN());
  }
  consolidation->SetInputData(broken);
  ErrorCounter none(consolidation, vtkCommand::WarningEvent);
  consolidation->Update();
  EXPECT_EQ(none.Count, 0);
  EXPECT_EQ(consolidation->GetNumberOfSensors(), 2);
}

// A scanned sheet whose data simply end (a true border): its particles stay on the data, since
// past the border the data lie on one side only (SurroundEmptyAngle), with the reach and
// without it, and its rim particles end where the data end (HoldRimsAtTheData). Measured (seed
// 4): the consolidated output reaches 0.073 h past the border with and without the reach; 0.23 h
// before the rims were held (the repulsion pushed them out until no scanned point lay within
// h/4); before the growth was bounded by the data it reached 1.5 h (the reach), and 3 x the
// reach without one, still growing in the last pass.
TEST(IterativeConsolidation, OpenSheetStaysWhereItsDataEnd)
{
  vtkNew<vtkVirtualScanner> scanner;
  scanner->SetInputData(MakeSheet());
  scanner->SetNumberOfViews(1); // view 0 looks along +y: the sheet face on
  scanner->SetTargetNumberOfPoints(30000);
  scanner->SetDepthNoise(0.001);
  scanner->SetRandomSeed(4);
  scanner->Update();
  ASSERT_GT(scanner->GetOutput()->GetNumberOfPoints(), 25000);
  const double scanned = BeyondBorder(scanner->GetOutput());

  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(scanner->GetOutput());
  ErrorCounter errors(consolidation);
  ErrorCounter warnings(consolidation, vtkCommand::WarningEvent);
  for (const double reachFactor : { consolidation->GetReachFactor(), 0.0 })
  {
    consolidation->SetReachFactor(reachFactor);
    consolidation->Update();
    EXPECT_EQ(errors.Count, 0);
    EXPECT_EQ(warnings.Count, 0) << "the front stops: no runaway warning";
    EXPECT_LT(
      consolidation->GetNumberOfIterationsRun(), consolidation->GetMaximumNumberOfIterations());
    const double h = consolidation->GetComputedSupportRadius();
    const double consolidated = BeyondBorder(consolidation->GetOutput());
    const double particles = BeyondBorder(consolidation->GetOutput(1));
    std::cout << "reach factor " << reachFactor << ", h " << h << ", passes "
              << consolidation->GetNumberOfIterationsRun() << ", beyond the border: scanned "
              << scanned << ", consolidated " << consolidated << ", particles " << particles
              << "\n";
    EXPECT_LE(particles, 0.1 * h);
    EXPECT_LE(consolidated, 0.1 * h);
    EXPECT_GT(consolidation->GetNumberOfRimParticles(), 0);
  }
}

// A later pass adds the points merged in the pass before as particles, and many of them are
// particles the repulsion carried into a gap (the up-sampling's output holds the particles):
// those must not be added twice. Copies move as one, were merged again, and with the dead
// particles near the front woken they doubled every pass until a particle's 20 nearest were all
// its copies (no normal; the trefoil run stopped in pass 5 with a zero normal).
TEST(IterativeConsolidation, NoParticleIsACopyOfAnother)
{
  const Scan scan = MakeScan("twolegs", 20000, 0.01);
  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(scan.Points);
  consolidation->SetMaximumNumberOfIterations(3);
  consolidation->SetStopFraction(0.0);
  ErrorCounter errors(consolidation);
  consolidation->Update();
  EXPECT_EQ(errors.Count, 0);
  ASSERT_GE(consolidation->GetNumberOfIterationsRun(), 2);
  ASSERT_GT(consolidation->GetNumberOfMergedPoints(), 0);
  vtkPolyData* particles = consolidation->GetOutput(1);
  ASSERT_GT(particles->GetNumberOfPoints(), 100);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(particles);
  locator->BuildLocator();
  vtkNew<vtkIdList> ids;
  const double tolerance = 1e-6 * consolidation->GetComputedSupportRadius();
  vtkIdType copies = 0;
  for (vtkIdType i = 0; i < particles->GetNumberOfPoints(); ++i)
  {
    locator->FindPointsWithinRadius(tolerance, particles->GetPoint(i), ids);
    copies += ids->GetNumberOfIds() > 1;
  }
  EXPECT_EQ(copies, 0);
}

TEST(IterativeConsolidation, AugmentedKeepsTheInputInliers)
{
  const Scan scan = MakeScan("sphere", 20000, 0.0);
  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(scan.Points);
  consolidation->SetOutputModeToAugmented();
  consolidation->SetMaximumNumberOfIterations(2);
  consolidation->Update();
  vtkPolyData* out = consolidation->GetOutput();
  vtkDataArray* inserted = out->GetPointData()->GetArray("Inserted");
  vtkDataArray* iteration = out->GetPointData()->GetArray("Iteration");
  ASSERT_NE(inserted, nullptr);
  ASSERT_NE(iteration, nullptr);
  // Without outliers every input point stays, untouched and first, with its arrays.
  const vtkIdType n = scan.Points->GetNumberOfPoints();
  ASSERT_GE(out->GetNumberOfPoints(), n - n / 100);
  EXPECT_NE(out->GetPointData()->GetArray("TrueNormals"), nullptr);
  vtkIdType input = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    if (inserted->GetComponent(i, 0) == 0)
    {
      EXPECT_EQ(iteration->GetComponent(i, 0), -1);
      ++input;
    }
    else
    {
      EXPECT_GE(iteration->GetComponent(i, 0), 0);
    }
  }
  EXPECT_EQ(input + consolidation->GetNumberOfMergedPoints(), out->GetNumberOfPoints());
  EXPECT_EQ(input + consolidation->GetNumberOfOutlierPoints(), n);
  // Untouched: each input point of the output is exactly where it was in the scan (the far
  // particles' projection moves merged points only).
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(scan.Points);
  locator->BuildLocator();
  vtkIdType moved = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    if (inserted->GetComponent(i, 0) == 0)
    {
      double x[3];
      double y[3];
      out->GetPoint(i, x);
      scan.Points->GetPoint(locator->FindClosestPoint(x), y);
      moved += x[0] != y[0] || x[1] != y[1] || x[2] != y[2];
    }
  }
  EXPECT_EQ(moved, 0);
}

TEST(IterativeConsolidation, FrozenParticlesStayOnTheirPoints)
{
  Scan scan = MakeScan("sphere", 20000, 0.0);
  const vtkIdType n = scan.Points->GetNumberOfPoints();
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetName("Keep");
  mask->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    scan.Points->GetPoint(i, x);
    mask->SetValue(i, x[2] > 0.5 ? 1 : 0);
  }
  scan.Points->GetPointData()->AddArray(mask);
  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(scan.Points);
  consolidation->SetFrozenArrayName("Keep");
  consolidation->SetMaximumNumberOfIterations(1);
  consolidation->Update();
  vtkPolyData* particles = consolidation->GetOutput(1);
  vtkDataArray* frozen = particles->GetPointData()->GetArray("Frozen");
  ASSERT_NE(frozen, nullptr);
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < particles->GetNumberOfPoints(); ++i)
  {
    if (frozen->GetComponent(i, 0) == 0)
    {
      continue;
    }
    ++count;
    // A frozen particle is still exactly one of the input points it was drawn from.
    double x[3];
    particles->GetPoint(i, x);
    EXPECT_GT(x[2], 0.5);
    bool found = false;
    for (vtkIdType j = 0; j < n && !found; ++j)
    {
      double p[3];
      scan.Points->GetPoint(j, p);
      found = p[0] == x[0] && p[1] == x[1] && p[2] == x[2];
    }
    EXPECT_TRUE(found) << "frozen particle " << i << " moved";
  }
  EXPECT_GT(count, 10);

  consolidation->SetFrozenArrayName("NoSuchArray");
  ErrorCounter errors(consolidation);
  consolidation->Update();
  EXPECT_EQ(errors.Count, 1);
  EXPECT_EQ(consolidation->GetOutput()->GetNumberOfPoints(), 0);
}

// Box outliers must not change the scale: the particles drawn from them are far from any other
// particle, and with the outlier removal off they raise the automatic h (the mean spacing of the
// particles); with it on the isolated points leave P before the draw.
TEST(IterativeConsolidation, OutliersDoNotChangeTheSupportRadius)
{
  auto h = [](double outliers, bool removal)
  {
    const Scan scan = MakeScan("trefoil", 40000, outliers);
    vtkNew<vtkIterativeConsolidation> consolidation;
    consolidation->SetInputData(scan.Points);
    consolidation->SetEnableOutlierRemoval(removal);
    consolidation->SetMaximumNumberOfIterations(1);
    consolidation->SetEnableRepulsion(false);
    consolidation->Update();
    return consolidation->GetComputedSupportRadius();
  };
  const double clean = h(0.0, true);
  const double kept = h(0.02, false);
  const double removed = h(0.02, true);
  std::cout << "h: clean " << clean << ", 2 % outliers kept " << kept << ", removed " << removed
            << "\n";
  ASSERT_GT(clean, 0.0);
  EXPECT_GT(kept, 1.05 * clean) << "the outliers must inflate h when they are not removed";
  EXPECT_NEAR(removed, clean, 0.01 * clean);
}

TEST(IterativeConsolidation, SameOutputForOneAndTwoThreads)
{
  const Scan scan = MakeScan("torus", 10000, 0.01);
  vtkIdType projected = 0;
  vtkIdType openFront = 0;
  auto run = [&](int threads, bool closing)
  {
    vtkPointCloudUtilities::ConfigureThreads(threads);
    vtkNew<vtkIterativeConsolidation> consolidation;
    consolidation->SetInputData(scan.Points);
    consolidation->SetMaximumNumberOfIterations(2);
    consolidation->SetOnlyClosingFills(closing);
    consolidation->Update();
    projected = consolidation->GetNumberOfProjectedParticles();
    openFront = consolidation->GetNumberOfOpenFrontParticles();
    std::vector<double> xyz;
    vtkPolyData* out = consolidation->GetOutput();
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double x[3];
      out->GetPoint(i, x);
      xyz.insert(xyz.end(), x, x + 3);
    }
    return xyz;
  };
  for (const bool closing : { false, true })
  {
    const auto one = run(1, closing);
    const auto two = run(2, closing);
    ASSERT_FALSE(one.empty());
    EXPECT_EQ(one, two) << closing;
    // The far particles' projection and, with OnlyClosingFills, the fronts taken back run on
    // this scan too, so they are covered.
    EXPECT_GT(projected, 0);
    EXPECT_EQ(openFront > 0, closing);
  }
  vtkPointCloudUtilities::ConfigureThreads(0);
}

TEST(IterativeConsolidation, BadInputGivesErrorAndEmptyOutput)
{
  auto check = [](vtkPolyData* input, const char* what)
  {
    vtkNew<vtkIterativeConsolidation> consolidation;
    consolidation->SetInputData(input);
    ErrorCounter errors(consolidation);
    consolidation->Update();
    EXPECT_EQ(errors.Count, 1) << what;
    EXPECT_EQ(consolidation->GetOutput()->GetNumberOfPoints(), 0) << what;
    EXPECT_EQ(consolidation->GetOutput(1)->GetNumberOfPoints(), 0) << what;
  };
  auto cloud = [](vtkIdType n, double value)
  {
    vtkNew<vtkPoints> points;
    for (vtkIdType i = 0; i < n; ++i)
    {
      points->InsertNextPoint(value, value * i, 0.0);
    }
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(points);
    return pd;
  };
  check(cloud(0, 1.0), "empty");
  check(cloud(10, 1.0), "too few points");
  check(cloud(1000, 0.0), "all points identical");
  // Float coordinates of a line leave it by about 1e-7 of its length: not enough for a surface.
  vtkNew<vtkPoints> floats;
  floats->SetDataTypeToFloat();
  for (int i = 0; i < 5000; ++i)
  {
    const double t = 0.000731 * i;
    floats->InsertNextPoint(t, 2.0 * t, 3.0 * t + 0.5);
  }
  vtkNew<vtkPolyData> line;
  line->SetPoints(floats);
  check(line, "collinear points");
  auto nan = MakeScan("sphere", 5000, 0.0).Points;
  nan->GetPoints()->SetPoint(7, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  check(nan, "NaN coordinate");
}

namespace
{
vtkSmartPointer<vtkPolyData> CloudOf(const std::vector<std::array<double, 3>>& xyz)
{
  vtkNew<vtkPoints> points;
  for (const auto& p : xyz)
  {
    points->InsertNextPoint(p.data());
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}
} // namespace

// Input that is no surface at the scale h is named and made no sheet of: a noisy helix (a
// curve) and a ground plane under scattered blobs (vegetation) warn, with the fraction of the
// particles that lie on curves or in scattered volumes, and those particles come out as they
// are, flagged NoSurface (the helix: all of them, within 0.009 of the curve; the blobs: 897 of
// 20,748 output points, with 159 points of the consolidated ground above z = 0.1). A scanned
// surface does not warn and has no flags. The bed's scans of every built-in shape
// (two and four views, box and near outliers) give at most 4 % (docs/JOURNAL.md), the helix
// all of them (1.0), the plane under blobs with half the points 0.36.
TEST(IterativeConsolidation, InputThatIsNoSurfaceIsNamed)
{
  std::vector<std::array<double, 3>> helix, vegetation;
  for (std::uint64_t i = 0; i < 6000; ++i)
  {
    pcc::CounterRandom rng(5, 0, i);
    const double t = 6.0 * M_PI * rng.Uniform();
    helix.push_back({ std::cos(t) + 0.005 * rng.Gaussian(), std::sin(t) + 0.005 * rng.Gaussian(),
      0.1 * t + 0.005 * rng.Gaussian() });
  }
  for (std::uint64_t i = 0; i < 12000; ++i)
  {
    pcc::CounterRandom rng(6, 0, i);
    if (i < 6000)
    {
      vegetation.push_back(
        { 2.0 * rng.Uniform() - 1.0, 2.0 * rng.Uniform() - 1.0, 0.002 * rng.Gaussian() });
    }
    else
    {
      // Four blobs of 1500 points, 0.08 across (standard deviation), 0.3-0.6 above the ground.
      const double centre[4][3] = { { -0.5, -0.5, 0.3 }, { 0.5, -0.4, 0.5 }, { -0.4, 0.5, 0.6 },
        { 0.4, 0.4, 0.4 } };
      const double* c = centre[(i - 6000) / 1500];
      vegetation.push_back({ c[0] + 0.08 * rng.Gaussian(), c[1] + 0.08 * rng.Gaussian(),
        c[2] + 0.08 * rng.Gaussian() });
    }
  }
  struct Case
  {
    const char* Name;
    vtkSmartPointer<vtkPolyData> Points;
    double Least, Most;
  };
  const Case cases[] = { { "helix", CloudOf(helix), 0.9, 1.0 },
    { "vegetation", CloudOf(vegetation), 0.25, 0.5 },
    { "sphere scan", MakeScan("sphere", 20000, 0.02).Points, 0.0, 0.05 } };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.Name);
    vtkNew<vtkIterativeConsolidation> consolidation;
    consolidation->SetInputData(c.Points);
    consolidation->SetMaximumNumberOfIterations(1);
    consolidation->EnableRepulsionOff();
    ErrorCounter errors(consolidation);
    ErrorCounter warnings(consolidation, vtkCommand::WarningEvent);
    consolidation->Update();
    EXPECT_EQ(errors.Count, 0);
    std::cout << c.Name << ": non-surface fraction " << consolidation->GetNonSurfaceFraction()
              << "\n";
    EXPECT_GE(consolidation->GetNonSurfaceFraction(), c.Least);
    EXPECT_LE(consolidation->GetNonSurfaceFraction(), c.Most);
    EXPECT_EQ(warnings.Count, c.Least > 0.0 ? 1 : 0);
    vtkPolyData* out = consolidation->GetOutput();
    vtkDataArray* flags = out->GetPointData()->GetArray("NoSurface");
    vtkIdType flagged = 0, high = 0, highSurface = 0;
    double farthest = 0.0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double x[3];
      out->GetPoint(i, x);
      const bool none = flags && flags->GetComponent(i, 0) != 0.0;
      flagged += none;
      high += x[2] > 0.1;
      highSurface += !none && x[2] > 0.1;
      if (c.Points == cases[0].Points)
      {
        // Distance to the helix, over its points 0.001 apart in t.
        double best = std::numeric_limits<double>::infinity();
        for (int k = 0; k <= 18850; ++k)
        {
          const double t = 0.001 * k;
          best = std::min(best, std::hypot(x[0] - std::cos(t), x[1] - std::sin(t), x[2] - 0.1 * t));
        }
        farthest = std::max(farthest, best);
      }
    }
    std::cout << c.Name << ": " << out->GetNumberOfPoints() << " points out, " << flagged
              << " flagged NoSurface, " << high << " above z = 0.1 (" << highSurface
              << " of them not flagged), farthest from the helix " << farthest << "\n";
    if (c.Points == cases[0].Points)
    {
      // No surface at all: the particles come out as they are, on the curve (noise 0.005).
      EXPECT_EQ(flagged, out->GetNumberOfPoints());
      EXPECT_EQ(consolidation->GetNumberOfIterationsRun(), 0);
      EXPECT_LE(out->GetNumberOfPoints(), 6000 / 4);
      EXPECT_LE(farthest, 0.02);
    }
    else if (c.Points == cases[1].Points)
    {
      // The ground is consolidated; the blobs come out as their particles, with no sheet
      // through them.
      EXPECT_GT(flagged, 500);
      EXPECT_GE(out->GetNumberOfPoints() - flagged, 6000);
      EXPECT_LE(highSurface, out->GetNumberOfPoints() / 50);
    }
    else
    {
      EXPECT_EQ(flags, nullptr);
    }
  }

  // A small surface (a 60-point plane: 12 particles, fewer than the classification's 16
  // neighbours) is consolidated as before, with no flags.
  std::vector<std::array<double, 3>> plane;
  for (int i = 0; i < 60; ++i)
  {
    plane.push_back({ 0.1 * (i % 10), 0.1 * (i / 10), 0.0 });
  }
  vtkNew<vtkIterativeConsolidation> small;
  small->SetInputData(CloudOf(plane));
  small->SetMaximumNumberOfIterations(1);
  small->Update();
  EXPECT_GE(small->GetNumberOfIterationsRun(), 1);
  EXPECT_GT(small->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(small->GetOutput()->GetPointData()->GetArray("NoSurface"), nullptr);
}

// A terrain tile seen from four sides 45 degrees above, 2 % outliers: a surface whose border is
// real (nothing lies past it). The target for the border growth is 0.5 % of D: measured
// 0.16 % here (60k points, h = 0.148), 2.36 % before the rims were held at the data's edge (the
// particles held there by the stray outliers that lie near the border and survive the outlier
// removal, and the repulsion's push; docs/JOURNAL.md). Before the growth was bounded by the data,
// borders ran away (2.5-3.5 x the area on real height fields).
TEST(IterativeConsolidation, TerrainTile)
{
  const Scan scan = MakeScan("terrain", 60000, 0.02, 0.0, 4, 45.0);
  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(scan.Points);
  ErrorCounter warnings(consolidation, vtkCommand::WarningEvent);
  const auto q = RunAndEvaluate(consolidation, scan);
  Print("terrain  ", q);
  std::cout << "border growth " << 100 * q->GetBorderGrowth() << " % of D, h "
            << consolidation->GetComputedSupportRadius() << "\n";
  EXPECT_EQ(warnings.Count, 0);
  EXPECT_LE(q->GetOutlierResidue(), 0.001);
  EXPECT_LE(q->GetAccuracyMean(), 0.0005);
  EXPECT_GE(q->GetCompleteness(1), 0.97);
  EXPECT_LE(q->GetBorderGrowth(), 0.005);
  EXPECT_EQ(q->GetNumberOfPieces(), 1);
}

// The feet from four views 20 degrees above, 2 % outliers: the arch of the crotch faces down,
// and no view sees it. Its fill closes (the fronts meet), and the passes leave it near the arch;
// the wide quadric of the far projection (4h) spans the arch and the legs' inner walls, fits them
// with a residual of 0.09-0.16 h, and would carry the fill 0.02-0.03 below the arch (1-1.5 % of
// D). A fit that loose moves nothing (FarResidual). Measured (seed 3): residue 0.001 %, accuracy
// mean 0.037 %, hole fill 77.5 %; with every fit's move kept 0.195 %, 0.037 %, 69.1 %.
TEST(IterativeConsolidation, TheArchNoViewSawIsClosedOnIt)
{
  const Scan scan = MakeScan("feet", 200000, 0.02, 0.0, 4, 20.0);
  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(scan.Points);
  const auto q = RunAndEvaluate(consolidation, scan);
  Print("feet     ", q);
  std::cout << "far particles projected " << consolidation->GetNumberOfProjectedParticles()
            << ", h " << consolidation->GetComputedSupportRadius() << "\n";
  EXPECT_LE(q->GetOutlierResidue(), 0.0005);
  EXPECT_LE(q->GetAccuracyMean(), 0.0005);
  EXPECT_GE(q->GetHoleFill(), 0.7);
}

// Five separate pieces 0.03, 0.05, 0.08 and 0.12 apart, seen from four sides 20 degrees above,
// 2 % outliers, 200k points (h = 0.064): on this scan and draw the gaps from 0.05 (0.8 h) up stay
// open, so the output has at least four pieces; the gap of 0.03 (0.47 h) is bridged, as it is
// without the repulsion (the fits of one h span both walls). Measured: 4 pieces, residue 0.007 %.
// Other particle draws of another scan give 3-5 pieces (docs/JOURNAL.md): the fills of the unseen
// walls and undersides are unstable, which this test would show first.
TEST(IterativeConsolidation, PiecesStayApart)
{
  const Scan scan = MakeScan("pieces", 200000, 0.02, 0.0, 4, 20.0);
  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(scan.Points);
  const auto q = RunAndEvaluate(consolidation, scan);
  Print("pieces   ", q);
  std::cout << "pieces " << q->GetNumberOfPieces() << " (reference "
            << q->GetNumberOfReferencePieces() << "), h "
            << consolidation->GetComputedSupportRadius() << "\n";
  EXPECT_EQ(q->GetNumberOfReferencePieces(), 5);
  EXPECT_GE(q->GetNumberOfPieces(), 4);
  EXPECT_LE(q->GetNumberOfPieces(), 5);
}
