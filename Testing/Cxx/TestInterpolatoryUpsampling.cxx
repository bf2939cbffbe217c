// Up-sampling: the one-ring kernel on lattices with a known ring, and vtkInterpolatoryUpsampling
// on particles with a known surface (a Fibonacci sphere, planes), its spacing guarantees, the
// point counts the stopping rule predicts, the adaptive mode, determinism and bad input.
#include "TestHelpers.h"
#include "vtkInterpolatoryUpsampling.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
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

#include "Kernels/BucketedPoints.h"
#include "Kernels/OneRing.h"
#include "Kernels/Random.h"
#include "Kernels/Statistics.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <utility>
#include <vector>

using pcc::testing::ErrorCounter;

namespace
{

// Oriented points: double coordinates, float "Normals" set as the active normals.
vtkSmartPointer<vtkPolyData> Oriented(
  const std::vector<double>& xyz, const std::vector<double>& nrm)
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, &xyz[3 * i]);
    normals->SetTuple(i, &nrm[3 * i]);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->GetPointData()->SetNormals(normals);
  vtkPointCloudUtilities::GenerateVertexCells(pd);
  return pd;
}

// n quasi-uniform points on the unit sphere (the Fibonacci spiral), with their exact normals.
vtkSmartPointer<vtkPolyData> FibonacciSphere(vtkIdType n)
{
  std::vector<double> xyz(3 * n);
  const double golden = vtkMath::Pi() * (3.0 - std::sqrt(5.0));
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double r = std::sqrt(1.0 - z * z);
    xyz[3 * i] = r * std::cos(golden * i);
    xyz[3 * i + 1] = r * std::sin(golden * i);
    xyz[3 * i + 2] = z;
  }
  return Oriented(xyz, xyz);
}

// The spacing of a hexagonal packing of `count` points over `area`: area = count sqrt(3)/2 s^2.
double HexagonalSpacing(double area, double count)
{
  return std::sqrt(2.0 * area / (std::sqrt(3.0) * count));
}

// A rows x columns triangular lattice of spacing s in the plane through o spanned by the unit
// vectors u, v, each point moved by a uniform jitter of up to `jitter` x s in u and v; normals
// u x v.
vtkSmartPointer<vtkPolyData> LatticePatch(int rows, int columns, double s, double jitter,
  const Eigen::Vector3d& o, const Eigen::Vector3d& u, const Eigen::Vector3d& v, std::uint64_t seed)
{
  const Eigen::Vector3d m = u.cross(v);
  std::vector<double> xyz;
  std::vector<double> nrm;
  for (int r = 0; r < rows; ++r)
  {
    for (int c = 0; c < columns; ++c)
    {
      pcc::CounterRandom random(seed, 0, static_cast<std::uint64_t>(r * columns + c));
      const double a = (c + 0.5 * (r % 2) + jitter * random.Uniform(-1.0, 1.0)) * s;
      const double b = (r * std::sqrt(3.0) / 2.0 + jitter * random.Uniform(-1.0, 1.0)) * s;
      const Eigen::Vector3d x = o + a * u + b * v;
      xyz.insert(xyz.end(), { x[0], x[1], x[2] });
      nrm.insert(nrm.end(), { m[0], m[1], m[2] });
    }
  }
  return Oriented(xyz, nrm);
}

// Distance of every point of `pd` to the nearest other point of `pd`.
std::vector<double> NearestDistances(vtkPolyData* pd)
{
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(pd);
  locator->BuildLocator();
  vtkNew<vtkIdList> ids;
  std::vector<double> distances(static_cast<std::size_t>(pd->GetNumberOfPoints()));
  vtkPointCloudUtilities::ComputeNearestOtherDistances(
    pd, locator, ids, 0, pd->GetNumberOfPoints(), distances.data());
  return distances;
}

vtkSmartPointer<vtkPolyData> Upsample(vtkInterpolatoryUpsampling* filter, vtkPolyData* input)
{
  filter->SetInputData(input);
  filter->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(filter->GetOutput());
  return out;
}

// Counts the WarningEvents of one VTK object (which also keeps them off the console).
struct WarningCounter
{
  int Count = 0;
  vtkNew<vtkCallbackCommand> Command;
  explicit WarningCounter(vtkObject* observed)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* self, void*)
      { ++static_cast<WarningCounter*>(self)->Count; });
    observed->AddObserver(vtkCommand::WarningEvent, this->Command);
  }
};

// --- Kernel: OneRing ----------------------------------------------------------------------

