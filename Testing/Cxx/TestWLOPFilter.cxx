// WLOP: the kernel on hand-computed configurations, and vtkWLOPFilter on clouds with a known
// answer (a noisy sphere, a plane with a density gradient), its masks, determinism and bad input.
#include "TestHelpers.h"
#include "vtkWLOPFilter.h"

#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnsignedCharArray.h"

#include "Kernels/Random.h"
#include "Kernels/Statistics.h"
#include "Kernels/WLOP.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

using pcc::testing::ErrorCounter;

namespace
{

vtkSmartPointer<vtkPolyData> Cloud(const std::vector<double>& xyz)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(xyz.size() / 3));
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    points->SetPoint(i, &xyz[3 * i]);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  vtkPointCloudUtilities::GenerateVertexCells(pd);
  return pd;
}

// n points on the unit sphere (uniform directions) with Gaussian radial noise sigma.
vtkSmartPointer<vtkPolyData> NoisySphere(vtkIdType n, double sigma, std::uint64_t seed)
{
  std::vector<double> xyz(3 * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    pcc::CounterRandom random(seed, 0, static_cast<std::uint64_t>(i));
    double d[3];
    double norm = 0.0;
    do
    {
      for (double& c : d)
      {
        c = random.Gaussian();
      }
      norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    } while (norm < 1e-6);
    const double r = 1.0 + sigma * random.Gaussian();
    for (int c = 0; c < 3; ++c)
    {
      xyz[3 * i + c] = r * d[c] / norm;
    }
  }
  return Cloud(xyz);
}

// n points on the unit square z = 0 with density proportional to 1 + 9x (10:1 from x = 1 to 0).
vtkSmartPointer<vtkPolyData> GradientPlane(vtkIdType n, std::uint64_t seed)
{
  std::vector<double> xyz(3 * n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    pcc::CounterRandom random(seed, 0, static_cast<std::uint64_t>(i));
    // Inverse of the CDF (x + 4.5 x^2) / 5.5.
    const double u = random.Uniform();
    xyz[3 * i] = (-1.0 + std::sqrt(1.0 + 99.0 * u)) / 9.0;
    xyz[3 * i + 1] = random.Uniform();
    xyz[3 * i + 2] = 0.0;
  }
  return Cloud(xyz);
}

// Nearest-neighbour distances of the points of `pd` for which `keep(x)` holds.
template<typename Keep>
std::vector<double> NearestDistances(vtkPolyData* pd, Keep keep)
{
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(pd);
  locator->BuildLocator();
  vtkNew<vtkIdList> ids;
  std::vector<double> distances;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double x[3];
    pd->GetPoint(i, x);
    if (!keep(x))
    {
      continue;
    }
    locator->FindClosestNPoints(2, x, ids);
    const vtkIdType other = ids->GetId(0) == i ? ids->GetId(1) : ids->GetId(0);
    double y[3];
    pd->GetPoint(other, y);
    distances.push_back(std::sqrt(vtkMath::Distance2BetweenPoints(x, y)));
  }
  return distances;
}

double MeanRadialError(vtkPolyData* pd)
{
  std::vector<double> errors;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double x[3];
    pd->GetPoint(i, x);
    errors.push_back(std::abs(vtkMath::Norm(x) - 1.0));
  }
  return pcc::Mean(errors);
}

// --- Kernel -------------------------------------------------------------------------------

TEST(WLOPKernel, Theta)
{
  EXPECT_EQ(pcc::WLOPTheta(0.0, 2.0), 1.0);
  EXPECT_NEAR(pcc::WLOPTheta(1.0, 2.0), std::exp(-4.0), 1e-13 * std::exp(-4.0));
  EXPECT_NEAR(pcc::WLOPTheta(2.0, 2.0), std::exp(-16.0), 1e-13 * std::exp(-16.0));
  EXPECT_NEAR(pcc::WLOPTheta(0.25, 1.0), std::exp(-1.0), 1e-13 * std::exp(-1.0));
}

