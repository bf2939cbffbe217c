// vtkVirtualScanner on shapes with a known answer: where a front/back scanner must and must not
// see a sphere, occlusion, the noise level, the outlier counts, the point budget, determinism.
#include "TestHelpers.h"
#include "vtkVirtualScanner.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointCloudQuality.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSampleShapeSource.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <vector>

using pcc::testing::ErrorCounter;

namespace
{

using Vec = std::array<double, 3>;

double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double Norm(const Vec& a)
{
  return std::sqrt(Dot(a, a));
}

vtkSmartPointer<vtkPolyData> Shape(int shape, int resolution = 256)
{
  vtkNew<vtkSampleShapeSource> source;
  source->SetShape(shape);
  source->SetResolution(resolution);
  source->Update();
  return source->GetOutput();
}

// The unit sphere, with its point normals (vtkSampleShapeSource's sphere).
vtkSmartPointer<vtkPolyData> UnitSphere()
{
  return Shape(vtkSampleShapeSource::SPHERE);
}

struct Cloud
{
  std::vector<Vec> Points;
  std::vector<Vec> Normals;
  std::vector<int> Views;
  std::vector<int> Kinds;
};

Cloud Read(vtkPolyData* pd)
{
  Cloud cloud;
  const vtkIdType n = pd->GetNumberOfPoints();
  EXPECT_EQ(pd->GetNumberOfVerts(), n);
  EXPECT_EQ(pd->GetPointData()->GetNormals(), nullptr) << "a raw scan has no active normals";
  auto* kinds = vtkUnsignedCharArray::SafeDownCast(pd->GetPointData()->GetArray("IsOutlier"));
  auto* views = vtkIntArray::SafeDownCast(pd->GetPointData()->GetArray("ViewIndex"));
  auto* normals = vtkFloatArray::SafeDownCast(pd->GetPointData()->GetArray("TrueNormals"));
  EXPECT_NE(kinds, nullptr);
  EXPECT_NE(views, nullptr);
  EXPECT_NE(normals, nullptr);
  if (n > 0)
  {
    EXPECT_EQ(pd->GetPoints()->GetDataType(), VTK_FLOAT);
  }
  for (vtkIdType i = 0; i < n && kinds && views && normals; ++i)
  {
    Vec p, m;
    pd->GetPoint(i, p.data());
    normals->GetTuple(i, m.data());
    cloud.Points.push_back(p);
    cloud.Normals.push_back(m);
    cloud.Views.push_back(views->GetValue(i));
    cloud.Kinds.push_back(kinds->GetValue(i));
  }
  return cloud;
}

// Camera position of a view, by the documented convention for UpAxis z and no elevation.
Vec CameraPosition(const double bounds[6], double distance, int view, int numberOfViews)
{
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double azimuth = 2.0 * M_PI * view / numberOfViews;
  // Direction = cos(a) y + sin(a) (z x y) = cos(a) y - sin(a) x.
  const Vec direction = { -std::sin(azimuth), std::cos(azimuth), 0.0 };
  const Vec centre = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  return { centre[0] - distance * diagonal * direction[0],
    centre[1] - distance * diagonal * direction[1],
    centre[2] - distance * diagonal * direction[2] };
}

class AbortOnProgress : public vtkCommand
{
public:
  static AbortOnProgress* New() { return new AbortOnProgress; }
  void Execute(vtkObject* caller, unsigned long, void*) override
  {
    vtkAlgorithm::SafeDownCast(caller)->SetAbortExecuteAndUpdateTime();
  }
};

} // namespace

TEST(VirtualScanner, Defaults)
{
  vtkNew<vtkVirtualScanner> scanner;
  EXPECT_EQ(scanner->GetNumberOfViews(), 2);
  EXPECT_EQ(scanner->GetUpAxis(), 2);
  EXPECT_EQ(scanner->GetElevation(), 0.0);
  EXPECT_EQ(scanner->GetCameraDistance(), 1.5);
  EXPECT_EQ(scanner->GetTargetNumberOfPoints(), 100000);
  EXPECT_EQ(scanner->GetDepthNoise(), 0.001);
  EXPECT_EQ(scanner->GetIncidenceFalloff(), 1.0);
  EXPECT_EQ(scanner->GetMaximumIncidenceAngle(), 80.0);
  EXPECT_EQ(scanner->GetOutlierFraction(), 0.0);
  EXPECT_EQ(scanner->GetNearOutlierFraction(), 0.0);
  EXPECT_EQ(scanner->GetNearOutlierRange(), 0.02);
  EXPECT_EQ(scanner->GetRandomSeed(), 1);
  EXPECT_TRUE(scanner->GetGenerateTrueNormals());
  scanner->SetCameraDistance(0.1);
  EXPECT_EQ(scanner->GetCameraDistance(), 0.55);
  scanner->SetMaximumIncidenceAngle(120.0);
  EXPECT_EQ(scanner->GetMaximumIncidenceAngle(), 90.0);
}