// The triangular lattice of spacing 1 about the origin (the origin included, at id 0), in the
// plane z = 0 or, after `rotation`, in any plane; xyz triples and normals.
struct Lattice
{
  std::vector<double> Points;
  std::vector<double> Normals;
  std::vector<std::int64_t> Ids;
  Lattice(bool halfPlane, const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity())
  {
    const Eigen::Vector3d m = rotation * Eigen::Vector3d::UnitZ();
    this->Add(Eigen::Vector3d::Zero(), m);
    for (int j = -3; j <= 3; ++j)
    {
      for (int i = -3; i <= 3; ++i)
      {
        if ((i == 0 && j == 0) || (halfPlane && j < 0))
        {
          continue;
        }
        this->Add(rotation * Eigen::Vector3d(i + 0.5 * j, j * std::sqrt(3.0) / 2.0, 0.0), m);
      }
    }
  }
  void Add(const Eigen::Vector3d& x, const Eigen::Vector3d& m)
  {
    this->Ids.push_back(static_cast<std::int64_t>(this->Ids.size()));
    this->Points.insert(this->Points.end(), { x[0], x[1], x[2] });
    this->Normals.insert(this->Normals.end(), { m[0], m[1], m[2] });
  }
  std::vector<std::pair<std::int64_t, std::int64_t>> Ring(
    const pcc::OneRingOptions& options, bool useNormals = true) const
  {
    pcc::OneRingWorkspace<std::int64_t> workspace;
    std::vector<std::pair<std::int64_t, std::int64_t>> triangles;
    pcc::OneRing(&this->Points[0], &this->Normals[0], this->Points.data(),
      useNormals ? this->Normals.data() : nullptr, this->Ids.data(), this->Ids.size(), options,
      workspace, triangles);
    return triangles;
  }
  Eigen::Vector3d At(std::int64_t id) const
  {
    return Eigen::Vector3d(
      this->Points[3 * id], this->Points[3 * id + 1], this->Points[3 * id + 2]);
  }
};

TEST(BucketedPoints, NearestEqualsBruteForce)
{
  // Points on a flat sheet (one bucket across), with exact duplicates (ties broken by id) and a
  // far cluster; queries on points, between them and outside the grid, with start radii from 0
  // (one bucket) to far beyond the grid: always the k nearest by (distance, id); by (distance,
  // sorted index) for NearestSorted. And NearestDistance2: the nearest's squared distance within
  // the radius, infinity beyond, for any start.
  std::vector<double> xyz;
  for (int i = 0; i < 3000; ++i)
  {
    pcc::CounterRandom random(43, 0, static_cast<std::uint64_t>(i));
    xyz.insert(xyz.end(), { random.Uniform(0.0, 2.0), random.Uniform(0.0, 1.0), 0.5 });
  }
  for (int i = 0; i < 200; ++i)
  {
    xyz.insert(xyz.end(), &xyz[3 * (7 * i)], &xyz[3 * (7 * i)] + 3);
  }
  for (int i = 0; i < 20; ++i)
  {
    xyz.insert(xyz.end(), { 50.0 + 0.01 * i, 0.5, 0.5 });
  }
  const std::size_t n = xyz.size() / 3;
  const pcc::BucketedPoints grid = vtkPointCloudUtilities::BucketPoints(xyz, 0.05);
  ASSERT_EQ(grid.Divisions[2], 1);
  std::vector<std::pair<double, std::int64_t>> got;
  std::vector<std::pair<double, std::int64_t>> expected;
  std::vector<std::pair<double, std::int64_t>> expectedSorted;
  int checked = 0;
  for (int q = 0; q < 60; ++q)
  {
    pcc::CounterRandom random(47, 0, static_cast<std::uint64_t>(q));
    double x[3] = { random.Uniform(-0.5, 2.5), random.Uniform(-0.5, 1.5),
      random.Uniform(0.0, 1.0) };
    if (q % 3 == 0)
    {
      std::copy_n(&xyz[3 * (11 * q)], 3, x);
    }
    double nearest2 = 0.0;
    for (std::size_t k : { std::size_t(1), std::size_t(13), std::size_t(40), n + 5 })
    {
      expected.clear();
      for (std::size_t i = 0; i < n; ++i)
      {
        const double d[3] = { xyz[3 * i] - x[0], xyz[3 * i + 1] - x[1], xyz[3 * i + 2] - x[2] };
        expected.emplace_back(
          d[0] * d[0] + d[1] * d[1] + d[2] * d[2], static_cast<std::int64_t>(i));
      }
      std::sort(expected.begin(), expected.end());
      expectedSorted.clear();
      for (std::size_t s = 0; s < n; ++s)
      {
        const double* p = &grid.Coordinates[3 * s];
        const double d[3] = { p[0] - x[0], p[1] - x[1], p[2] - x[2] };
        expectedSorted.emplace_back(
          d[0] * d[0] + d[1] * d[1] + d[2] * d[2], static_cast<std::int64_t>(s));
      }
      std::sort(expectedSorted.begin(), expectedSorted.end());
      nearest2 = expected.front().first;
      expected.resize(std::min(k, n));
      expectedSorted.resize(std::min(k, n));
      for (double radius : { 0.0, 0.001, 0.08, 100.0 })
      {
        grid.Nearest(x, k, radius, got);
        EXPECT_EQ(got, expected) << "query " << q << " k " << k << " radius " << radius;
        grid.NearestSorted(x, k, radius, got);
        EXPECT_EQ(got, expectedSorted) << "query " << q << " k " << k << " radius " << radius;
        ++checked;
      }
    }
    for (double radius : { 0.001, 0.03, 0.3, 100.0 })
    {
      for (double start : { 0.0, 0.0005, 0.02, 1000.0 })
      {
        const double d2 = grid.NearestDistance2(x, radius, start);
        if (nearest2 <= radius * radius)
        {
          EXPECT_EQ(d2, nearest2) << "query " << q << " radius " << radius << " start " << start;
        }
        else
        {
          EXPECT_EQ(d2, std::numeric_limits<double>::infinity()) << "query " << q;
        }
      }
    }
  }
  EXPECT_EQ(checked, 60 * 4 * 4);
}