TEST(WLOPKernel, DensitySkipsSelfAndFarPoints)
{
  // Points on the x axis at 0, 0.5, 0.7, 0.75 (exactly at the cut-off 3h/4: left out) and 2;
  // h = 1.
  const std::vector<double> p = { 0, 0, 0, 0.5, 0, 0, 0.7, 0, 0, 0.75, 0, 0, 2, 0, 0 };
  const std::vector<int> all = { 0, 1, 2, 3, 4 };
  EXPECT_DOUBLE_EQ(pcc::WLOPCutoff(1.0), 0.75);
  EXPECT_NEAR(pcc::WLOPDensity(&p[0], 0, pcc::Neighbors(p.data(), all.data(), all.size()), 1.0),
    1.0 + std::exp(-4.0) + std::exp(-16.0 * 0.49), 1e-14);
  EXPECT_NEAR(pcc::WLOPDensity(&p[3], 1, pcc::Neighbors(p.data(), all.data(), all.size()), 1.0),
    1.0 + std::exp(-4.0) + std::exp(-16.0 * 0.04) + std::exp(-1.0), 1e-14);
  // The point at 2 has no neighbour within the cut-off.
  EXPECT_DOUBLE_EQ(
    pcc::WLOPDensity(&p[12], 4, pcc::Neighbors(p.data(), all.data(), all.size()), 1.0), 1.0);
}