TEST(VirtualScanner, SphereFrontBackCoversPolesAndMissesEquator)
{
  // Cameras at -y and +y, 1.5 x diagonal (2 sqrt 3) from the centre. A ray meets the surface at
  // incidence 80 degrees where the polar angle phi (from the view axis) solves
  // (D cos phi - 1) / sqrt(1 + D^2 - 2 D cos phi) = cos 80: phi = 69.1, 20.9 degrees from the
  // equator y = 0. No point may be nearer to the equator than that.
  auto sphere = UnitSphere();
  vtkNew<vtkVirtualScanner> scanner;
  scanner->SetInputData(sphere);
  scanner->SetDepthNoise(0.0);
  scanner->Update();
  const Cloud cloud = Read(scanner->GetOutput());
  ASSERT_GT(cloud.Points.size(), 90000u);
  const double D = 1.5 * 2.0 * std::sqrt(3.0);
  double bandEdge = 0.0;
  {
    // Bisection on the polar angle.
    const double c80 = std::cos(80.0 * M_PI / 180.0);
    double lo = 0.0, hi = std::acos(1.0 / D);
    for (int it = 0; it < 100; ++it)
    {
      const double phi = 0.5 * (lo + hi);
      const double c = (D * std::cos(phi) - 1.0) / std::sqrt(1.0 + D * D - 2.0 * D * std::cos(phi));
      (c > c80 ? lo : hi) = phi;
    }
    bandEdge = 90.0 - lo * 180.0 / M_PI;
  }
  EXPECT_NEAR(bandEdge, 20.9, 0.1);
  std::size_t nearPlusPole = 0, nearMinusPole = 0, nearBandEdge = 0;
  double closestToEquator = 90.0;
  for (std::size_t i = 0; i < cloud.Points.size(); ++i)
  {
    const Vec& p = cloud.Points[i];
    const double r = Norm(p);
    ASSERT_NEAR(r, 1.0, 2e-4); // no noise: on the facets, within the faceting error
    const double latitude = std::asin(std::abs(p[1]) / r) * 180.0 / M_PI; // from the equator
    closestToEquator = std::min(closestToEquator, latitude);
    nearPlusPole += p[1] > 0 && latitude > 85.0;
    nearMinusPole += p[1] < 0 && latitude > 85.0;
    nearBandEdge += latitude < bandEdge + 2.0;
    // View 0 at -y sees the y < 0 hemisphere, view 1 the other.
    EXPECT_EQ(cloud.Views[i], p[1] < 0 ? 0 : 1);
    EXPECT_EQ(cloud.Kinds[i], 0);
    EXPECT_GT(Dot(cloud.Normals[i], p) / r, 0.999);
  }
  EXPECT_GT(nearPlusPole, 100u);
  EXPECT_GT(nearMinusPole, 100u);
  EXPECT_GT(nearBandEdge, 100u); // the grazing part is sparse but present
  std::cout << "closest to the equator: " << closestToEquator << " degrees (predicted " << bandEdge
            << ")\n";
  EXPECT_GT(closestToEquator, bandEdge - 0.5);
  EXPECT_LT(closestToEquator, bandEdge + 0.5);
}

TEST(VirtualScanner, HiddenSphereGetsNoPoints)
{
  // A sphere of radius 0.2 at (0, 2, 0) behind the unit sphere as seen from the single camera
  // at -y (it subtends 1.5 degrees inside the big sphere's 9.9). From two views it is seen.
  auto big = UnitSphere();
  auto small = Shape(vtkSampleShapeSource::SPHERE, 64);
  vtkNew<vtkPolyData> moved;
  moved->DeepCopy(small);
  for (vtkIdType i = 0; i < moved->GetNumberOfPoints(); ++i)
  {
    double p[3];
    moved->GetPoint(i, p);
    moved->GetPoints()->SetPoint(i, 0.2 * p[0], 0.2 * p[1] + 2.0, 0.2 * p[2]);
  }
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(big);
  append->AddInputData(moved);
  append->Update();

  vtkNew<vtkVirtualScanner> scanner;
  scanner->SetInputData(append->GetOutput());
  scanner->SetNumberOfViews(1);
  scanner->SetTargetNumberOfPoints(50000);
  scanner->Update();
  Cloud cloud = Read(scanner->GetOutput());
  ASSERT_GT(cloud.Points.size(), 45000u);
  std::size_t onSmall = 0;
  for (const Vec& p : cloud.Points)
  {
    onSmall += p[1] > 1.5;
    EXPECT_LT(p[1], 0.01); // only the front half of the big sphere is seen
  }
  EXPECT_EQ(onSmall, 0u);

  scanner->SetNumberOfViews(2);
  scanner->Update();
  cloud = Read(scanner->GetOutput());
  onSmall = 0;
  for (const Vec& p : cloud.Points)
  {
    onSmall += p[1] > 1.5;
  }
  EXPECT_GT(onSmall, 100u);
}