TEST(OneRing, RegularLatticeGivesTheSixNearestAndSixTriangles)
{
  const Eigen::Matrix3d tilt =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  for (const Eigen::Matrix3d& rotation : { Eigen::Matrix3d(Eigen::Matrix3d::Identity()), tilt })
  {
    Lattice lattice(false, rotation);
    const auto triangles = lattice.Ring(pcc::OneRingOptions());
    ASSERT_EQ(triangles.size(), 6u);
    const Eigen::Vector3d m = rotation * Eigen::Vector3d::UnitZ();
    for (std::size_t t = 0; t < 6; ++t)
    {
      const Eigen::Vector3d a = lattice.At(triangles[t].first);
      const Eigen::Vector3d b = lattice.At(triangles[t].second);
      // Unit neighbours 60 degrees apart, counter-clockwise about the normal, consecutive.
      EXPECT_NEAR(a.norm(), 1.0, 1e-12);
      EXPECT_NEAR((a - b).norm(), 1.0, 1e-12);
      EXPECT_GT(a.cross(b).dot(m), 0.0);
      EXPECT_EQ(triangles[t].second, triangles[(t + 1) % 6].first);
    }

    // The result does not depend on the order of the candidates.
    Lattice shuffled = lattice;
    std::reverse(shuffled.Ids.begin(), shuffled.Ids.end());
    std::rotate(shuffled.Ids.begin(), shuffled.Ids.begin() + 17, shuffled.Ids.end());
    EXPECT_EQ(shuffled.Ring(pcc::OneRingOptions()), triangles);
  }
}

TEST(OneRing, BoundaryGapSpansNoTriangle)
{
  // Half a lattice: neighbours at 0, 60, 120 and 180 degrees, a 180-degree gap below.
  Lattice lattice(true);
  const auto triangles = lattice.Ring(pcc::OneRingOptions());
  ASSERT_EQ(triangles.size(), 3u);
  for (const auto& t : triangles)
  {
    const Eigen::Vector3d a = lattice.At(t.first);
    const Eigen::Vector3d b = lattice.At(t.second);
    EXPECT_NEAR(a.norm(), 1.0, 1e-12);
    EXPECT_NEAR((a - b).norm(), 1.0, 1e-12);
    EXPECT_GE(std::min(a[1], b[1]), -1e-12);
    EXPECT_GT(a.cross(b)[2], 0.0);
  }
  // A lattice thinned to every other ring neighbour has 120-degree gaps: still triangles at the
  // limit, none below it.
  pcc::OneRingOptions options;
  Lattice thinned(false);
  std::vector<std::int64_t> keep;
  for (std::int64_t id : thinned.Ids)
  {
    const Eigen::Vector3d x = thinned.At(id);
    const double angle = std::atan2(x[1], x[0]);
    const bool odd = std::abs(x.norm() - 1.0) < 1e-9 &&
      std::abs(std::remainder(angle - vtkMath::Pi() / 3.0, 2.0 * vtkMath::Pi() / 3.0)) < 1e-9;
    if (!odd && x.norm() < 1.5)
    {
      keep.push_back(id);
    }
  }
  thinned.Ids = keep;
  ASSERT_EQ(thinned.Ids.size(), 4u); // the centre and 3 neighbours
  options.MaximumGapAngle = 2.0 * vtkMath::Pi() / 3.0 + 1e-9;
  EXPECT_EQ(thinned.Ring(options).size(), 3u);
  options.MaximumGapAngle = 2.0 * vtkMath::Pi() / 3.0 - 1e-9;
  EXPECT_EQ(thinned.Ring(options).size(), 0u);
}