TEST(WLOPKernel, OneUpdateByHand)
{
  // Particle at the origin, h = 1, mu = 0.45.
  // Points (0.5, 0, 0) with v = 1 and (0, 0.5, 0) with v = 2 (same theta and r: weights 1 and
  // 1/2, attraction (2/3, 1/3) of the way), and (0, 2, 0), outside h.
  const std::vector<double> points = { 0.5, 0, 0, 0, 0.5, 0, 0, 2, 0 };
  const std::vector<double> v = { 1.0, 2.0, 1.0 };
  const std::vector<int> pointIds = { 0, 1, 2 };
  // Particles: 0 = the one updated (skipped as self), 1 at (0, 0, 0.25) with w = 1, 2 at
  // (0, 0, -0.5) with w = 3, 3 on top of particle 0 (no direction: skipped), 4 at (0, 0, 5)
  // outside h.
  const std::vector<double> particles = { 0, 0, 0, 0, 0, 0.25, 0, 0, -0.5, 0, 0, 0, 0, 0, 5 };
  const std::vector<double> w = { 7.0, 1.0, 3.0, 5.0, 1.0 };
  const std::vector<int> particleIds = { 0, 1, 2, 3, 4 };
  const double x[3] = { 0.0, 0.0, 0.0 };
  double y[3];
  ASSERT_TRUE(pcc::WLOPUpdate(x, 0, pcc::Neighbors(points.data(), pointIds.data(), pointIds.size()),
    v.data(), pcc::Neighbors(particles.data(), particleIds.data(), particleIds.size()), w.data(),
    1.0, 0.45, y));
  // Repulsion weights w theta / r: 1 e^-1 / 0.25 = 4/e and 3 e^-4 / 0.5 = 6 e^-4, directions
  // (x - x_q) = (0, 0, -0.25) and (0, 0, 0.5).
  const double a = 4.0 * std::exp(-1.0);
  const double b = 6.0 * std::exp(-4.0);
  const double repulsion = (a * -0.25 + b * 0.5) / (a + b);
  EXPECT_NEAR(y[0], 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(y[1], 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(y[2], 0.45 * repulsion, 1e-15);

  // Without densities (v = 1 everywhere) the two points pull equally.
  ASSERT_TRUE(pcc::WLOPUpdate(x, 0, pcc::Neighbors(points.data(), pointIds.data(), pointIds.size()),
    nullptr, pcc::Neighbors(particles.data(), particleIds.data(), particleIds.size()), w.data(),
    1.0, 0.0, y));
  EXPECT_NEAR(y[0], 0.25, 1e-15);
  EXPECT_NEAR(y[1], 0.25, 1e-15);
  EXPECT_EQ(y[2], 0.0);
}

TEST(WLOPKernel, CoincidentAndIsolatedParticles)
{
  // A point exactly on the particle: finite, and it dominates the attraction.
  const std::vector<double> points = { 0, 0, 0, 0.5, 0, 0 };
  const std::vector<int> ids = { 0, 1 };
  const std::vector<double> particles = { 0, 0, 0 };
  const std::vector<double> w = { 1.0 };
  const std::vector<int> self = { 0 };
  const double x[3] = { 0.0, 0.0, 0.0 };
  double y[3];
  ASSERT_TRUE(pcc::WLOPUpdate(x, 0, pcc::Neighbors(points.data(), ids.data(), ids.size()), nullptr,
    pcc::Neighbors(particles.data(), self.data(), self.size()), w.data(), 1.0, 0.45, y));
  for (double c : y)
  {
    EXPECT_TRUE(std::isfinite(c));
  }
  EXPECT_LT(y[0], 1e-6);
  EXPECT_GE(y[0], 0.0);

  // No input point within h: the particle stays.
  const double far[3] = { 10.0, 0.0, 0.0 };
  EXPECT_FALSE(pcc::WLOPUpdate(far, 0, pcc::Neighbors(points.data(), ids.data(), ids.size()),
    nullptr, pcc::Neighbors(particles.data(), self.data(), self.size()), w.data(), 1.0, 0.45, y));
  EXPECT_EQ(y[0], 10.0);
  EXPECT_EQ(y[1], 0.0);
  EXPECT_EQ(y[2], 0.0);
}

// --- Filter -------------------------------------------------------------------------------

TEST(WLOPFilter, NoisySphereBecomesAccurateAndUniform)
{
  vtkSmartPointer<vtkPolyData> sphere = NoisySphere(50000, 0.01, 7);
  vtkNew<vtkWLOPFilter> wlop;
  wlop->SetInputData(sphere);
  wlop->Update();
  vtkPolyData* out = wlop->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 2500);
  EXPECT_EQ(out->GetNumberOfVerts(), 2500);
  EXPECT_EQ(out->GetPoints()->GetDataType(), VTK_DOUBLE);
  auto* alive = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("Alive"));
  ASSERT_NE(alive, nullptr);
  EXPECT_EQ(out->GetPointData()->GetNumberOfArrays(), 1);

  const double inputError = MeanRadialError(sphere);
  const double outputError = MeanRadialError(out);
  const auto all = [](const double*) { return true; };
  const double inputCV = pcc::CoefficientOfVariation(NearestDistances(sphere, all));
  const double outputCV = pcc::CoefficientOfVariation(NearestDistances(out, all));
  std::cout << "sphere: mean |r - 1| input " << inputError << ", particles " << outputError
            << "; NN CV input " << inputCV << ", particles " << outputCV << "; h "
            << wlop->GetComputedSupportRadius() << ", Lavg " << wlop->GetComputedAverageSpacing()
            << ", iterations " << wlop->GetNumberOfIterationsRun() << ", last move "
            << wlop->GetFinalMaximumMove() << "\n";
  // Measured 0.235 x the input's error, CV 0.108 (docs/ALGORITHM.md).
  EXPECT_LT(outputError, inputError / 3.0);
  EXPECT_LT(outputCV, 0.15);
  EXPECT_NEAR(wlop->GetComputedSupportRadius(), 2.0 * wlop->GetComputedAverageSpacing(), 1e-15);
  EXPECT_GT(wlop->GetNumberOfIterationsRun(), 0);
  EXPECT_LE(wlop->GetNumberOfIterationsRun(), 20);

  // Without the final projection the last repulsion leaves the particles off the surface by up
  // to mu x their height over their neighbours (measured 0.46 x the input's error).
  wlop->FinalProjectionOff();
  wlop->Update();
  const double unprojectedError = MeanRadialError(wlop->GetOutput());
  std::cout << "sphere, no final projection: mean |r - 1| particles " << unprojectedError << "\n";
  EXPECT_GT(unprojectedError, 1.5 * outputError);
}