TEST(VirtualScanner, DepthNoiseAlongTheRay)
{
  // Same seed with and without noise: the same rays are kept (the dropout draw does not depend
  // on the noise), so the difference of the two scans is the noise itself, free of the
  // faceting bias: along the ray from the camera, RMS = DepthNoise x diagonal.
  auto sphere = UnitSphere();
  double bounds[6];
  sphere->GetBounds(bounds);
  const double diagonal = 2.0 * std::sqrt(3.0);
  vtkNew<vtkVirtualScanner> clean;
  clean->SetInputData(sphere);
  clean->SetDepthNoise(0.0);
  clean->Update();
  vtkNew<vtkVirtualScanner> noisy;
  noisy->SetInputData(sphere);
  noisy->SetDepthNoise(0.002);
  noisy->Update();
  const Cloud a = Read(clean->GetOutput());
  const Cloud b = Read(noisy->GetOutput());
  ASSERT_EQ(a.Points.size(), b.Points.size());
  const double sigma = 0.002 * diagonal;
  double sum = 0.0, sum2 = 0.0, radial2 = 0.0;
  for (std::size_t i = 0; i < a.Points.size(); ++i)
  {
    ASSERT_EQ(a.Views[i], b.Views[i]);
    const Vec camera = CameraPosition(bounds, 1.5, a.Views[i], 2);
    Vec ray = { a.Points[i][0] - camera[0], a.Points[i][1] - camera[1],
      a.Points[i][2] - camera[2] };
    const double len = Norm(ray);
    for (double& c : ray)
    {
      c /= len;
    }
    const Vec delta = { b.Points[i][0] - a.Points[i][0], b.Points[i][1] - a.Points[i][1],
      b.Points[i][2] - a.Points[i][2] };
    const double along = Dot(delta, ray);
    // The displacement is along the ray (float rounding of the coordinates aside).
    ASSERT_NEAR(Norm(delta), std::abs(along), 1e-5 + 1e-3 * std::abs(along));
    sum += along;
    sum2 += along * along;
    radial2 += (Norm(b.Points[i]) - Norm(a.Points[i])) * (Norm(b.Points[i]) - Norm(a.Points[i]));
  }
  const double n = static_cast<double>(a.Points.size());
  const double mean = sum / n;
  const double stddev = std::sqrt(sum2 / n - mean * mean);
  std::cout << "noise: measured " << stddev << " for " << sigma << " (mean " << mean
            << "), radial RMS " << std::sqrt(radial2 / n) << "\n";
  EXPECT_NEAR(stddev, sigma, 0.1 * sigma);
  EXPECT_NEAR(stddev, sigma, 0.02 * sigma); // 100k samples: the statistical error is 0.2 %
  EXPECT_LT(std::abs(mean), 5.0 * sigma / std::sqrt(n));
  // Radially the noise is damped by the cosine of the incidence, so less than sigma.
  EXPECT_LT(std::sqrt(radial2 / n), sigma);
  EXPECT_GT(std::sqrt(radial2 / n), 0.5 * sigma);
}

TEST(VirtualScanner, IncidenceFalloff)
{
  // One view, no angle cut. The ratio of points at near-normal incidence (< 20 degrees) to
  // points at grazing incidence (60-70 degrees) grows by the ratio of the mean cosines of the
  // two bins when IncidenceFalloff goes from 0 to 1 (dropout with probability cos^falloff).
  auto sphere = UnitSphere();
  double bounds[6];
  sphere->GetBounds(bounds);
  auto binCounts = [&](double falloff, double& cosA, double& cosB)
  {
    vtkNew<vtkVirtualScanner> scanner;
    scanner->SetInputData(sphere);
    scanner->SetNumberOfViews(1);
    scanner->SetMaximumIncidenceAngle(90.0);
    scanner->SetIncidenceFalloff(falloff);
    scanner->SetDepthNoise(0.0);
    scanner->Update();
    const Cloud cloud = Read(scanner->GetOutput());
    const Vec camera = CameraPosition(bounds, 1.5, 0, 1);
    double nA = 0, nB = 0;
    cosA = cosB = 0.0;
    for (std::size_t i = 0; i < cloud.Points.size(); ++i)
    {
      Vec ray = { cloud.Points[i][0] - camera[0], cloud.Points[i][1] - camera[1],
        cloud.Points[i][2] - camera[2] };
      const double c = std::abs(Dot(ray, cloud.Normals[i])) / Norm(ray);
      const double angle = std::acos(std::min(1.0, c)) * 180.0 / M_PI;
      if (angle < 20.0)
      {
        ++nA;
        cosA += c;
      }
      else if (angle >= 60.0 && angle < 70.0)
      {
        ++nB;
        cosB += c;
      }
    }
    cosA /= nA;
    cosB /= nB;
    return nA / nB;
  };
  double cosA0, cosB0, cosA1, cosB1;
  const double ratio0 = binCounts(0.0, cosA0, cosB0);
  const double ratio1 = binCounts(1.0, cosA1, cosB1);
  const double expected = cosA0 / cosB0;
  std::cout << "falloff: bin ratio grows by " << ratio1 / ratio0 << ", expected " << expected
            << "\n";
  EXPECT_NEAR(ratio1 / ratio0, expected, 0.05 * expected);
}