TEST(OneRing, DropsDuplicatesFarSteepAndOppositePoints)
{
  pcc::OneRingOptions options;
  options.DuplicateDistance = 0.01;
  Lattice lattice(false);
  const auto regular = lattice.Ring(options);
  ASSERT_EQ(regular.size(), 6u);

  // A near-duplicate of a ring neighbour (it would span a sliver), a point high above the
  // centre, and a point just beside it with the opposite normal (the other side of a thin part).
  Lattice extra = lattice;
  extra.Add(Eigen::Vector3d(1.005, 0.002, 0.0), Eigen::Vector3d::UnitZ());
  extra.Add(Eigen::Vector3d(0.2, 0.1, 0.5), Eigen::Vector3d::UnitZ());
  extra.Add(Eigen::Vector3d(0.4, 0.3, 0.05), -Eigen::Vector3d::UnitZ());
  EXPECT_EQ(extra.Ring(options), regular);
  // Without normals the opposite point joins the ring (it is the nearest) and changes it.
  EXPECT_NE(extra.Ring(options, false), regular);
  // A duplicate of the centre is dropped too.
  Lattice withCentre = lattice;
  withCentre.Add(Eigen::Vector3d(0.001, 0.0, 0.0), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(withCentre.Ring(options), regular);

  // Nothing within MaximumDistance: no ring.
  options.MaximumDistance = 0.9;
  EXPECT_TRUE(lattice.Ring(options).empty());
}

// --- Filter -------------------------------------------------------------------------------

TEST(InterpolatoryUpsampling, SphereStaysOnTheSphereUniformAtThePredictedCount)
{
  // 2000 quasi-uniform particles; s0 = their hexagonal spacing. Each full round divides the
  // spacing by sqrt(3), so with TargetSpacing t the refinement ends at the first level
  // s0 / sqrt(3)^K <= t, and a hexagonal packing at that spacing has 3^K times the particles.
  // Targets between levels (geometrically in the middle) make every round complete.
  const vtkIdType n = 2000;
  vtkSmartPointer<vtkPolyData> sphere = FibonacciSphere(n);
  const double s0 = HexagonalSpacing(4.0 * vtkMath::Pi(), n);
  struct Case
  {
    double Target; // / s0
    int Levels;
  };
  for (const Case c : { Case{ 0.76, 1 }, Case{ 0.44, 2 }, Case{ 0.25, 3 } })
  {
    vtkNew<vtkInterpolatoryUpsampling> up;
    up->SetTargetSpacing(c.Target * s0);
    up->OutputUnionOn();
    vtkSmartPointer<vtkPolyData> out = Upsample(up, sphere);
    const double finalSpacing = s0 / std::pow(std::sqrt(3.0), c.Levels);
    const double expected =
      4.0 * vtkMath::Pi() / (std::sqrt(3.0) / 2.0 * finalSpacing * finalSpacing);
    const vtkIdType count = out->GetNumberOfPoints();
    // Measured: 2.998, 8.983, 26.98 x the 2000 particles (3, 9, 27 expected).
    EXPECT_NEAR(count / expected, 1.0, 0.15) << c.Target;
    EXPECT_EQ(up->GetNumberOfInsertedPoints(), count - n);
    EXPECT_DOUBLE_EQ(up->GetComputedMinimumSpacing(),
      std::min(up->GetComputedSupportRadius() / 3.0, c.Target * s0 / 2.0));

    // On the sphere (measured max |r - 1|: 5.7e-6), normals radial, uniform (measured union NN
    // CV 0.064, 0.058, 0.069; the particles alone 0.013).
    vtkDataArray* normals = out->GetPointData()->GetNormals();
    ASSERT_NE(normals, nullptr);
    double radial = 0.0;
    double angle = 0.0;
    for (vtkIdType i = n; i < count; ++i)
    {
      double x[3];
      double m[3];
      out->GetPoint(i, x);
      normals->GetTuple(i, m);
      const double r = vtkMath::Norm(x);
      radial = std::max(radial, std::abs(r - 1.0));
      for (double& xc : x)
      {
        xc /= r;
      }
      angle = std::max(angle, std::sqrt(vtkMath::Distance2BetweenPoints(x, m)));
    }
    EXPECT_LT(radial, 1e-3) << c.Target;
    EXPECT_LT(angle, 1e-3) << c.Target;
    EXPECT_LT(pcc::CoefficientOfVariation(NearestDistances(out)), 0.2) << c.Target;
  }

  // The paper's default minimum spacing h/3 (h = 2 Lavg = 3.34 s0) is above the spacing of the
  // first level (s0 / sqrt(3)): uniform particles get no new point.
  vtkNew<vtkInterpolatoryUpsampling> up;
  vtkSmartPointer<vtkPolyData> out = Upsample(up, sphere);
  EXPECT_EQ(out->GetNumberOfPoints(), 0);
  EXPECT_NEAR(up->GetComputedSupportRadius() / s0, 3.34, 0.05);
  EXPECT_DOUBLE_EQ(up->GetComputedMinimumSpacing(), up->GetComputedSupportRadius() / 3.0);
}

TEST(InterpolatoryUpsampling, NoTwoPointsCloserThanTheMinimumSpacing)
{
  const vtkIdType n = 2000;
  vtkSmartPointer<vtkPolyData> sphere = FibonacciSphere(n);
  const double s0 = HexagonalSpacing(4.0 * vtkMath::Pi(), n);
  // Minimum spacings that cut rounds short (0.5 and 0.3 s0, below the first and second levels'
  // nominal 0.577 and 0.333 s0, above what the lattice's distortion gives), and a target run.
  for (const auto& setting : { std::pair<double, double>{ 0.5, 0.0 }, { 0.3, 0.0 }, { 0.0, 0.44 } })
  {
    vtkNew<vtkInterpolatoryUpsampling> up;
    up->SetMinimumSpacing(setting.first * s0);
    up->SetTargetSpacing(setting.second * s0);
    up->OutputUnionOn();
    vtkSmartPointer<vtkPolyData> out = Upsample(up, sphere);
    ASSERT_GT(out->GetNumberOfPoints(), n + 500) << setting.first;
    const double minimum = up->GetComputedMinimumSpacing();
    const std::vector<double> distances = NearestDistances(out);
    const double closest = *std::min_element(distances.begin() + n, distances.end());
    EXPECT_GE(closest, minimum * (1.0 - 1e-12)) << setting.first;
    // The bound is reached: the spacing test is what stops these runs.
    EXPECT_LT(closest, minimum * 1.01) << setting.first;
  }
}

TEST(InterpolatoryUpsampling, PlaneGivesPointsOnThePlaneInsideThePatch)
{
  // A 30 x 30 lattice patch (spacing 1, 10 % jitter) on a tilted plane; a target between the
  // second and third levels (1/3 <= 0.44 < 1/sqrt(3)). Expected new points: the patch area over a
  // hexagonal packing at spacing 1/3, less the particles (measured: 6688, 0.984 x that; the
  // boundary, where rings are half rings, accounts for the difference).
  const Eigen::Vector3d o(2.0, -1.0, 0.5);
  const Eigen::Vector3d u = Eigen::Vector3d(1.0, 0.3, -0.2).normalized();
  const Eigen::Vector3d v = u.cross(Eigen::Vector3d(0.1, 0.2, 1.0)).normalized();
  const Eigen::Vector3d m = u.cross(v);
  const int rows = 30;
  const int columns = 30;
  vtkSmartPointer<vtkPolyData> patch = LatticePatch(rows, columns, 1.0, 0.1, o, u, v, 3);
  vtkNew<vtkInterpolatoryUpsampling> up;
  up->SetTargetSpacing(0.44);
  vtkSmartPointer<vtkPolyData> out = Upsample(up, patch);
  const vtkIdType count = out->GetNumberOfPoints();
  const double area = (columns - 0.5) * (rows - 1) * std::sqrt(3.0) / 2.0;
  const double expected = area / (std::sqrt(3.0) / 2.0 / 9.0) - rows * columns;
  EXPECT_NEAR(count / expected, 1.0, 0.15);

  double offPlane = 0.0;
  double outside = 0.0;
  double normalError = 0.0;
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < count; ++i)
  {
    double x[3];
    double nx[3];
    out->GetPoint(i, x);
    normals->GetTuple(i, nx);
    const Eigen::Vector3d d = Eigen::Vector3d(x[0], x[1], x[2]) - o;
    offPlane = std::max(offPlane, std::abs(d.dot(m)));
    // Every new point is a convex combination of particles, so inside their bounding box in
    // (u, v): [-0.1, columns - 0.4] x [-0.1, (rows - 1) sqrt(3)/2 + 0.1].
    const double a = d.dot(u);
    const double b = d.dot(v);
    outside = std::max({ outside, -0.1 - a, a - (columns - 0.4), -0.1 - b,
      b - ((rows - 1) * std::sqrt(3.0) / 2.0 + 0.1) });
    normalError = std::max(normalError, (Eigen::Vector3d(nx[0], nx[1], nx[2]) - m).norm());
  }
  EXPECT_LT(offPlane, 1e-12);
  EXPECT_LE(outside, 0.0);
  EXPECT_LT(normalError, 1e-6); // float normals
}