TEST(WLOPFilter, DensityGradientPlaneBecomesUniform)
{
  vtkSmartPointer<vtkPolyData> plane = GradientPlane(50000, 3);
  vtkNew<vtkWLOPFilter> wlop;
  wlop->SetInputData(plane);
  wlop->CompensateDrawDensityOn();
  wlop->Update();
  vtkPolyData* out = wlop->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 2500);
  const double h = wlop->GetComputedSupportRadius();
  // Away from the border of the square (where the particles have neighbours on one side only).
  const auto interior = [h](const double* x)
  { return x[0] > h && x[0] < 1.0 - h && x[1] > h && x[1] < 1.0 - h; };
  const double inputCV = pcc::CoefficientOfVariation(NearestDistances(plane, interior));
  const double outputCV = pcc::CoefficientOfVariation(NearestDistances(out, interior));
  const auto all = [](const double*) { return true; };
  const double outputAllCV = pcc::CoefficientOfVariation(NearestDistances(out, all));
  std::cout << "plane: NN CV interior input " << inputCV << ", particles " << outputCV
            << " (all particles " << outputAllCV << "); h " << h << ", iterations "
            << wlop->GetNumberOfIterationsRun() << "\n";
  // Measured 0.109 (input 0.585).
  EXPECT_LT(outputCV, 0.15);
  EXPECT_GT(inputCV, 3.0 * outputCV);

  // A uniform draw inherits the 10:1 gradient and WLOP, moving each particle by a fraction of
  // the spacing per iteration, does not carry the particles across the square in 20 iterations
  // (measured 0.225).
  wlop->CompensateDrawDensityOff();
  wlop->Update();
  const double uniformDrawCV =
    pcc::CoefficientOfVariation(NearestDistances(wlop->GetOutput(), interior));
  std::cout << "plane, uniform draw: NN CV interior particles " << uniformDrawCV << "\n";
  EXPECT_GT(uniformDrawCV, 1.5 * outputCV);
}

TEST(WLOPFilter, DeadAndFrozenParticlesKeepTheirCoordinates)
{
  vtkSmartPointer<vtkPolyData> sphere = NoisySphere(10000, 0.01, 11);
  // Initial particles: every 10th input point; Alive = 0 for i % 3 == 1, Frozen = 1 for
  // i % 5 == 2.
  std::vector<double> xyz;
  for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); i += 10)
  {
    double x[3];
    sphere->GetPoint(i, x);
    xyz.insert(xyz.end(), x, x + 3);
  }
  vtkSmartPointer<vtkPolyData> initial = Cloud(xyz);
  const vtkIdType n = initial->GetNumberOfPoints();
  vtkNew<vtkUnsignedCharArray> alive;
  alive->SetName("Alive");
  vtkNew<vtkUnsignedCharArray> frozen;
  frozen->SetName("Frozen");
  for (vtkIdType i = 0; i < n; ++i)
  {
    alive->InsertNextValue(i % 3 == 1 ? 0 : 1);
    frozen->InsertNextValue(i % 5 == 2 ? 1 : 0);
  }
  initial->GetPointData()->AddArray(alive);
  initial->GetPointData()->AddArray(frozen);

  vtkNew<vtkWLOPFilter> wlop;
  wlop->SetInputData(sphere);
  wlop->SetParticlesData(initial);
  wlop->Update();
  vtkPolyData* out = wlop->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), n);
  auto* outAlive = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("Alive"));
  auto* outFrozen = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("Frozen"));
  ASSERT_NE(outAlive, nullptr);
  ASSERT_NE(outFrozen, nullptr);
  int kept = 0;
  int moved = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double before[3];
    double after[3];
    initial->GetPoint(i, before);
    out->GetPoint(i, after);
    EXPECT_EQ(outAlive->GetValue(i), alive->GetValue(i));
    EXPECT_EQ(outFrozen->GetValue(i), frozen->GetValue(i));
    const bool still = before[0] == after[0] && before[1] == after[1] && before[2] == after[2];
    if (alive->GetValue(i) == 0 || frozen->GetValue(i) == 1)
    {
      EXPECT_TRUE(still) << i;
      ++kept;
    }
    else
    {
      moved += still ? 0 : 1;
    }
  }
  const int free = static_cast<int>(n) - kept;
  EXPECT_GT(kept, 0);
  EXPECT_EQ(moved, free) << "every free particle moves";
}

TEST(WLOPFilter, FrozenInputIsCarriedToDrawnParticles)
{
  vtkSmartPointer<vtkPolyData> sphere = NoisySphere(20000, 0.01, 5);
  vtkNew<vtkUnsignedCharArray> frozen;
  frozen->SetName("Frozen");
  for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
  {
    double x[3];
    sphere->GetPoint(i, x);
    frozen->InsertNextValue(x[2] > 0.5 ? 1 : 0);
  }
  sphere->GetPointData()->AddArray(frozen);
  vtkNew<vtkWLOPFilter> wlop;
  wlop->SetInputData(sphere);
  wlop->Update();
  vtkPolyData* out = wlop->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 1000);
  auto* outFrozen = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("Frozen"));
  ASSERT_NE(outFrozen, nullptr);
  // A frozen particle still sits on an input point with z > 0.5 (exact coordinates); free ones
  // below z = 0.5 have moved off their input point.
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(sphere);
  locator->BuildLocator();
  int frozenCount = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    double p[3];
    sphere->GetPoint(locator->FindClosestPoint(x), p);
    const bool onInput = p[0] == x[0] && p[1] == x[1] && p[2] == x[2];
    if (outFrozen->GetValue(i))
    {
      ++frozenCount;
      EXPECT_TRUE(onInput) << i;
      EXPECT_GT(x[2], 0.5) << i;
    }
    else if (x[2] < 0.4)
    {
      EXPECT_FALSE(onInput) << i;
    }
  }
  EXPECT_GT(frozenCount, 100);
}