TEST(VirtualScanner, OutlierCountsAndLabels)
{
  auto sphere = UnitSphere();
  const double diagonal = 2.0 * std::sqrt(3.0);
  vtkNew<vtkVirtualScanner> scanner;
  scanner->SetInputData(sphere);
  scanner->SetTargetNumberOfPoints(40000);
  scanner->SetOutlierFraction(0.1);
  scanner->SetNearOutlierFraction(0.05);
  scanner->SetNearOutlierRange(0.02);
  scanner->SetDepthNoise(0.0);
  scanner->Update();
  const Cloud cloud = Read(scanner->GetOutput());
  const vtkIdType surface = scanner->GetNumberOfSurfacePoints();
  EXPECT_EQ(scanner->GetNumberOfOutliers(), std::llround(0.1 * surface));
  EXPECT_EQ(scanner->GetNumberOfNearOutliers(), std::llround(0.05 * surface));
  ASSERT_EQ(static_cast<vtkIdType>(cloud.Points.size()),
    surface + scanner->GetNumberOfOutliers() + scanner->GetNumberOfNearOutliers());
  vtkIdType counts[3] = { 0, 0, 0 };
  std::size_t insideUnitSphere = 0, nearInside = 0;
  const double range = 0.02 * diagonal;
  const double grow = 0.025 * diagonal;
  double nearMin = 1e9, nearMax = 0.0;
  for (std::size_t i = 0; i < cloud.Points.size(); ++i)
  {
    const int kind = cloud.Kinds[i];
    ASSERT_GE(kind, 0);
    ASSERT_LE(kind, 2);
    ++counts[kind];
    // Surface points first, then box outliers, then near outliers.
    const vtkIdType index = static_cast<vtkIdType>(i);
    EXPECT_EQ(
      kind, index < surface ? 0 : (index < surface + scanner->GetNumberOfOutliers() ? 1 : 2));
    const Vec& p = cloud.Points[i];
    if (kind == 0)
    {
      EXPECT_GE(cloud.Views[i], 0);
      EXPECT_LT(cloud.Views[i], 2);
      EXPECT_NEAR(Norm(cloud.Normals[i]), 1.0, 1e-5);
      continue;
    }
    EXPECT_EQ(cloud.Views[i], -1);
    EXPECT_EQ(Norm(cloud.Normals[i]), 0.0);
    if (kind == 1)
    {
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_GE(p[c], -1.0 - grow);
        EXPECT_LE(p[c], 1.0 + grow);
      }
      insideUnitSphere += Norm(p) < 1.0;
    }
    else
    {
      const double d = std::abs(Norm(p) - 1.0);
      nearMin = std::min(nearMin, d);
      nearMax = std::max(nearMax, d);
      nearInside += Norm(p) < 1.0;
    }
  }
  EXPECT_EQ(counts[0], surface);
  EXPECT_EQ(counts[1], scanner->GetNumberOfOutliers());
  EXPECT_EQ(counts[2], scanner->GetNumberOfNearOutliers());
  // Box outliers are uniform: the unit sphere holds its share of the grown box's volume.
  const double share = (4.0 / 3.0 * M_PI) / std::pow(2.0 + 2.0 * grow, 3);
  const double nb = static_cast<double>(counts[1]);
  EXPECT_NEAR(insideUnitSphere / nb, share, 4.0 * std::sqrt(share * (1 - share) / nb));
  // Near outliers: between a quarter of the range and the range from the surface, both sides.
  std::cout << "near outliers at " << nearMin / range << " .. " << nearMax / range << " x range\n";
  EXPECT_GT(nearMin, 0.25 * range - 2e-4);
  EXPECT_LT(nearMin, 0.26 * range);
  EXPECT_LT(nearMax, range + 2e-4);
  EXPECT_GT(nearMax, 0.99 * range);
  const double nn = static_cast<double>(counts[2]);
  EXPECT_NEAR(nearInside / nn, 0.5, 4.0 * std::sqrt(0.25 / nn));

  scanner->GenerateTrueNormalsOff();
  scanner->Update();
  EXPECT_EQ(scanner->GetOutput()->GetPointData()->GetArray("TrueNormals"), nullptr);
  EXPECT_NE(scanner->GetOutput()->GetPointData()->GetArray("IsOutlier"), nullptr);
}