TEST(InterpolatoryUpsampling, DefaultsRefineOnlySparseRegions)
{
  // Particles at spacing 1 on a 60 x 60 square, at spacing 3 in a 24 x 24 square inside. The
  // automatic h = 2 Lavg makes h/3 about 1.2 (measured 1.186): the dense part (candidates at
  // 1/sqrt(3) from their corners) gets nothing, the sparse square one full round (candidates at
  // sqrt(3), then 1 < h/3 stops it).
  std::vector<double> xyz;
  std::vector<double> nrm;
  const auto inSquare = [](double a, double b) { return a > 18 && a < 42 && b > 18 && b < 42; };
  for (int pass = 0; pass < 2; ++pass)
  {
    const double s = pass == 0 ? 1.0 : 3.0;
    for (int r = 0; r * s * std::sqrt(3.0) / 2.0 < 60.0; ++r)
    {
      for (int c = 0; c * s < 60.0; ++c)
      {
        const double a = (c + 0.5 * (r % 2)) * s;
        const double b = r * s * std::sqrt(3.0) / 2.0;
        if (inSquare(a, b) == (pass == 1))
        {
          xyz.insert(xyz.end(), { a, b, 0.0 });
          nrm.insert(nrm.end(), { 0.0, 0.0, 1.0 });
        }
      }
    }
  }
  vtkSmartPointer<vtkPolyData> particles = Oriented(xyz, nrm);
  vtkNew<vtkInterpolatoryUpsampling> up;
  vtkSmartPointer<vtkPolyData> out = Upsample(up, particles);
  EXPECT_DOUBLE_EQ(up->GetComputedMinimumSpacing(), up->GetComputedSupportRadius() / 3.0);
  EXPECT_GT(up->GetComputedMinimumSpacing(), 1.0);
  EXPECT_LT(up->GetComputedMinimumSpacing(), 1.3);
  // Up to two new points per sparse particle (a full sqrt(3) round triples a lattice; fewer at
  // the square's rim, where the triangles reach into the dense part). Measured: 119 for 74.
  const double sparse = 24 * 24 / (3 * 3 * std::sqrt(3.0) / 2.0);
  EXPECT_GT(out->GetNumberOfPoints(), 1.3 * sparse);
  EXPECT_LT(out->GetNumberOfPoints(), 2.5 * sparse);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    EXPECT_TRUE(x[0] > 17 && x[0] < 43 && x[1] > 17 && x[1] < 43) << x[0] << " " << x[1];
    EXPECT_EQ(x[2], 0.0);
  }
  EXPECT_EQ(up->GetNumberOfRoundsRun(), 1);
}