// The filter walks its locator's buckets instead of querying id lists: one iteration must equal
// the kernel run over every point and particle (the kernel applies the cut-off itself), on a
// lattice whose points lie on bucket faces and on a noisy sphere.
TEST(WLOPFilter, BucketWalkEqualsBruteForce)
{
  std::vector<double> lattice;
  for (int i = 0; i < 40; ++i)
  {
    for (int j = 0; j < 40; ++j)
    {
      lattice.insert(lattice.end(), { 0.025 * i, 0.025 * j, 0.0125 * ((i + j) % 3) });
    }
  }
  auto check = [](vtkPolyData* cloud, double h)
  {
    const vtkIdType n = cloud->GetNumberOfPoints();
    std::vector<double> p(3 * n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      cloud->GetPoint(i, &p[3 * i]);
    }
    std::vector<double> x;
    for (vtkIdType i = 0; i < n; i += 7)
    {
      x.insert(x.end(), &p[3 * i], &p[3 * i] + 3);
    }
    const vtkIdType m = static_cast<vtkIdType>(x.size() / 3);
    vtkNew<vtkWLOPFilter> wlop;
    wlop->SetInputData(cloud);
    wlop->SetParticlesData(Cloud(x));
    wlop->SetSupportRadius(h);
    wlop->SetNumberOfIterations(1);
    wlop->FinalProjectionOff();
    wlop->Update();
    ASSERT_EQ(wlop->GetOutput()->GetNumberOfPoints(), m);

    std::vector<vtkIdType> all(static_cast<std::size_t>(std::max(n, m)));
    std::iota(all.begin(), all.end(), 0);
    std::vector<double> v(n);
    for (vtkIdType j = 0; j < n; ++j)
    {
      v[j] = pcc::WLOPDensity(&p[3 * j], j, pcc::Neighbors(p.data(), all.data(), n), h);
    }
    std::vector<double> w(m);
    for (vtkIdType q = 0; q < m; ++q)
    {
      w[q] = pcc::WLOPDensity(&x[3 * q], q, pcc::Neighbors(x.data(), all.data(), m), h);
    }
    double worst = 0.0;
    for (vtkIdType i = 0; i < m; ++i)
    {
      double expected[3];
      pcc::WLOPUpdate(&x[3 * i], i, pcc::Neighbors(p.data(), all.data(), n), v.data(),
        pcc::Neighbors(x.data(), all.data(), m), w.data(), h, 0.45, expected);
      double got[3];
      wlop->GetOutput()->GetPoint(i, got);
      worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(got, expected)));
    }
    EXPECT_LT(worst, 1e-12 * h);
  };
  check(Cloud(lattice), 0.2);
  check(NoisySphere(3000, 0.01, 2), 0.3);
}