TEST(VirtualScanner, SameSeedSamePointsAtAnyThreadCount)
{
  auto trefoil = Shape(vtkSampleShapeSource::TREFOIL_KNOT);
  auto run = [&](int threads, int seed)
  {
    vtkSMPTools::Initialize(threads);
    EXPECT_EQ(vtkSMPTools::GetEstimatedNumberOfThreads(), threads);
    vtkNew<vtkVirtualScanner> scanner;
    scanner->SetInputData(trefoil);
    scanner->SetNumberOfViews(3);
    scanner->SetElevation(25.0);
    scanner->SetTargetNumberOfPoints(60000);
    scanner->SetOutlierFraction(0.02);
    scanner->SetNearOutlierFraction(0.03);
    scanner->SetRandomSeed(seed);
    scanner->Update();
    vtkSmartPointer<vtkPolyData> out = scanner->GetOutput();
    return out;
  };
  auto one = run(1, 5);
  auto two = run(2, 5);
  auto other = run(2, 6);
  vtkPointCloudUtilities::ConfigureThreads(0);
  ASSERT_GT(one->GetNumberOfPoints(), 55000);
  ASSERT_EQ(one->GetNumberOfPoints(), two->GetNumberOfPoints());
  const vtkIdType n = one->GetNumberOfPoints();
  EXPECT_EQ(std::memcmp(one->GetPoints()->GetVoidPointer(0), two->GetPoints()->GetVoidPointer(0),
              3 * n * sizeof(float)),
    0);
  for (const char* name : { "IsOutlier", "ViewIndex", "TrueNormals" })
  {
    vtkDataArray* a = one->GetPointData()->GetArray(name);
    vtkDataArray* b = two->GetPointData()->GetArray(name);
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
                a->GetNumberOfValues() * a->GetDataTypeSize()),
      0)
      << name;
  }
  // Another seed: other jitter, dropout, noise, outliers.
  const vtkIdType m = std::min(n, other->GetNumberOfPoints());
  vtkIdType same = 0;
  for (vtkIdType i = 0; i < m; ++i)
  {
    double p[3], q[3];
    one->GetPoint(i, p);
    other->GetPoint(i, q);
    same += p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
  }
  EXPECT_LT(same, m / 1000);
}

TEST(VirtualScanner, TargetNumberOfPoints)
{
  struct Case
  {
    int Shape;
    int Views;
    double Elevation;
    double Falloff;
    vtkIdType Target;
  };
  const Case cases[] = {
    { vtkSampleShapeSource::SPHERE, 2, 0.0, 1.0, 100000 },
    { vtkSampleShapeSource::TWO_LEGS, 4, 20.0, 1.0, 50000 },
    { vtkSampleShapeSource::TORUS, 3, -30.0, 2.0, 7000 },
    { vtkSampleShapeSource::TREFOIL_KNOT, 2, 0.0, 0.0, 200000 },
  };
  for (const Case& c : cases)
  {
    auto shape = Shape(c.Shape);
    vtkNew<vtkVirtualScanner> scanner;
    scanner->SetInputData(shape);
    scanner->SetNumberOfViews(c.Views);
    scanner->SetElevation(c.Elevation);
    scanner->SetIncidenceFalloff(c.Falloff);
    scanner->SetTargetNumberOfPoints(c.Target);
    const auto start = std::chrono::steady_clock::now();
    scanner->Update();
    const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
    const vtkIdType n = scanner->GetNumberOfSurfacePoints();
    std::cout << vtkSampleShapeSource::GetShapeName(c.Shape) << ": " << n << " points for "
              << c.Target << ", " << scanner->GetComputedNumberOfRays() << " rays, "
              << seconds.count() << " s\n";
    EXPECT_NEAR(static_cast<double>(n), static_cast<double>(c.Target), 0.05 * c.Target);
    EXPECT_EQ(scanner->GetOutput()->GetNumberOfPoints(), n);
    EXPECT_GT(scanner->GetComputedNumberOfRays(), n);
  }
}

TEST(VirtualScanner, UpAxisAndElevationPlaceTheCameras)
{
  // The centroid of the points a view sees on a sphere points towards its camera.
  auto sphere = UnitSphere();
  struct Case
  {
    int UpAxis;
    double Elevation;
    Vec TowardsCamera; // -Direction of view 0
  };
  const double e = 30.0 * M_PI / 180.0;
  const Case cases[] = {
    { 2, 0.0, { 0.0, -1.0, 0.0 } },                    // looks along +y
    { 2, 30.0, { 0.0, -std::cos(e), std::sin(e) } },   // above, looking down
    { 0, 0.0, { 0.0, 0.0, -1.0 } },                    // up x: looks along +z
    { 1, -30.0, { -std::cos(e), -std::sin(e), 0.0 } }, // up y: looks along +x, from below
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkVirtualScanner> scanner;
    scanner->SetInputData(sphere);
    scanner->SetUpAxis(c.UpAxis);
    scanner->SetElevation(c.Elevation);
    scanner->SetNumberOfViews(1);
    scanner->SetTargetNumberOfPoints(10000);
    scanner->Update();
    const Cloud cloud = Read(scanner->GetOutput());
    Vec mean = { 0.0, 0.0, 0.0 };
    for (const Vec& p : cloud.Points)
    {
      for (int k = 0; k < 3; ++k)
      {
        mean[k] += p[k];
      }
    }
    const double cosine = Dot(mean, c.TowardsCamera) / Norm(mean);
    EXPECT_GT(cosine, std::cos(1.0 * M_PI / 180.0)) << "UpAxis " << c.UpAxis;
  }
}