TEST(InterpolatoryUpsampling, AliveOnlyRefinesOnlyNearAliveParticles)
{
  const vtkIdType n = 2000;
  vtkSmartPointer<vtkPolyData> sphere = FibonacciSphere(n);
  const double s0 = HexagonalSpacing(4.0 * vtkMath::Pi(), n);
  vtkNew<vtkUnsignedCharArray> alive;
  alive->SetName("Alive");
  alive->SetNumberOfValues(n);
  vtkIdType aliveCount = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    sphere->GetPoint(i, x);
    alive->SetValue(i, x[2] > 0.5 ? 1 : 0);
    aliveCount += alive->GetValue(i);
  }
  sphere->GetPointData()->AddArray(alive);

  vtkNew<vtkInterpolatoryUpsampling> all;
  all->SetTargetSpacing(0.44 * s0);
  vtkSmartPointer<vtkPolyData> everywhere = Upsample(all, sphere);
  vtkNew<vtkInterpolatoryUpsampling> adaptive;
  adaptive->SetTargetSpacing(0.44 * s0);
  adaptive->SetCentersModeToAliveOnly();
  vtkSmartPointer<vtkPolyData> out = Upsample(adaptive, sphere);

  // The cap z > 0.5 (a quarter of the sphere) refined to the second level: 8 new points per
  // alive particle, a few more at its rim (measured: 4284 for 500 alive, 15966 with all alive).
  EXPECT_GT(out->GetNumberOfPoints(), 8 * aliveCount * 0.95);
  EXPECT_LT(out->GetNumberOfPoints(), 8 * aliveCount * 1.25);
  EXPECT_LT(out->GetNumberOfPoints(), everywhere->GetNumberOfPoints() / 3);
  // Nothing much farther than one particle spacing beyond the cap's rim (measured: 0.78 s0): the
  // points refined from alive ones only reach into the first ring of dead ones.
  double beyond = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    const double polar = std::acos(std::max(-1.0, std::min(1.0, x[2] / vtkMath::Norm(x))));
    beyond = std::max(beyond, polar - vtkMath::Pi() / 3.0);
  }
  EXPECT_LT(beyond, 1.2 * s0);

  // No Alive array: every particle is alive.
  vtkSmartPointer<vtkPolyData> noAlive = FibonacciSphere(n);
  EXPECT_EQ(Upsample(adaptive, noAlive)->GetNumberOfPoints(), everywhere->GetNumberOfPoints());
}