// The input density weighs each pair once (pcc::WLOPDensities): it must equal the walk of every
// point to the bit, for any split of the sorted points into ranges, on the lattice with points
// on bucket faces, exact duplicates (distance 0) and a noisy sphere.
TEST(WLOPKernel, PairwiseDensitiesEqualTheWalksToTheBit)
{
  std::vector<double> lattice;
  for (int i = 0; i < 40; ++i)
  {
    for (int j = 0; j < 40; ++j)
    {
      lattice.insert(lattice.end(), { 0.025 * i, 0.025 * j, 0.0125 * ((i + j) % 3) });
    }
  }
  for (int i = 0; i < 50; ++i)
  {
    lattice.insert(lattice.end(), &lattice[3 * (31 * i)], &lattice[3 * (31 * i)] + 3);
  }
  std::vector<double> sphere;
  vtkSmartPointer<vtkPolyData> noisy = NoisySphere(3000, 0.01, 2);
  for (vtkIdType i = 0; i < noisy->GetNumberOfPoints(); ++i)
  {
    double x[3];
    noisy->GetPoint(i, x);
    sphere.insert(sphere.end(), x, x + 3);
  }
  int compared = 0;
  for (const auto& [xyz, h] : { std::make_pair(lattice, 0.2), std::make_pair(sphere, 0.3) })
  {
    const pcc::BucketedPoints grid =
      vtkPointCloudUtilities::BucketPoints(xyz, 0.25 * pcc::WLOPCutoff(h));
    const std::int64_t n = static_cast<std::int64_t>(grid.Ids.size());
    std::vector<double> walked(n);
    for (std::int64_t s = 0; s < n; ++s)
    {
      const double* p = &grid.Coordinates[3 * s];
      walked[s] = pcc::WLOPDensity(p, s, grid.Near(p, pcc::WLOPCutoff(h)), h);
    }
    for (std::int64_t ranges : { 1, 3, 7 })
    {
      std::vector<double> paired(n, -1.0);
      for (std::int64_t r = 0; r < ranges; ++r)
      {
        pcc::WLOPDensities(grid, h, r * n / ranges, (r + 1) * n / ranges, paired.data());
      }
      for (std::int64_t s = 0; s < n; ++s)
      {
        ASSERT_EQ(paired[s], walked[s]) << "point " << s << " of " << n << ", " << ranges;
        ++compared;
      }
    }
    // Neighbours within the cut-off, so that the pairs were summed at all.
    EXPECT_GT(*std::max_element(walked.begin(), walked.end()), 5.0);
  }
  EXPECT_EQ(compared, 3 * (1650 + 3000));
}

TEST(WLOPFilter, SameOutputForOneAndTwoThreads)
{
  vtkSmartPointer<vtkPolyData> sphere = NoisySphere(20000, 0.01, 9);
  std::vector<std::vector<double>> results;
  for (int threads : { 1, 2 })
  {
    vtkSMPTools::Initialize(threads);
    vtkNew<vtkWLOPFilter> wlop;
    wlop->SetInputData(sphere);
    wlop->SetConvergenceTolerance(0.0);
    wlop->SetNumberOfIterations(5);
    wlop->Update();
    vtkDoubleArray* data = vtkDoubleArray::SafeDownCast(wlop->GetOutput()->GetPoints()->GetData());
    ASSERT_NE(data, nullptr);
    results.emplace_back(data->GetPointer(0), data->GetPointer(0) + 3 * data->GetNumberOfTuples());
  }
  vtkPointCloudUtilities::ConfigureThreads(0);
  ASSERT_EQ(results[0].size(), 3u * 1000u);
  EXPECT_EQ(results[0], results[1]);
}

TEST(WLOPFilter, BadInputGivesErrorAndEmptyOutput)
{
  vtkNew<vtkWLOPFilter> wlop;
  ErrorCounter errors(wlop);
  int expected = 0;
  const auto check = [&](vtkPolyData* input, const char* what)
  {
    wlop->SetInputData(input);
    wlop->Update();
    EXPECT_EQ(errors.Count, ++expected) << what;
    EXPECT_EQ(wlop->GetOutput()->GetNumberOfPoints(), 0) << what;
  };

  vtkNew<vtkPolyData> empty;
  check(empty, "empty");
  check(Cloud({ 1, 2, 3 }), "one point");

  const double nan = std::numeric_limits<double>::quiet_NaN();
  check(Cloud({ 0, 0, 0, 1, 0, 0, nan, 0, 0, 0, 1, 0 }), "NaN");

  std::vector<double> same;
  for (int i = 0; i < 200000; ++i)
  {
    same.insert(same.end(), { 0.5, -1.0, 2.0 });
  }
  // Refused before any neighbour search (a quadratic search would run into ctest's timeout).
  check(Cloud(same), "identical points");

  // 5 % of 9 points rounds to 0 particles.
  check(Cloud({ 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0, 0, 2, 0, 1, 2, 0, 2, 2, 0 }),
    "no particle");

  // Empty initial particles.
  wlop->SetParticlesData(empty);
  check(NoisySphere(100, 0.01, 1), "empty particles");
}

} // namespace