// Every point carries the position of the camera that saw it (SensorPosition): the camera of its
// view by the documented convention, which it faces within MaximumIncidenceAngle; box outlier i
// the camera of view i mod NumberOfViews, a near outlier one of the cameras.
TEST(VirtualScanner, EachPointCarriesItsSensorPosition)
{
  auto sphere = UnitSphere();
  constexpr int Views = 3;
  vtkNew<vtkVirtualScanner> scanner;
  scanner->SetInputData(sphere);
  scanner->SetNumberOfViews(Views);
  scanner->SetTargetNumberOfPoints(20000);
  scanner->SetOutlierFraction(0.02);
  scanner->SetNearOutlierFraction(0.02);
  scanner->Update();
  vtkPolyData* out = scanner->GetOutput();
  const Cloud cloud = Read(out);
  vtkDataArray* sensors = out->GetPointData()->GetArray("SensorPosition");
  ASSERT_NE(sensors, nullptr);
  ASSERT_EQ(sensors->GetNumberOfComponents(), 3);
  ASSERT_EQ(sensors->GetNumberOfTuples(), out->GetNumberOfPoints());
  std::vector<Vec> cameras;
  for (int v = 0; v < Views; ++v)
  {
    cameras.push_back(CameraPosition(sphere->GetBounds(), scanner->GetCameraDistance(), v, Views));
  }
  const auto same = [](const Vec& a, const Vec& b) {
    return Norm({ a[0] - b[0], a[1] - b[1], a[2] - b[2] }) < 1e-9;
  };
  const double cosine = std::cos(scanner->GetMaximumIncidenceAngle() * M_PI / 180.0);
  vtkIdType box = 0;
  for (std::size_t i = 0; i < cloud.Points.size(); ++i)
  {
    Vec s;
    sensors->GetTuple(static_cast<vtkIdType>(i), s.data());
    if (cloud.Kinds[i] == 0)
    {
      ASSERT_TRUE(same(s, cameras[cloud.Views[i]])) << i;
      const Vec& p = cloud.Points[i];
      const Vec towards = { s[0] - p[0], s[1] - p[1], s[2] - p[2] };
      EXPECT_GE(Dot(cloud.Normals[i], towards) / Norm(towards), cosine - 1e-6) << i;
    }
    else if (cloud.Kinds[i] == 1)
    {
      EXPECT_TRUE(same(s, cameras[box++ % Views])) << i;
    }
    else
    {
      EXPECT_TRUE(same(s, cameras[0]) || same(s, cameras[1]) || same(s, cameras[2])) << i;
    }
  }
  EXPECT_GT(box, 0);
}

TEST(VirtualScanner, PolygonsAreTriangulated)
{
  // A cube [-0.5, 0.5]^3 made of six outward quads: scanned points lie on its faces.
  vtkNew<vtkPolyData> cube;
  vtkNew<vtkPoints> corners;
  for (int k = 0; k < 8; ++k)
  {
    corners->InsertNextPoint((k & 1) - 0.5, ((k >> 1) & 1) - 0.5, ((k >> 2) & 1) - 0.5);
  }
  const vtkIdType quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  vtkNew<vtkCellArray> faces;
  for (const auto& q : quads)
  {
    faces->InsertNextCell(4, q);
  }
  cube->SetPoints(corners);
  cube->SetPolys(faces);
  vtkNew<vtkVirtualScanner> scanner;
  scanner->SetInputData(cube);
  scanner->SetTargetNumberOfPoints(5000);
  scanner->SetNumberOfViews(4);
  scanner->SetElevation(30.0);
  scanner->SetDepthNoise(0.0);
  scanner->Update();
  const Cloud cloud = Read(scanner->GetOutput());
  ASSERT_GT(cloud.Points.size(), 4500u);
  for (const Vec& p : cloud.Points)
  {
    const double m = std::max({ std::abs(p[0]), std::abs(p[1]), std::abs(p[2]) });
    ASSERT_NEAR(m, 0.5, 1e-5);
  }
}