TEST(InterpolatoryUpsampling, OutputArraysAndReportedLengths)
{
  const vtkIdType n = 500;
  vtkSmartPointer<vtkPolyData> sphere = FibonacciSphere(n);
  const double s0 = HexagonalSpacing(4.0 * vtkMath::Pi(), n);
  // Normals as a double array named "Normals", not set active.
  vtkNew<vtkDoubleArray> normals;
  normals->DeepCopy(sphere->GetPointData()->GetNormals());
  normals->SetName("Normals");
  for (vtkIdType i = 0; i < n; ++i)
  {
    normals->SetTuple3(i, 2.0 * normals->GetComponent(i, 0), 2.0 * normals->GetComponent(i, 1),
      2.0 * normals->GetComponent(i, 2)); // not unit: normalised by the filter
  }
  sphere->GetPointData()->SetNormals(nullptr);
  sphere->GetPointData()->AddArray(normals);

  vtkNew<vtkInterpolatoryUpsampling> up;
  up->SetSupportRadius(0.5);
  up->SetMinimumSpacing(0.5 * s0);
  up->SetIteration(4);
  vtkSmartPointer<vtkPolyData> only = Upsample(up, sphere);
  EXPECT_EQ(up->GetComputedSupportRadius(), 0.5);
  EXPECT_EQ(up->GetComputedMinimumSpacing(), 0.5 * s0);
  up->OutputUnionOn();
  vtkSmartPointer<vtkPolyData> both = Upsample(up, sphere);
  const vtkIdType added = only->GetNumberOfPoints();
  ASSERT_GT(added, 0);
  ASSERT_EQ(both->GetNumberOfPoints(), n + added);
  EXPECT_EQ(up->GetNumberOfInsertedPoints(), added);

  for (vtkPolyData* out : { only.GetPointer(), both.GetPointer() })
  {
    const vtkIdType count = out->GetNumberOfPoints();
    const vtkIdType first = count - added; // the first new point
    auto* outNormals = vtkFloatArray::SafeDownCast(out->GetPointData()->GetNormals());
    auto* inserted = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("Inserted"));
    auto* iteration = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("Iteration"));
    ASSERT_NE(outNormals, nullptr);
    ASSERT_NE(inserted, nullptr);
    ASSERT_NE(iteration, nullptr);
    EXPECT_STREQ(outNormals->GetName(), "Normals");
    EXPECT_EQ(out->GetPoints()->GetDataType(), VTK_DOUBLE);
    EXPECT_EQ(out->GetNumberOfVerts(), count);
    EXPECT_EQ(out->GetNumberOfCells(), count);
    for (vtkIdType i = 0; i < count; ++i)
    {
      const bool isNew = i >= first;
      EXPECT_EQ(inserted->GetValue(i), isNew ? 1 : 0);
      EXPECT_EQ(iteration->GetValue(i), isNew ? 4 : -1);
      double m[3];
      outNormals->GetTuple(i, m);
      EXPECT_NEAR(vtkMath::Norm(m), 1.0, 1e-6);
    }
    // The particles come first, unchanged.
    if (first == n)
    {
      for (vtkIdType i = 0; i < n; ++i)
      {
        double x[3];
        double y[3];
        out->GetPoint(i, x);
        sphere->GetPoint(i, y);
        EXPECT_EQ(x[0], y[0]);
        EXPECT_EQ(x[1], y[1]);
        EXPECT_EQ(x[2], y[2]);
      }
    }
    // The new points are the same in both outputs.
    double x[3];
    double y[3];
    out->GetPoint(first, x);
    only->GetPoint(0, y);
    EXPECT_EQ(vtkMath::Distance2BetweenPoints(x, y), 0.0);
  }
}

TEST(InterpolatoryUpsampling, SameOutputForOneAndTwoThreads)
{
  // Three rounds, the last with more centres than one proposal block (16384).
  vtkSmartPointer<vtkPolyData> sphere = FibonacciSphere(2000);
  const double s0 = HexagonalSpacing(4.0 * vtkMath::Pi(), 2000);
  std::vector<std::vector<double>> coordinates;
  std::vector<std::vector<float>> normals;
  for (int threads : { 1, 2 })
  {
    vtkSMPTools::Initialize(threads);
    vtkNew<vtkInterpolatoryUpsampling> up;
    up->SetTargetSpacing(0.25 * s0);
    vtkSmartPointer<vtkPolyData> out = Upsample(up, sphere);
    auto* x = vtkDoubleArray::SafeDownCast(out->GetPoints()->GetData());
    auto* m = vtkFloatArray::SafeDownCast(out->GetPointData()->GetNormals());
    ASSERT_NE(x, nullptr);
    ASSERT_NE(m, nullptr);
    coordinates.emplace_back(x->GetPointer(0), x->GetPointer(0) + 3 * x->GetNumberOfTuples());
    normals.emplace_back(m->GetPointer(0), m->GetPointer(0) + 3 * m->GetNumberOfTuples());
  }
  vtkPointCloudUtilities::ConfigureThreads(0);
  ASSERT_GT(coordinates[0].size(), 3u * 50000u);
  EXPECT_EQ(coordinates[0], coordinates[1]);
  EXPECT_EQ(normals[0], normals[1]);
}

TEST(InterpolatoryUpsampling, StopsAtTheInsertedPointCap)
{
  vtkSmartPointer<vtkPolyData> sphere = FibonacciSphere(2000);
  const double s0 = HexagonalSpacing(4.0 * vtkMath::Pi(), 2000);
  vtkNew<vtkInterpolatoryUpsampling> up;
  WarningCounter warnings(up);
  up->SetMinimumSpacing(1e-6 * s0); // every round would triple the points
  up->SetMaximumNumberOfInsertedPoints(30000);
  vtkSmartPointer<vtkPolyData> out = Upsample(up, sphere);
  EXPECT_EQ(out->GetNumberOfPoints(), 30000);
  EXPECT_EQ(warnings.Count, 1);
  EXPECT_EQ(up->GetNumberOfRoundsRun(), 3);

  // No cap: the room reserved for the points the spacing allows (about 1e15 here) cannot be
  // had, and one round runs as it would without the reservation.
  up->SetMaximumNumberOfInsertedPoints(VTK_ID_MAX);
  up->SetMaximumNumberOfRounds(1);
  out = Upsample(up, sphere);
  EXPECT_GT(out->GetNumberOfPoints(), 2000);
  EXPECT_EQ(up->GetNumberOfRoundsRun(), 1);
  EXPECT_EQ(warnings.Count, 1);

  up->SetMaximumNumberOfRounds(0);
  EXPECT_EQ(Upsample(up, sphere)->GetNumberOfPoints(), 0);
  EXPECT_EQ(warnings.Count, 1);
}