TEST(VirtualScanner, EdgeOnPlaneAndTinyTargetsFinish)
{
  // A horizontal square seen edge-on by the default ring of views: nothing is visible within the
  // incidence limit. Tiny images (one raster band) once crashed the threaded loop.
  vtkNew<vtkPolyData> square;
  vtkNew<vtkPoints> corners;
  corners->InsertNextPoint(-1, -1, 0);
  corners->InsertNextPoint(1, -1, 0);
  corners->InsertNextPoint(1, 1, 0);
  corners->InsertNextPoint(-1, 1, 0);
  const vtkIdType quad[4] = { 0, 1, 2, 3 };
  vtkNew<vtkCellArray> faces;
  faces->InsertNextCell(4, quad);
  square->SetPoints(corners);
  square->SetPolys(faces);
  vtkNew<vtkVirtualScanner> edgeOn;
  edgeOn->SetInputData(square);
  edgeOn->SetTargetNumberOfPoints(10000);
  edgeOn->Update();
  EXPECT_EQ(edgeOn->GetNumberOfSurfacePoints(), 0);
  EXPECT_EQ(edgeOn->GetOutput()->GetNumberOfPoints(), 0);

  for (const vtkIdType target : { 1, 5, 50 })
  {
    vtkNew<vtkVirtualScanner> tiny;
    tiny->SetInputData(UnitSphere());
    tiny->SetTargetNumberOfPoints(target);
    tiny->Update();
    const vtkIdType n = tiny->GetOutput()->GetNumberOfPoints();
    EXPECT_LE(std::abs(n - target), std::max<vtkIdType>(2 * std::sqrt(target), 1)) << target;
    EXPECT_EQ(tiny->GetOutput()->GetNumberOfVerts(), n);
  }
}

TEST(VirtualScanner, BadInputGivesErrorAndEmptyOutput)
{
  vtkNew<vtkVirtualScanner> scanner;
  ErrorCounter errors(scanner);

  vtkNew<vtkPolyData> empty;
  scanner->SetInputData(empty);
  scanner->Update();
  EXPECT_EQ(errors.Count, 1);
  EXPECT_EQ(scanner->GetOutput()->GetNumberOfPoints(), 0);

  // Points and vertex cells only: nothing to scan.
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  cloud->SetPoints(points);
  vtkPointCloudUtilities::GenerateVertexCells(cloud);
  scanner->SetInputData(cloud);
  scanner->Update();
  EXPECT_EQ(errors.Count, 2);
  EXPECT_EQ(scanner->GetOutput()->GetNumberOfPoints(), 0);

  // A NaN vertex.
  vtkNew<vtkPolyData> bad;
  bad->DeepCopy(UnitSphere());
  bad->GetPoints()->SetPoint(5, std::nan(""), 0.0, 0.0);
  scanner->SetInputData(bad);
  scanner->Update();
  EXPECT_EQ(errors.Count, 3);
  EXPECT_EQ(scanner->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(scanner->GetNumberOfSurfacePoints(), 0);
}

TEST(VirtualScanner, BadCellIdsGiveErrorAndEmptyOutput)
{
  auto sphere = UnitSphere();
  const vtkIdType n = sphere->GetNumberOfPoints();
  // Triangles take the direct path, quads and short polygons the vtkTriangleFilter one.
  const std::vector<vtkIdType> badCells[] = { { 0, 1, n }, { 0, -1, 2 }, { 0, 1, 2, 1000 * n },
    { 0, 1, -7, 3 }, { 0, 1 }, {} };
  for (const auto& bad : badCells)
  {
    vtkNew<vtkPolyData> mesh;
    mesh->DeepCopy(sphere);
    mesh->GetPolys()->InsertNextCell(static_cast<vtkIdType>(bad.size()), bad.data());
    vtkNew<vtkVirtualScanner> scanner;
    ErrorCounter errors(scanner);
    scanner->SetTargetNumberOfPoints(1000);
    scanner->SetInputData(mesh);
    scanner->Update();
    EXPECT_EQ(errors.Count, 1) << bad.size() << " ids";
    EXPECT_EQ(scanner->GetOutput()->GetNumberOfPoints(), 0) << bad.size() << " ids";
    EXPECT_EQ(scanner->GetNumberOfSurfacePoints(), 0) << bad.size() << " ids";
  }
}

TEST(VirtualScanner, HugeCoordinatesGiveErrorAndEmptyOutput)
{
  for (const double far : { -2.4e163, -1e200, 1e101 })
  {
    vtkNew<vtkPolyData> mesh;
    mesh->DeepCopy(UnitSphere());
    mesh->GetPoints()->SetDataTypeToDouble();
    const vtkIdType id = mesh->GetPoints()->InsertNextPoint(far, 0.0, 0.0);
    const vtkIdType triangle[3] = { 0, 1, id };
    mesh->GetPolys()->InsertNextCell(3, triangle);
    vtkNew<vtkVirtualScanner> scanner;
    ErrorCounter errors(scanner);
    scanner->SetTargetNumberOfPoints(1000);
    scanner->SetInputData(mesh);
    scanner->Update();
    EXPECT_EQ(errors.Count, 1) << far;
    EXPECT_EQ(scanner->GetOutput()->GetNumberOfPoints(), 0) << far;
  }
}

// Standard deviation of the distance to the unit sphere centred at `centre` of the surface
// points of a scan.
double RadialSpread(vtkPolyData* scan, const Vec& centre)
{
  auto* kinds = vtkUnsignedCharArray::SafeDownCast(scan->GetPointData()->GetArray("IsOutlier"));
  double sum = 0.0, sum2 = 0.0;
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < scan->GetNumberOfPoints(); ++i)
  {
    if (kinds->GetValue(i) != 0)
    {
      continue;
    }
    Vec p;
    scan->GetPoint(i, p.data());
    const double r = Norm({ p[0] - centre[0], p[1] - centre[1], p[2] - centre[2] }) - 1.0;
    sum += r;
    sum2 += r * r;
    ++count;
  }
  const double mean = sum / count;
  return std::sqrt(std::max(0.0, sum2 / count - mean * mean));
}

TEST(VirtualScanner, UnusedVerticesAreIgnored)
{
  // One vertex that no triangle uses, far away: it must neither set the diagonal (the noise
  // and the outlier box) nor widen the views (the density).
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(UnitSphere());
  mesh->GetPoints()->InsertNextPoint(100.0, 50.0, 0.0);
  mesh->GetPointData()->GetNormals()->InsertNextTuple3(1.0, 0.0, 0.0);
  const vtkIdType target = 20000;
  const double noise = 0.001;
  vtkNew<vtkVirtualScanner> scanner;
  scanner->SetTargetNumberOfPoints(target);
  scanner->SetDepthNoise(noise);
  scanner->SetOutlierFraction(0.1);
  scanner->SetInputData(mesh);
  scanner->Update();
  vtkPolyData* scan = scanner->GetOutput();
  EXPECT_LE(std::abs(scanner->GetNumberOfSurfacePoints() - target), 0.02 * target);
  // The noise along a ray changes the radius by about sigma cos(incidence): the spread is
  // compared with the one of the same scan of the sphere alone.
  vtkNew<vtkVirtualScanner> alone;
  alone->SetTargetNumberOfPoints(target);
  alone->SetDepthNoise(noise);
  alone->SetInputData(UnitSphere());
  alone->Update();
  const double spread = RadialSpread(scan, { 0.0, 0.0, 0.0 });
  const double expected = RadialSpread(alone->GetOutput(), { 0.0, 0.0, 0.0 });
  EXPECT_NEAR(spread, expected, 0.1 * expected);
  // The spread of the sphere alone is about sigma = noise x 2 sqrt(3) (times a cosine).
  EXPECT_GT(expected, 0.5 * noise * 2.0 * std::sqrt(3.0));
  EXPECT_LT(expected, 1.1 * noise * 2.0 * std::sqrt(3.0));
  // Box outliers stay in the sphere's grown box.
  double bounds[6];
  scan->GetBounds(bounds);
  EXPECT_LT(bounds[1], 1.0 + 0.025 * 2.0 * std::sqrt(3.0) + 1e-6);
  EXPECT_GT(bounds[0], -1.0 - 0.025 * 2.0 * std::sqrt(3.0) - 1e-6);
}

TEST(VirtualScanner, DoubleInputGivesDoubleOutput)
{
  // A noise-free scan of a sphere far from the origin: in float its points would be off by
  // about 2e6 x 2^-24 = 0.1, 3 % of the diagonal.
  const Vec shift = { 1e6, 2e6, 0.0 };
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(UnitSphere());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    Vec p;
    mesh->GetPoint(i, p.data());
    // Radius exactly 1 in double, so that the vertices and the faceting are the only error.
    const double r = Norm(p);
    points->SetPoint(i, p[0] / r + shift[0], p[1] / r + shift[1], p[2] / r + shift[2]);
  }
  mesh->SetPoints(points);
  vtkNew<vtkVirtualScanner> scanner;
  scanner->SetTargetNumberOfPoints(5000);
  scanner->SetDepthNoise(0.0);
  scanner->SetInputData(mesh);
  scanner->Update();
  vtkPolyData* scan = scanner->GetOutput();
  ASSERT_GT(scan->GetNumberOfPoints(), 4500);
  EXPECT_EQ(scan->GetPoints()->GetDataType(), VTK_DOUBLE);
  // Every hit lies on the mesh up to the ray-triangle rounding.
  vtkNew<vtkPointCloudQuality> quality;
  quality->SetInputData(scan);
  quality->SetReferenceData(mesh);
  quality->Update();
  EXPECT_LT(quality->GetAccuracyMax(), 1e-7);
  EXPECT_NEAR(quality->GetDiagonal(), 2.0 * std::sqrt(3.0), 1e-3);
}

TEST(VirtualScanner, AbortStopsTheScan)
{
  vtkNew<vtkVirtualScanner> scanner;
  scanner->SetInputData(UnitSphere());
  vtkNew<AbortOnProgress> abort;
  scanner->AddObserver(vtkCommand::ProgressEvent, abort);
  scanner->Update();
  EXPECT_EQ(scanner->GetOutput()->GetNumberOfPoints(), 0);
}