TEST(InterpolatoryUpsampling, AbortAfterARoundLeavesEmptyOutput)
{
  vtkSmartPointer<vtkPolyData> sphere = FibonacciSphere(2000);
  const double s0 = HexagonalSpacing(4.0 * vtkMath::Pi(), 2000);
  vtkNew<vtkInterpolatoryUpsampling> up;
  up->SetTargetSpacing(0.25 * s0); // 4 rounds
  up->SetInputData(sphere);
  // Progress is reported per round (round / MaximumNumberOfRounds): abort at the first report.
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback(
    [](vtkObject* caller, unsigned long, void*, void*)
    {
      auto algorithm = static_cast<vtkAlgorithm*>(caller);
      if (algorithm->GetProgress() > 0.0 && algorithm->GetProgress() < 1.0)
      {
        algorithm->AbortExecuteOn();
      }
    });
  up->AddObserver(vtkCommand::ProgressEvent, abort);
  ErrorCounter errors(up);
  up->Update();
  EXPECT_EQ(errors.Count, 0);
  EXPECT_EQ(up->GetNumberOfRoundsRun(), 1);
  EXPECT_EQ(up->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(InterpolatoryUpsampling, BadInputGivesErrorAndEmptyOutput)
{
  vtkNew<vtkInterpolatoryUpsampling> up;
  ErrorCounter errors(up);
  int expected = 0;
  const auto check = [&](vtkPolyData* input, const char* what)
  {
    up->SetInputData(input);
    up->Update();
    EXPECT_EQ(errors.Count, ++expected) << what;
    EXPECT_EQ(up->GetOutput()->GetNumberOfPoints(), 0) << what;
  };
  const std::vector<double> z = { 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1 };
  const std::vector<double> square = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0 };

  vtkNew<vtkPolyData> empty;
  check(empty, "empty");
  check(Oriented({ 1, 2, 3 }, { 0, 0, 1 }), "one point");
  check(Oriented({ 0, 0, 0, 1, 0, 0 }, { 0, 0, 1, 0, 0, 1 }), "two points");

  const double nan = std::numeric_limits<double>::quiet_NaN();
  check(Oriented({ 0, 0, 0, 1, 0, 0, nan, 0, 0, 0, 1, 0 }, z), "NaN coordinate");

  vtkSmartPointer<vtkPolyData> noNormals = Oriented(square, z);
  noNormals->GetPointData()->RemoveArray("Normals");
  check(noNormals, "no normals");

  // Found by name (active normals must have 3 components).
  vtkSmartPointer<vtkPolyData> twoComponents = Oriented(square, z);
  twoComponents->GetPointData()->RemoveArray("Normals");
  vtkNew<vtkFloatArray> flat;
  flat->SetName("Normals");
  flat->SetNumberOfComponents(2);
  flat->SetNumberOfTuples(4);
  flat->Fill(1.0);
  twoComponents->GetPointData()->AddArray(flat);
  check(twoComponents, "2-component normals");

  check(Oriented(square, { 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 1 }), "zero normal");
  check(Oriented(square, { 0, 0, 1, 0, nan, 1, 0, 0, 1, 0, 0, 1 }), "NaN normal");

  std::vector<double> same;
  std::vector<double> sameNormals;
  for (int i = 0; i < 200000; ++i)
  {
    same.insert(same.end(), { 0.5, -1.0, 2.0 });
    sameNormals.insert(sameNormals.end(), { 0.0, 0.0, 1.0 });
  }
  // Refused before any neighbour search (which would be quadratic here).
  check(Oriented(same, sameNormals), "identical points");

  // Collinear particles are no error: every one-ring has a 180-degree gap, so nothing is
  // inserted.
  std::vector<double> line;
  std::vector<double> lineNormals;
  for (int i = 0; i < 50; ++i)
  {
    line.insert(line.end(), { 0.1 * i, 0.0, 0.0 });
    lineNormals.insert(lineNormals.end(), { 0.0, 0.0, 1.0 });
  }
  up->SetInputData(Oriented(line, lineNormals));
  up->SetMinimumSpacing(0.01);
  up->Update();
  EXPECT_EQ(errors.Count, expected);
  EXPECT_EQ(up->GetOutput()->GetNumberOfPoints(), 0);
}

} // namespace
