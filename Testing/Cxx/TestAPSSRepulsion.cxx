// The repulsion step (Kernels/Repulsion.h) on hand-built configurations, and vtkAPSSRepulsion on
// surfaces with a hole (a sphere without a polar cap, a plane with a circular hole): the holes
// shrink while the particles stay on the surface; masks, determinism, bad input. A disabled test
// runs the experiment behind the choice of eq. (5)'s reading (docs/ALGORITHM.md).
#include "TestHelpers.h"
#include "vtkAPSSRepulsion.h"

#include "vtkDataArray.h"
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

#include "Kernels/APSS.h"
#include "Kernels/Random.h"
#include "Kernels/Repulsion.h"
#include "Kernels/Statistics.h"
#include "Kernels/WLOP.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

using pcc::testing::ErrorCounter;

namespace
{

constexpr double Pi = 3.14159265358979323846;
constexpr double Degree = Pi / 180.0;

// Particles with double points, "Normals" (float, active) and vertex cells.
vtkSmartPointer<vtkPolyData> Particles(
  const std::vector<double>& xyz, const std::vector<double>& normals)
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> normalArray;
  normalArray->SetName("Normals");
  normalArray->SetNumberOfComponents(3);
  normalArray->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, &xyz[3 * i]);
    if (!normals.empty())
    {
      normalArray->SetTuple(i, &normals[3 * i]);
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  if (!normals.empty())
  {
    pd->GetPointData()->SetNormals(normalArray);
  }
  vtkPointCloudUtilities::GenerateVertexCells(pd);
  return pd;
}

// A tube of radius TubeRadius about the x axis (a jittered grid of spacing 0.05, 40 rings, true
// normals) without the band InTubeBand: |x| < 0.25 on the half phi in [0, pi).
constexpr double TubeRadius = 0.25;

bool InTubeBand(double x, double phi)
{
  return std::abs(x) < 0.25 && phi < Pi;
}

vtkSmartPointer<vtkPolyData> TubeWithBand()
{
  const double spacing = 0.05;
  const int along = 40;
  const int around = static_cast<int>(2.0 * Pi * TubeRadius / spacing) + 1;
  std::vector<double> xyz;
  std::vector<double> normals;
  for (int i = 0; i < along; ++i)
  {
    for (int j = 0; j < around; ++j)
    {
      pcc::CounterRandom random(43, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j));
      const double x = (i - 0.5 * (along - 1)) * spacing + 0.1 * spacing * random.Gaussian();
      double phi = (j * 2.0 * Pi) / around + 0.1 * spacing / TubeRadius * random.Gaussian();
      phi = std::fmod(phi + 2.0 * Pi, 2.0 * Pi);
      if (InTubeBand(x, phi))
      {
        continue;
      }
      xyz.insert(xyz.end(), { x, TubeRadius * std::cos(phi), TubeRadius * std::sin(phi) });
      normals.insert(normals.end(), { 0.0, std::cos(phi), std::sin(phi) });
    }
  }
  return Particles(xyz, normals);
}

// The Fibonacci points of the unit sphere (n over the whole sphere) outside the polar cap of
// angular radius `cap` around +z, with their true normals.
vtkSmartPointer<vtkPolyData> SphereWithCapHole(int n, double cap)
{
  std::vector<double> xyz;
  for (int i = 0; i < n; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    if (z >= std::cos(cap))
    {
      continue;
    }
    const double rho = std::sqrt(1.0 - z * z);
    const double phi = i * Pi * (3.0 - std::sqrt(5.0));
    xyz.insert(xyz.end(), { rho * std::cos(phi), rho * std::sin(phi), z });
  }
  return Particles(xyz, xyz);
}

// The plane through `origin` spanned by the unit vectors u, v (normal u x v): a square grid of
// spacing `spacing` over [-1, 1]^2 in (u, v), jittered by 0.2 spacing, without the disc of
// radius `hole` around the origin.
struct PlaneFrame
{
  double Origin[3] = { 0.5, -2.0, 1e3 };
  double U[3] = { 0.6, 0.0, -0.8 };
  double V[3] = { 0.0, 1.0, 0.0 };
  double N[3] = { 0.8, 0.0, 0.6 }; // U x V

  void InPlane(const double x[3], double& a, double& b, double& c) const
  {
    const double d[3] = { x[0] - this->Origin[0], x[1] - this->Origin[1], x[2] - this->Origin[2] };
    a = vtkMath::Dot(d, this->U);
    b = vtkMath::Dot(d, this->V);
    c = vtkMath::Dot(d, this->N);
  }
};

vtkSmartPointer<vtkPolyData> PlaneWithHole(const PlaneFrame& frame, double spacing, double hole)
{
  std::vector<double> xyz;
  std::vector<double> normals;
  const int m = static_cast<int>(std::lround(1.0 / spacing));
  for (int i = -m; i <= m; ++i)
  {
    for (int j = -m; j <= m; ++j)
    {
      pcc::CounterRandom random(5, 0, static_cast<std::uint64_t>((i + m) * (2 * m + 1) + j + m));
      const double a = spacing * (i + 0.2 * random.Uniform(-1.0, 1.0));
      const double b = spacing * (j + 0.2 * random.Uniform(-1.0, 1.0));
      if (a * a + b * b < hole * hole)
      {
        continue;
      }
      for (int c = 0; c < 3; ++c)
      {
        xyz.push_back(frame.Origin[c] + a * frame.U[c] + b * frame.V[c]);
        normals.push_back(frame.N[c]);
      }
    }
  }
  return Particles(xyz, normals);
}

std::vector<double> PointsOf(vtkPolyData* pd)
{
  std::vector<double> xyz(3 * static_cast<std::size_t>(pd->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    pd->GetPoint(i, &xyz[3 * i]);
  }
  return xyz;
}

std::vector<float> NormalsOf(vtkPolyData* pd)
{
  vtkFloatArray* normals = vtkFloatArray::SafeDownCast(pd->GetPointData()->GetNormals());
  if (!normals)
  {
    return {};
  }
  return std::vector<float>(
    normals->GetPointer(0), normals->GetPointer(0) + 3 * normals->GetNumberOfTuples());
}

// Angle between unit-sphere directions of x and y.
double Angle(const double x[3], const double y[3])
{
  double cross[3];
  vtkMath::Cross(x, y, cross);
  return std::atan2(vtkMath::Norm(cross), vtkMath::Dot(x, y));
}

// Sphere figures: the empty cap around the pole (smallest polar angle of a particle), the
// largest empty circle anywhere (angular radius, searched over 40,000 directions), the largest
// | |x| - 1 |, and the smallest and mean nearest-neighbour distance.
struct SphereFigures
{
  double PoleCap = 0.0;
  double LargestEmpty = 0.0;
  double RadialError = 0.0;
  double MinimumSpacing = 0.0;
  double MeanSpacing = 0.0;
  double NormalError = 0.0; // largest angle between a normal and the radial direction
};

SphereFigures MeasureSphere(vtkPolyData* pd)
{
  SphereFigures figures;
  const vtkIdType n = pd->GetNumberOfPoints();
  const double pole[3] = { 0.0, 0.0, 1.0 };
  figures.PoleCap = Pi;
  vtkDataArray* normals = pd->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    pd->GetPoint(i, x);
    figures.PoleCap = std::min(figures.PoleCap, Angle(pole, x));
    figures.RadialError = std::max(figures.RadialError, std::abs(vtkMath::Norm(x) - 1.0));
    double m[3];
    normals->GetTuple(i, m);
    figures.NormalError = std::max(figures.NormalError, Angle(m, x));
  }
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(pd);
  locator->BuildLocator();
  const int directions = 40000;
  for (int k = 0; k < directions; ++k)
  {
    const double z = 1.0 - (2.0 * k + 1.0) / directions;
    const double rho = std::sqrt(1.0 - z * z);
    const double phi = k * Pi * (3.0 - std::sqrt(5.0));
    const double d[3] = { rho * std::cos(phi), rho * std::sin(phi), z };
    double x[3];
    pd->GetPoint(locator->FindClosestPoint(d), x);
    figures.LargestEmpty = std::max(figures.LargestEmpty, Angle(d, x));
  }
  vtkNew<vtkIdList> scratch;
  std::vector<double> spacing(static_cast<std::size_t>(n));
  vtkPointCloudUtilities::ComputeNearestOtherDistances(pd, locator, scratch, 0, n, spacing.data());
  figures.MinimumSpacing = *std::min_element(spacing.begin(), spacing.end());
  figures.MeanSpacing = pcc::Mean(spacing);
  return figures;
}

// Plane figures: the empty disc around the hole's centre, the largest empty disc whose centre
// lies within 0.6 of it (grid search), the largest distance off the plane, spacing as above.
struct PlaneFigures
{
  double HoleRadius = 0.0;
  double LargestEmpty = 0.0;
  double OffPlane = 0.0;
  double MinimumSpacing = 0.0;
  double MeanSpacing = 0.0;
};

PlaneFigures MeasurePlane(vtkPolyData* pd, const PlaneFrame& frame)
{
  PlaneFigures figures;
  const vtkIdType n = pd->GetNumberOfPoints();
  figures.HoleRadius = std::numeric_limits<double>::max();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    pd->GetPoint(i, x);
    double a, b, c;
    frame.InPlane(x, a, b, c);
    figures.HoleRadius = std::min(figures.HoleRadius, std::hypot(a, b));
    figures.OffPlane = std::max(figures.OffPlane, std::abs(c));
  }
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(pd);
  locator->BuildLocator();
  for (int i = -60; i <= 60; ++i)
  {
    for (int j = -60; j <= 60; ++j)
    {
      const double a = 0.01 * i;
      const double b = 0.01 * j;
      if (a * a + b * b > 0.36)
      {
        continue;
      }
      double d[3];
      for (int c = 0; c < 3; ++c)
      {
        d[c] = frame.Origin[c] + a * frame.U[c] + b * frame.V[c];
      }
      double x[3];
      pd->GetPoint(locator->FindClosestPoint(d), x);
      figures.LargestEmpty =
        std::max(figures.LargestEmpty, std::sqrt(vtkMath::Distance2BetweenPoints(d, x)));
    }
  }
  vtkNew<vtkIdList> scratch;
  std::vector<double> spacing(static_cast<std::size_t>(n));
  vtkPointCloudUtilities::ComputeNearestOtherDistances(pd, locator, scratch, 0, n, spacing.data());
  figures.MinimumSpacing = *std::min_element(spacing.begin(), spacing.end());
  figures.MeanSpacing = pcc::Mean(spacing);
  return figures;
}

// All entries as the kernels' candidates (they drop the far ones by weight).
struct AllParticles
{
  std::vector<int> Ids;
  explicit AllParticles(std::size_t n)
    : Ids(n)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      this->Ids[i] = static_cast<int>(i);
    }
  }
  pcc::IdNeighbors<int> Of(const double* xyz) const
  {
    return pcc::Neighbors(xyz, this->Ids.data(), this->Ids.size());
  }
  /// The same candidates wherever the query is (the surface of RepulsionStep).
  auto At(const double* xyz) const
  {
    return [this, xyz](const double*) { return this->Of(xyz); };
  }
};

std::vector<double> Densities(const std::vector<double>& xyz, const AllParticles& all, double h)
{
  std::vector<double> density(xyz.size() / 3);
  for (std::size_t q = 0; q < density.size(); ++q)
  {
    density[q] = pcc::WLOPDensity(&xyz[3 * q], static_cast<std::int64_t>(q),
      pcc::Neighbors(xyz.data(), all.Ids.data(), all.Ids.size()), h);
  }
  return density;
}

// --- Kernel -------------------------------------------------------------------------------

TEST(RepulsionKernel, RotationAndAngle)
{
  const double x[3] = { 1.0, 0.0, 0.0 };
  const double z[3] = { 0.0, 0.0, 1.0 };
  double y[3];
  pcc::RotateAboutAxis(x, z, Pi / 2.0, y);
  EXPECT_NEAR(y[0], 0.0, 1e-15);
  EXPECT_NEAR(y[1], 1.0, 1e-15);
  EXPECT_NEAR(y[2], 0.0, 1e-15);
  // A component along the axis is kept.
  const double w[3] = { 1.0, 0.0, 2.0 };
  pcc::RotateAboutAxis(w, z, Pi, y);
  EXPECT_NEAR(y[0], -1.0, 1e-15);
  EXPECT_NEAR(y[1], 0.0, 1e-15);
  EXPECT_NEAR(y[2], 2.0, 1e-15);

  using pcc::RepulsionAngleMode;
  EXPECT_DOUBLE_EQ(pcc::RepulsionAngle(0.1, 1.0, 2.0, RepulsionAngleMode::ArcLength), 0.05);
  EXPECT_DOUBLE_EQ(
    pcc::RepulsionAngle(0.1, 1.0, 2.0, RepulsionAngleMode::AsPrinted), 0.05 / (2.0 * Pi));
  // Lavg bound, then the pi/4 bound.
  EXPECT_DOUBLE_EQ(pcc::RepulsionAngle(1.0, 0.2, 2.0, RepulsionAngleMode::ArcLength), 0.1);
  EXPECT_DOUBLE_EQ(pcc::RepulsionAngle(1.0, 1.0, 0.5, RepulsionAngleMode::ArcLength), Pi / 4.0);
  EXPECT_DOUBLE_EQ(pcc::RepulsionAngle(1.0, 1.0, 0.1, RepulsionAngleMode::AsPrinted), Pi / 4.0);
}

// Particle 0 at the pole of the unit sphere, its neighbours on the side x < 0 only.
struct OneSidedSphere
{
  std::vector<double> Points;
  std::vector<double> Normals;
  OneSidedSphere()
  {
    this->Add(0.0, 0.0);
    for (int ring = 1; ring <= 3; ++ring)
    {
      for (int k = 0; k <= 6; ++k)
      {
        this->Add(0.04 * ring, Pi / 2.0 + Pi * k / 6.0);
      }
    }
  }
  void Add(double polar, double azimuth)
  {
    const double d[3] = { std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
      std::cos(polar) };
    this->Points.insert(this->Points.end(), d, d + 3);
    this->Normals.insert(this->Normals.end(), d, d + 3);
  }
};

TEST(RepulsionKernel, SphereStepTurnsAlongTheGreatCircle)
{
  const OneSidedSphere sphere;
  const AllParticles all(sphere.Points.size() / 3);
  const double h = 0.2;
  const std::vector<double> density = Densities(sphere.Points, all, h);
  double l[3];
  ASSERT_TRUE(pcc::WLOPRepulsion(sphere.Points.data(), 0,
    pcc::Neighbors(sphere.Points.data(), all.Ids.data(), all.Ids.size()), density.data(), h, 0.45,
    l));
  // At the pole the normal is z: l' = (l_x, l_y, 0), pointing away from the neighbours (+x).
  const double length = std::hypot(l[0], l[1]);
  ASSERT_GT(l[0], 0.0);

  for (auto mode : { pcc::RepulsionAngleMode::ArcLength, pcc::RepulsionAngleMode::AsPrinted })
  {
    for (double averageSpacing : { 1.0, 0.3 * length })
    {
      pcc::RepulsionSettings settings;
      settings.SupportRadius = h;
      settings.AverageSpacing = averageSpacing;
      settings.AngleMode = mode;
      double y[3];
      double m[3];
      ASSERT_EQ(pcc::RepulsionStep(0, sphere.Points.data(), sphere.Normals.data(), density.data(),
                  all.Of(sphere.Points.data()), sphere.Normals.data(), all.At(sphere.Points.data()),
                  settings, y, m),
        pcc::RepulsionOutcome::Moved);
      const double expected = std::min(length, averageSpacing) / pcc::RepulsionAngleDivisor(mode);
      const double pole[3] = { 0.0, 0.0, 1.0 };
      EXPECT_NEAR(vtkMath::Norm(y), 1.0, 1e-12);
      EXPECT_NEAR(Angle(pole, y), expected, 1e-12);
      // Along l': y = cos(a) pole + sin(a) l' / |l'|.
      EXPECT_NEAR(y[0], std::sin(expected) * l[0] / length, 1e-12);
      EXPECT_NEAR(y[1], std::sin(expected) * l[1] / length, 1e-12);
      // The new normal is the sphere's.
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_NEAR(m[c], y[c], 1e-12);
      }
    }
  }
}

TEST(RepulsionKernel, PlaneStepMovesAlongTheTangent)
{
  // Particle 0 at the origin of the plane z = 0, neighbours at x < 0 only.
  std::vector<double> points = { 0, 0, 0 };
  std::vector<double> normals = { 0, 0, 1 };
  for (int i = 1; i <= 3; ++i)
  {
    for (int j = -3; j <= 3; ++j)
    {
      points.insert(points.end(), { -0.04 * i, 0.04 * j, 0.0 });
      normals.insert(normals.end(), { 0.0, 0.0, 1.0 });
    }
  }
  const AllParticles all(points.size() / 3);
  const double h = 0.2;
  const std::vector<double> density = Densities(points, all, h);
  double l[3];
  ASSERT_TRUE(pcc::WLOPRepulsion(points.data(), 0,
    pcc::Neighbors(points.data(), all.Ids.data(), all.Ids.size()), density.data(), h, 0.45, l));
  EXPECT_NEAR(l[1], 0.0, 1e-15);
  for (auto mode : { pcc::RepulsionAngleMode::ArcLength, pcc::RepulsionAngleMode::AsPrinted })
  {
    pcc::RepulsionSettings settings;
    settings.SupportRadius = h;
    settings.AverageSpacing = 1.0;
    settings.AngleMode = mode;
    double y[3];
    double m[3];
    ASSERT_EQ(pcc::RepulsionStep(0, points.data(), normals.data(), density.data(),
                all.Of(points.data()), normals.data(), all.At(points.data()), settings, y, m),
      pcc::RepulsionOutcome::Moved);
    EXPECT_NEAR(y[0], l[0] / pcc::RepulsionAngleDivisor(mode), 1e-15);
    EXPECT_NEAR(y[1], 0.0, 1e-15);
    EXPECT_EQ(y[2], 0.0);
    EXPECT_EQ(m[2], 1.0);
  }
}

// The quadric's choice carried from step to step (RepulsionStep's `anisotropic`): on the tube a
// quadric step reports the quadric (its curvatures are 0 and 4), and the next step taken with
// that choice is the step that fits the quadric afresh to decide, to the last bit; a forced
// sphere step differs, and after it the choice is unknown again. On the sphere the step is the
// sphere's and the choice stays unknown.
TEST(RepulsionKernel, AnisotropyIsCarriedToTheNextStep)
{
  const auto doubles = [](const std::vector<float>& v)
  { return std::vector<double>(v.begin(), v.end()); };
  pcc::RepulsionSettings settings;
  settings.SupportRadius = 0.18;
  settings.AverageSpacing = 0.09;
  settings.NumberOfProjections = 2;
  settings.Surface = pcc::RepulsionSurface::Quadric;
  const auto step = [&](const std::vector<double>& xyz, const std::vector<double>& normals,
                      const std::vector<double>& surface, std::int64_t i, signed char& choice,
                      double y[3], double m[3])
  {
    const AllParticles all(xyz.size() / 3);
    const std::vector<double> density = Densities(xyz, all, settings.SupportRadius);
    return pcc::RepulsionStep(i, xyz.data(), normals.data(), density.data(), all.Of(xyz.data()),
      normals.data(), all.At(surface.data()), settings, y, m, &choice);
  };

  vtkSmartPointer<vtkPolyData> tube = TubeWithBand();
  std::vector<double> xyz = PointsOf(tube);
  std::vector<double> normals = doubles(NormalsOf(tube));
  const std::vector<double> surface = xyz;
  // A particle on the band's rim: pushed into the band.
  std::int64_t rim = -1;
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(xyz.size() / 3) && rim < 0; ++i)
  {
    const double phi = std::atan2(xyz[3 * i + 2], xyz[3 * i + 1]);
    if (std::abs(std::abs(xyz[3 * i]) - 0.3) < 0.03 && phi > 0.5 && phi < 2.5)
    {
      rim = i;
    }
  }
  ASSERT_GE(rim, 0);
  signed char choice = -1;
  double y[3];
  double m[3];
  ASSERT_EQ(step(xyz, normals, surface, rim, choice, y, m), pcc::RepulsionOutcome::Moved);
  EXPECT_EQ(choice, 1);
  std::copy_n(y, 3, &xyz[3 * rim]);
  std::copy_n(m, 3, &normals[3 * rim]);
  signed char carried = 1;
  signed char fresh = -1;
  signed char sphere = 0;
  double yCarried[3], mCarried[3], yFresh[3], mFresh[3], ySphere[3], mSphere[3];
  ASSERT_EQ(
    step(xyz, normals, surface, rim, carried, yCarried, mCarried), pcc::RepulsionOutcome::Moved);
  ASSERT_EQ(step(xyz, normals, surface, rim, fresh, yFresh, mFresh), pcc::RepulsionOutcome::Moved);
  ASSERT_EQ(
    step(xyz, normals, surface, rim, sphere, ySphere, mSphere), pcc::RepulsionOutcome::Moved);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_EQ(yCarried[c], yFresh[c]);
    EXPECT_EQ(mCarried[c], mFresh[c]);
  }
  EXPECT_EQ(carried, 1);
  EXPECT_EQ(fresh, 1);
  EXPECT_EQ(sphere, -1);
  EXPECT_GT(std::sqrt(vtkMath::Distance2BetweenPoints(ySphere, yFresh)), 1e-6);

  vtkSmartPointer<vtkPolyData> ball = SphereWithCapHole(2000, 30.0 * Degree);
  const std::vector<double> ballXyz = PointsOf(ball);
  const std::vector<double> ballNormals = doubles(NormalsOf(ball));
  signed char ballChoice = -1;
  ASSERT_EQ(step(ballXyz, ballNormals, ballXyz, 0, ballChoice, y, m), pcc::RepulsionOutcome::Moved);
  EXPECT_EQ(ballChoice, -1);
}

TEST(RepulsionKernel, StaysWithoutRepulsionOrWithADegenerateFit)
{
  pcc::RepulsionSettings settings;
  settings.SupportRadius = 0.2;
  settings.AverageSpacing = 0.1;
  double y[3];
  double m[3];
  // Alone: nothing repels.
  {
    const std::vector<double> points = { 0, 0, 0, 5, 0, 0, 0, 5, 0 };
    const std::vector<double> normals = { 0, 0, 1, 0, 0, 1, 0, 0, 1 };
    const AllParticles all(3);
    const std::vector<double> density = Densities(points, all, 0.2);
    EXPECT_EQ(pcc::RepulsionStep(0, points.data(), normals.data(), density.data(),
                all.Of(points.data()), normals.data(), all.At(points.data()), settings, y, m),
      pcc::RepulsionOutcome::NoRepulsion);
    EXPECT_EQ(y[0], 0.0);
    EXPECT_EQ(m[2], 1.0);
  }
  // Collinear neighbours: the fit is degenerate.
  {
    std::vector<double> points;
    std::vector<double> normals;
    for (int i = 0; i < 6; ++i)
    {
      points.insert(points.end(), { 0.03 * i, 0.0, 0.0 });
      normals.insert(normals.end(), { 0.0, 0.0, 1.0 });
    }
    const AllParticles all(6);
    const std::vector<double> density = Densities(points, all, 0.2);
    EXPECT_EQ(pcc::RepulsionStep(0, points.data(), normals.data(), density.data(),
                all.Of(points.data()), normals.data(), all.At(points.data()), settings, y, m),
      pcc::RepulsionOutcome::Degenerate);
    EXPECT_EQ(y[0], 0.0);
    EXPECT_EQ(y[1], 0.0);
    EXPECT_EQ(y[2], 0.0);
  }
}

// --- Filter -------------------------------------------------------------------------------

TEST(APSSRepulsion, SphereCapHoleShrinksOnTheSphere)
{
  vtkSmartPointer<vtkPolyData> sphere = SphereWithCapHole(4000, 40.0 * Degree);
  const SphereFigures before = MeasureSphere(sphere);
  vtkNew<vtkAPSSRepulsion> repulsion;
  repulsion->SetInputData(sphere);
  repulsion->Update();
  vtkPolyData* out = repulsion->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), sphere->GetNumberOfPoints());
  const SphereFigures after = MeasureSphere(out);
  std::printf("sphere cap: %lld particles, Lavg %.4f, h %.4f; pole cap %.2f -> %.2f deg, largest "
              "empty %.2f -> %.2f deg, max ||x| - 1| %.2e, normal error %.2e rad, spacing min/mean "
              "%.3f -> %.3f, largest move %.4f (%.3f Lavg), stuck %lld\n",
    static_cast<long long>(out->GetNumberOfPoints()), repulsion->GetComputedAverageSpacing(),
    repulsion->GetComputedSupportRadius(), before.PoleCap / Degree, after.PoleCap / Degree,
    before.LargestEmpty / Degree, after.LargestEmpty / Degree, after.RadialError, after.NormalError,
    before.MinimumSpacing / before.MeanSpacing, after.MinimumSpacing / after.MeanSpacing,
    repulsion->GetLargestMove(),
    repulsion->GetLargestMove() / repulsion->GetComputedAverageSpacing(),
    static_cast<long long>(repulsion->GetNumberOfStuckParticles()));
  EXPECT_NEAR(before.PoleCap, 40.0 * Degree, 0.5 * Degree);
  // Measured 40.0 -> 31.2 degrees (docs/ALGORITHM.md).
  EXPECT_LT(after.PoleCap, before.PoleCap - 5.0 * Degree);
  EXPECT_LT(after.LargestEmpty, before.LargestEmpty - 5.0 * Degree);
  EXPECT_LT(after.RadialError, 1e-3);
  EXPECT_LT(after.NormalError, 1e-3);
  EXPECT_NEAR(
    repulsion->GetComputedSupportRadius(), 2.0 * repulsion->GetComputedAverageSpacing(), 1e-15);
  EXPECT_EQ(repulsion->GetNumberOfIterationsRun(), 40);
  EXPECT_GT(repulsion->GetLargestMove(), 0.0);
  // A turn moves a particle by at most Lavg / (2 pi) along the sphere.
  EXPECT_LE(
    repulsion->GetLargestMove(), repulsion->GetComputedAverageSpacing() / (2.0 * Pi) + 1e-9);
  EXPECT_EQ(repulsion->GetNumberOfStuckParticles(), 0);
}

TEST(APSSRepulsion, PlaneHoleShrinksInThePlane)
{
  const PlaneFrame frame;
  vtkSmartPointer<vtkPolyData> plane = PlaneWithHole(frame, 0.04, 0.3);
  const PlaneFigures before = MeasurePlane(plane, frame);
  vtkNew<vtkAPSSRepulsion> repulsion;
  repulsion->SetInputData(plane);
  repulsion->Update();
  vtkPolyData* out = repulsion->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), plane->GetNumberOfPoints());
  const PlaneFigures after = MeasurePlane(out, frame);
  std::printf("plane hole: %lld particles, Lavg %.4f; hole radius %.4f -> %.4f, largest empty "
              "%.4f -> %.4f, off the plane %.2e, spacing min/mean %.3f -> %.3f, largest move "
              "%.4f\n",
    static_cast<long long>(out->GetNumberOfPoints()), repulsion->GetComputedAverageSpacing(),
    before.HoleRadius, after.HoleRadius, before.LargestEmpty, after.LargestEmpty, after.OffPlane,
    before.MinimumSpacing / before.MeanSpacing, after.MinimumSpacing / after.MeanSpacing,
    repulsion->GetLargestMove());
  // Measured 0.304 -> 0.157 (docs/ALGORITHM.md).
  EXPECT_GT(before.HoleRadius, 0.3);
  EXPECT_LT(after.HoleRadius, before.HoleRadius - 0.08);
  EXPECT_LT(after.LargestEmpty, before.LargestEmpty - 0.08);
  // The normals are float: the fitted planes tilt by up to ~1e-8 rad, the particles leave the
  // plane by about that much times their travel.
  EXPECT_LT(after.OffPlane, 1e-7);
  // The normals stay the plane's.
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double m[3];
    normals->GetTuple(i, m);
    EXPECT_NEAR(vtkMath::Dot(m, frame.N), 1.0, 1e-6) << i;
  }
}

// A plate thinner than h: two sheets 0.05 apart (h = 0.16) with opposite normals, a hole in the
// top sheet only. Near the hole the top sheet's particles have more of the bottom sheet's within
// h than of their own; a fit to both would pull them towards the bottom. The fits read only the
// points that face the particle's way, so each sheet's particles stay on it exactly (sphere and
// quadric fits), while the hole shrinks.
TEST(APSSRepulsion, TheSheetsOfAThinPlateStayApart)
{
  constexpr double Thickness = 0.05;
  for (const bool quadric : { false, true })
  {
    PlaneFrame top;
    std::copy_n(std::array<double, 3>{ 0.0, 0.0, 0.5 * Thickness }.data(), 3, top.Origin);
    std::copy_n(std::array<double, 3>{ 1.0, 0.0, 0.0 }.data(), 3, top.U);
    std::copy_n(std::array<double, 3>{ 0.0, 1.0, 0.0 }.data(), 3, top.V);
    std::copy_n(std::array<double, 3>{ 0.0, 0.0, 1.0 }.data(), 3, top.N);
    PlaneFrame bottom = top;
    bottom.Origin[2] = -0.5 * Thickness;
    std::swap(bottom.U[0], bottom.U[1]);
    std::swap(bottom.V[0], bottom.V[1]);
    bottom.N[2] = -1.0;
    const std::vector<double> topXYZ = PointsOf(PlaneWithHole(top, 0.04, 0.3));
    const std::vector<double> bottomXYZ = PointsOf(PlaneWithHole(bottom, 0.04, 0.0));
    std::vector<double> xyz = topXYZ;
    xyz.insert(xyz.end(), bottomXYZ.begin(), bottomXYZ.end());
    std::vector<double> normals;
    for (std::size_t i = 0; i < xyz.size() / 3; ++i)
    {
      normals.insert(normals.end(), { 0.0, 0.0, i < topXYZ.size() / 3 ? 1.0 : -1.0 });
    }
    vtkSmartPointer<vtkPolyData> plate = Particles(xyz, normals);
    const PlaneFigures before = MeasurePlane(Particles(topXYZ, {}), top);
    vtkNew<vtkAPSSRepulsion> repulsion;
    repulsion->SetInputData(plate);
    repulsion->SetSupportRadius(0.16);
    repulsion->SetAverageSpacing(0.04);
    if (quadric)
    {
      repulsion->SetSurfaceFitToQuadric();
    }
    repulsion->Update();
    vtkPolyData* out = repulsion->GetOutput();
    ASSERT_EQ(out->GetNumberOfPoints(), plate->GetNumberOfPoints());
    double off = 0.0;
    vtkIdType onTop = 0;
    std::vector<double> topAfter;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double x[3];
      out->GetPoint(i, x);
      const bool isTop = static_cast<std::size_t>(i) < topXYZ.size() / 3;
      off = std::max(off, std::abs(x[2] - (isTop ? 0.5 : -0.5) * Thickness));
      if (isTop)
      {
        topAfter.insert(topAfter.end(), x, x + 3);
        ++onTop;
      }
    }
    const PlaneFigures after = MeasurePlane(Particles(topAfter, {}), top);
    std::printf("thin plate (%s): off its sheet %.2e, top hole radius %.4f -> %.4f\n",
      quadric ? "quadric" : "sphere", off, before.HoleRadius, after.HoleRadius);
    EXPECT_EQ(onTop, static_cast<vtkIdType>(topXYZ.size() / 3));
    EXPECT_LT(off, 1e-6);
    EXPECT_LT(after.HoleRadius, before.HoleRadius - 0.05);
  }
}

TEST(APSSRepulsion, ArcLengthReadingMovesTwoPiTimesFarther)
{
  // One iteration from the same particles: on a plane each move is min{|l'|, Lavg} / k exactly.
  const PlaneFrame frame;
  vtkSmartPointer<vtkPolyData> plane = PlaneWithHole(frame, 0.04, 0.3);
  double largest[2];
  for (int mode : { vtkAPSSRepulsion::AS_PRINTED, vtkAPSSRepulsion::ARC_LENGTH })
  {
    vtkNew<vtkAPSSRepulsion> repulsion;
    repulsion->SetInputData(plane);
    repulsion->SetNumberOfIterations(1);
    repulsion->SetAngleMode(mode);
    repulsion->Update();
    largest[mode] = repulsion->GetLargestMove();
  }
  EXPECT_GT(largest[0], 0.0);
  EXPECT_NEAR(largest[1] / largest[0], 2.0 * Pi, 1e-6);
}

TEST(APSSRepulsion, DeadAndFrozenParticlesDoNotMove)
{
  vtkSmartPointer<vtkPolyData> sphere = SphereWithCapHole(4000, 40.0 * Degree);
  const vtkIdType n = sphere->GetNumberOfPoints();
  // Normals slightly off unit length, so a re-normalised copy would differ.
  vtkFloatArray* normals = vtkFloatArray::SafeDownCast(sphere->GetPointData()->GetNormals());
  for (vtkIdType i = 0; i < 3 * n; ++i)
  {
    normals->SetValue(i, 0.999f * normals->GetValue(i));
  }
  vtkNew<vtkUnsignedCharArray> alive;
  alive->SetName("Alive");
  vtkNew<vtkUnsignedCharArray> frozen;
  frozen->SetName("Frozen");
  for (vtkIdType i = 0; i < n; ++i)
  {
    alive->InsertNextValue(i % 3 == 1 ? 0 : 1);
    frozen->InsertNextValue(i % 5 == 2 ? 1 : 0);
  }
  sphere->GetPointData()->AddArray(alive);
  sphere->GetPointData()->AddArray(frozen);
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  for (vtkIdType i = 0; i < n; ++i)
  {
    label->InsertNextValue(static_cast<int>(7 * i));
  }
  sphere->GetPointData()->AddArray(label);

  vtkNew<vtkAPSSRepulsion> repulsion;
  repulsion->SetInputData(sphere);
  repulsion->Update();
  vtkPolyData* out = repulsion->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), n);
  vtkPointData* pd = out->GetPointData();
  ASSERT_NE(pd->GetArray("Alive"), nullptr);
  ASSERT_NE(pd->GetArray("Frozen"), nullptr);
  ASSERT_NE(pd->GetArray("Label"), nullptr);
  ASSERT_NE(vtkFloatArray::SafeDownCast(pd->GetNormals()), nullptr);
  EXPECT_STREQ(pd->GetNormals()->GetName(), "Normals");
  EXPECT_EQ(pd->GetNumberOfArrays(), 4);
  EXPECT_EQ(out->GetNumberOfVerts(), n);
  const std::vector<float> outNormals = NormalsOf(out);
  int kept = 0;
  int moved = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double before[3];
    double after[3];
    sphere->GetPoint(i, before);
    out->GetPoint(i, after);
    EXPECT_EQ(pd->GetArray("Label")->GetComponent(i, 0), 7.0 * i);
    const bool still = std::memcmp(before, after, sizeof(before)) == 0;
    if (i % 3 == 1 || i % 5 == 2)
    {
      EXPECT_TRUE(still) << i;
      EXPECT_EQ(std::memcmp(&outNormals[3 * i], normals->GetPointer(3 * i), 3 * sizeof(float)), 0)
        << i;
      ++kept;
    }
    else
    {
      moved += still ? 0 : 1;
    }
  }
  EXPECT_GT(kept, 0);
  std::printf("masks: %d kept, %d of %lld free particles moved\n", kept, moved,
    static_cast<long long>(n) - kept);
  EXPECT_GT(moved, 100);
}

TEST(APSSRepulsion, BucketWalkEqualsBruteForce)
{
  // The filter's bucket walks and gathered surface neighbourhoods against the kernel over every
  // particle as candidates, two Jacobi iterations on the fixed incoming surface: the same
  // positions to rounding. ARC_LENGTH moves farther than the gather's margin (the fallback walk);
  // the masks leave a minority movable (the densities of only their neighbours are computed);
  // a "Confidence" array reaches the fits in the order of the sorted surface.
  const auto check = [](vtkPolyData* cloud, double h, double lavg, int mode, bool masked,
                       int fit = vtkAPSSRepulsion::SPHERE_FIT, bool confident = false,
                       double tolerance = 0.0)
  {
    const vtkIdType n = cloud->GetNumberOfPoints();
    std::vector<unsigned char> movable(static_cast<std::size_t>(n), 1);
    vtkNew<vtkPolyData> input;
    input->ShallowCopy(cloud);
    std::vector<double> confidence;
    if (confident)
    {
      vtkNew<vtkDoubleArray> array;
      array->SetName("Confidence");
      for (vtkIdType i = 0; i < n; ++i)
      {
        pcc::CounterRandom random(43, 0, static_cast<std::uint64_t>(i));
        confidence.push_back(std::exp(-10.0 * random.Uniform(0.0, 1.0)));
        array->InsertNextValue(confidence.back());
      }
      input->GetPointData()->AddArray(array);
    }
    if (masked)
    {
      vtkNew<vtkUnsignedCharArray> alive;
      alive->SetName("Alive");
      for (vtkIdType i = 0; i < n; ++i)
      {
        movable[i] = i % 4 == 0 ? 1 : 0;
        alive->InsertNextValue(movable[i]);
      }
      input->GetPointData()->AddArray(alive);
    }
    vtkNew<vtkAPSSRepulsion> repulsion;
    repulsion->SetInputData(input);
    repulsion->SetSupportRadius(h);
    repulsion->SetAverageSpacing(lavg);
    repulsion->SetAngleMode(mode);
    repulsion->SetSurfaceFit(fit);
    repulsion->SetNumberOfIterations(2);
    repulsion->SetProjectionTolerance(tolerance);
    repulsion->Update();
    ASSERT_EQ(repulsion->GetOutput()->GetNumberOfPoints(), n);

    std::vector<double> xyz = PointsOf(cloud);
    std::vector<double> normals(xyz.size());
    for (vtkIdType i = 0; i < n; ++i)
    {
      cloud->GetPointData()->GetNormals()->GetTuple(i, &normals[3 * i]);
      const double length = vtkMath::Norm(&normals[3 * i]);
      for (int c = 0; c < 3; ++c)
      {
        normals[3 * i + c] /= length;
      }
    }
    const std::vector<double> surface = xyz;
    const std::vector<double> surfaceNormals = normals;
    const AllParticles all(static_cast<std::size_t>(n));
    pcc::RepulsionSettings settings;
    settings.SupportRadius = h;
    settings.RepulsionMu = repulsion->GetRepulsionMu();
    settings.AverageSpacing = lavg;
    settings.AngleMode = mode == vtkAPSSRepulsion::ARC_LENGTH ? pcc::RepulsionAngleMode::ArcLength
                                                              : pcc::RepulsionAngleMode::AsPrinted;
    settings.NumberOfProjections = repulsion->GetNumberOfProjections();
    settings.ProjectionTolerance = tolerance * h;
    settings.Surface = fit == vtkAPSSRepulsion::QUADRIC_FIT ? pcc::RepulsionSurface::Quadric
                                                            : pcc::RepulsionSurface::Sphere;
    std::vector<signed char> anisotropic(static_cast<std::size_t>(n), -1);
    for (int iteration = 0; iteration < 2; ++iteration)
    {
      const std::vector<double> density = Densities(xyz, all, h);
      std::vector<double> next = xyz;
      std::vector<double> nextNormals = normals;
      for (vtkIdType i = 0; i < n; ++i)
      {
        if (movable[i])
        {
          pcc::RepulsionStep(i, xyz.data(), normals.data(), density.data(), all.Of(xyz.data()),
            pcc::APSSPoints(surfaceNormals.data(), confident ? confidence.data() : nullptr),
            all.At(surface.data()), settings, &next[3 * i], &nextNormals[3 * i], &anisotropic[i]);
        }
      }
      xyz.swap(next);
      normals.swap(nextNormals);
    }
    const std::vector<double> got = PointsOf(repulsion->GetOutput());
    double worst = 0.0;
    double largestMove = 0.0;
    for (std::size_t k = 0; k < got.size(); ++k)
    {
      worst = std::max(worst, std::abs(got[k] - xyz[k]));
      largestMove = std::max(largestMove, std::abs(got[k] - surface[k]));
    }
    EXPECT_LT(worst, 1e-12 * h);
    EXPECT_GT(largestMove, 1e-3 * h);
    std::printf("largest move %g h, worst %g h\n", largestMove / h, worst / h);
    const std::vector<float> gotNormals = NormalsOf(repulsion->GetOutput());
    double worstNormal = 0.0;
    for (std::size_t k = 0; k < gotNormals.size(); ++k)
    {
      worstNormal = std::max(worstNormal, std::abs(gotNormals[k] - normals[k]));
    }
    EXPECT_LT(worstNormal, 1e-6);
  };
  vtkSmartPointer<vtkPolyData> sphere = SphereWithCapHole(3000, 40.0 * Degree);
  check(sphere, 0.2, 0.1, vtkAPSSRepulsion::AS_PRINTED, false);
  check(sphere, 0.2, 0.1, vtkAPSSRepulsion::ARC_LENGTH, true);
  // Up to 0.25 h off the sphere: the projections move farther than the margin.
  vtkNew<vtkPoints> noisy;
  noisy->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
  {
    pcc::CounterRandom random(41, 0, static_cast<std::uint64_t>(i));
    double x[3];
    sphere->GetPoint(i, x);
    const double scale = 1.0 + 0.05 * random.Uniform(-1.0, 1.0);
    noisy->InsertNextPoint(scale * x[0], scale * x[1], scale * x[2]);
  }
  vtkNew<vtkPolyData> rough;
  rough->ShallowCopy(sphere);
  rough->SetPoints(noisy);
  check(rough, 0.2, 0.1, vtkAPSSRepulsion::AS_PRINTED, false);
  check(rough, 0.2, 0.1, vtkAPSSRepulsion::AS_PRINTED, true, vtkAPSSRepulsion::QUADRIC_FIT);
  check(rough, 0.2, 0.1, vtkAPSSRepulsion::AS_PRINTED, false, vtkAPSSRepulsion::SPHERE_FIT, true);
  // The composite's projection tolerance, on both surfaces.
  check(
    rough, 0.2, 0.1, vtkAPSSRepulsion::AS_PRINTED, true, vtkAPSSRepulsion::SPHERE_FIT, false, 1e-3);
  const PlaneFrame frame;
  vtkSmartPointer<vtkPolyData> plane = PlaneWithHole(frame, 0.04, 0.3);
  check(plane, 0.15, 0.075, vtkAPSSRepulsion::AS_PRINTED, true);
  check(plane, 0.15, 0.075, vtkAPSSRepulsion::ARC_LENGTH, false, vtkAPSSRepulsion::QUADRIC_FIT);
  // Where the quadric moves the particles (on the sphere and the plane it hands them to the
  // sphere: they are isotropic).
  check(
    TubeWithBand(), 0.18, 0.09, vtkAPSSRepulsion::AS_PRINTED, true, vtkAPSSRepulsion::QUADRIC_FIT);
  check(TubeWithBand(), 0.18, 0.09, vtkAPSSRepulsion::AS_PRINTED, true,
    vtkAPSSRepulsion::QUADRIC_FIT, true);
  check(TubeWithBand(), 0.18, 0.09, vtkAPSSRepulsion::AS_PRINTED, true,
    vtkAPSSRepulsion::QUADRIC_FIT, true, 1e-3);
}

// A tube of radius 0.25 (the trefoil's) with h near its radius, and a band cut across it: the
// fronts move along the tube's axis, where its curvature is 0, and across, where it is 4. The
// paper's sphere takes about their mean and carries the fronts off the tube; the quadric keeps
// both. Measured (h = 0.18, 40 iterations; error = largest | |x - axis| - 0.25 | of the
// particles near the band): sphere 0.0284, quadric 0.0041; particles inside the band 46 and 47.
TEST(APSSRepulsion, TubeBandStaysOnTheTubeWithTheQuadric)
{
  const double radius = TubeRadius;
  vtkSmartPointer<vtkPolyData> tube = TubeWithBand();
  const auto run = [&](int fit, double& error, int& filled)
  {
    vtkNew<vtkAPSSRepulsion> repulsion;
    repulsion->SetInputData(tube);
    repulsion->SetSurfaceFit(fit);
    repulsion->Update();
    EXPECT_NEAR(repulsion->GetComputedSupportRadius(), 0.18, 0.01);
    const std::vector<double> out = PointsOf(repulsion->GetOutput());
    error = 0.0;
    filled = 0;
    for (std::size_t k = 0; k < out.size(); k += 3)
    {
      const double phi = std::fmod(std::atan2(out[k + 2], out[k + 1]) + 2.0 * Pi, 2.0 * Pi);
      // Near the band only: the tube's open ends grow too.
      if (std::abs(out[k]) < 0.5)
      {
        error = std::max(error, std::abs(std::hypot(out[k + 1], out[k + 2]) - radius));
      }
      filled += InTubeBand(out[k], phi);
    }
  };
  double sphereError = 0.0;
  double quadricError = 0.0;
  int sphereFilled = 0;
  int quadricFilled = 0;
  run(vtkAPSSRepulsion::SPHERE_FIT, sphereError, sphereFilled);
  run(vtkAPSSRepulsion::QUADRIC_FIT, quadricError, quadricFilled);
  std::printf("tube band: largest error sphere %.4f, quadric %.4f; in the band %d, %d\n",
    sphereError, quadricError, sphereFilled, quadricFilled);
  EXPECT_GT(sphereError, 0.015);
  EXPECT_LT(quadricError, 0.008);
  EXPECT_LT(quadricError, 0.25 * sphereError);
  EXPECT_GT(quadricFilled, 20);
  EXPECT_GE(quadricFilled, sphereFilled * 8 / 10);
}

TEST(APSSRepulsion, SameOutputForOneAndTwoThreads)
{
  vtkSmartPointer<vtkPolyData> sphere = SphereWithCapHole(4000, 40.0 * Degree);
  std::vector<std::vector<double>> points;
  std::vector<std::vector<float>> normals;
  for (int threads : { 1, 2 })
  {
    vtkSMPTools::Initialize(threads);
    vtkNew<vtkAPSSRepulsion> repulsion;
    repulsion->SetInputData(sphere);
    repulsion->SetNumberOfIterations(4);
    repulsion->Update();
    points.push_back(PointsOf(repulsion->GetOutput()));
    normals.push_back(NormalsOf(repulsion->GetOutput()));
  }
  vtkPointCloudUtilities::ConfigureThreads(0);
  ASSERT_EQ(points[0].size(), 3u * static_cast<std::size_t>(sphere->GetNumberOfPoints()));
  EXPECT_EQ(points[0], points[1]);
  EXPECT_EQ(normals[0], normals[1]);
}

TEST(APSSRepulsion, ZeroIterationsAndDegenerateInputKeepTheParticles)
{
  vtkSmartPointer<vtkPolyData> sphere = SphereWithCapHole(500, 40.0 * Degree);
  vtkNew<vtkAPSSRepulsion> repulsion;
  ErrorCounter errors(repulsion);
  repulsion->SetInputData(sphere);
  repulsion->SetNumberOfIterations(0);
  repulsion->Update();
  EXPECT_EQ(PointsOf(repulsion->GetOutput()), PointsOf(sphere));
  EXPECT_EQ(NormalsOf(repulsion->GetOutput()), NormalsOf(sphere));
  EXPECT_GT(repulsion->GetComputedAverageSpacing(), 0.0);

  // Collinear particles: every fit is degenerate, nobody moves, no error.
  std::vector<double> line;
  std::vector<double> up;
  for (int i = 0; i < 50; ++i)
  {
    line.insert(line.end(), { 0.01 * i, 0.02 * i, -0.01 * i });
    up.insert(up.end(), { 0.0, 0.0, 1.0 });
  }
  vtkSmartPointer<vtkPolyData> collinear = Particles(line, up);
  repulsion->SetInputData(collinear);
  repulsion->SetNumberOfIterations(3);
  repulsion->Update();
  EXPECT_EQ(errors.Count, 0);
  EXPECT_EQ(PointsOf(repulsion->GetOutput()), line);
  // Stuck, except where the repulsion of the evenly spaced neighbours cancels exactly.
  EXPECT_GT(repulsion->GetNumberOfStuckParticles(), 40);
  EXPECT_EQ(repulsion->GetLargestMove(), 0.0);
}

TEST(APSSRepulsion, BadInputGivesErrorAndEmptyOutput)
{
  vtkNew<vtkAPSSRepulsion> repulsion;
  ErrorCounter errors(repulsion);
  int expected = 0;
  const auto check = [&](vtkPolyData* input, const char* what)
  {
    repulsion->SetInputData(input);
    repulsion->Update();
    EXPECT_EQ(errors.Count, ++expected) << what;
    EXPECT_EQ(repulsion->GetOutput()->GetNumberOfPoints(), 0) << what;
  };
  vtkNew<vtkPolyData> empty;
  check(empty, "empty");
  check(Particles({ 0, 0, 0, 1, 0, 0 }, { 0, 0, 1, 0, 0, 1 }), "two particles");

  vtkSmartPointer<vtkPolyData> good = SphereWithCapHole(300, 40.0 * Degree);
  const std::vector<double> xyz = PointsOf(good);
  check(Particles(xyz, {}), "no normals");

  // Normals under another name, not active: not found either.
  vtkSmartPointer<vtkPolyData> renamed = SphereWithCapHole(300, 40.0 * Degree);
  vtkSmartPointer<vtkDataArray> n = renamed->GetPointData()->GetNormals();
  renamed->GetPointData()->RemoveArray("Normals");
  n->SetName("n");
  renamed->GetPointData()->AddArray(n);
  check(renamed, "normals not active and not named Normals");

  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> bad = xyz;
  bad[7] = nan;
  check(Particles(bad, xyz), "NaN coordinate");
  std::vector<double> badNormals = xyz;
  badNormals[4] = nan;
  check(Particles(xyz, badNormals), "NaN normal");
  std::vector<double> zero = xyz;
  zero[0] = zero[1] = zero[2] = 0.0;
  check(Particles(xyz, zero), "zero normal");

  std::vector<double> same;
  std::vector<double> up;
  for (int i = 0; i < 1000; ++i)
  {
    same.insert(same.end(), { 0.5, -1.0, 2.0 });
    up.insert(up.end(), { 0.0, 0.0, 1.0 });
  }
  check(Particles(same, up), "identical particles");

  vtkSmartPointer<vtkPolyData> shortMask = SphereWithCapHole(300, 40.0 * Degree);
  vtkNew<vtkUnsignedCharArray> alive;
  alive->SetName("Alive");
  alive->SetNumberOfValues(10);
  alive->Fill(1);
  shortMask->GetPointData()->AddArray(alive);
  check(shortMask, "short Alive array");

  // The cap-hole sphere with a double array `name` of `components` components, all `value`
  // (replacing an array of that name).
  const auto withArray = [](const char* name, int components, double value)
  {
    vtkSmartPointer<vtkPolyData> particles = SphereWithCapHole(300, 40.0 * Degree);
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(particles->GetNumberOfPoints());
    array->Fill(value);
    particles->GetPointData()->RemoveArray(name);
    particles->GetPointData()->AddArray(array);
    return particles;
  };
  for (const double value : { 0.0, 1.5, std::numeric_limits<double>::quiet_NaN() })
  {
    vtkSmartPointer<vtkPolyData> badConfidence = withArray("Confidence", 1, 0.5);
    vtkDoubleArray::SafeDownCast(badConfidence->GetPointData()->GetArray("Confidence"))
      ->SetValue(7, value);
    check(badConfidence, "a Confidence of 0, above 1 or NaN");
  }
  check(withArray("Confidence", 2, 0.5), "a Confidence with 2 components");
  check(withArray("Normals", 2, 1.0), "normals with 2 components");

  // And a good input afterwards works again.
  repulsion->SetInputData(good);
  repulsion->Update();
  EXPECT_EQ(errors.Count, expected);
  EXPECT_EQ(repulsion->GetOutput()->GetNumberOfPoints(), good->GetNumberOfPoints());
}

// --- The experiment behind the reading of eq. (5) ------------------------------------------
// Run by hand: TestAPSSRepulsion --gtest_also_run_disabled_tests --gtest_filter=*Experiment*.
// Both readings on both holes, one iteration at a time (h and Lavg fixed from the input, so the
// chain equals one run of as many iterations), printing a Markdown table.

// Among the particles of the region around the hole (at the start of the two iterations) that
// move by more than 0.05 Lavg in both of two consecutive iterations, how many turn back (the two
// moves at more than 90 degrees): oscillation. Returns "reversed of moving".
template<typename Region>
std::string Reversals(const std::vector<double>& a, const std::vector<double>& b,
  const std::vector<double>& c, double threshold, const Region& region)
{
  int moving = 0;
  int reversed = 0;
  for (std::size_t i = 0; i < a.size(); i += 3)
  {
    if (!region.InRegion(&a[i]))
    {
      continue;
    }
    const double d1[3] = { b[i] - a[i], b[i + 1] - a[i + 1], b[i + 2] - a[i + 2] };
    const double d2[3] = { c[i] - b[i], c[i + 1] - b[i + 1], c[i + 2] - b[i + 2] };
    if (vtkMath::Norm(d1) > threshold && vtkMath::Norm(d2) > threshold)
    {
      ++moving;
      reversed += vtkMath::Dot(d1, d2) < 0.0 ? 1 : 0;
    }
  }
  return std::to_string(reversed) + " of " + std::to_string(moving);
}

template<typename Measure>
void RunExperiment(const char* name, vtkPolyData* input, Measure&& measure)
{
  vtkNew<vtkAPSSRepulsion> probe;
  probe->SetInputData(input);
  probe->SetNumberOfIterations(0);
  probe->Update();
  const double lavg = probe->GetComputedAverageSpacing();
  const double h = probe->GetComputedSupportRadius();
  std::printf("\n%s: %lld particles, Lavg %.4f, h %.4f\n", name,
    static_cast<long long>(input->GetNumberOfPoints()), lavg, h);
  std::printf(
    "| reading | iterations | %s | largest move near the hole (Lavg) | moves reversed |\n",
    measure.Header());
  std::printf("|---|---|%s---|---|\n", measure.Separator());
  std::printf("| input | 0 | %s | | |\n", measure(input).c_str());
  for (auto mode : { vtkAPSSRepulsion::AS_PRINTED, vtkAPSSRepulsion::ARC_LENGTH })
  {
    vtkSmartPointer<vtkPolyData> current = input;
    std::vector<std::vector<double>> history = { PointsOf(input) };
    double largest = 0.0;
    std::string reversed = "0 of 0";
    std::string moves;
    std::string reversals;
    for (int iteration = 1; iteration <= 160; ++iteration)
    {
      vtkNew<vtkAPSSRepulsion> repulsion;
      repulsion->SetInputData(current);
      repulsion->SetNumberOfIterations(1);
      repulsion->SetSupportRadius(h);
      repulsion->SetAverageSpacing(lavg);
      repulsion->SetAngleMode(mode);
      repulsion->Update();
      current = vtkSmartPointer<vtkPolyData>::New();
      current->ShallowCopy(repulsion->GetOutput());
      history.push_back(PointsOf(current));
      if (history.size() >= 3)
      {
        reversed = Reversals(history[history.size() - 3], history[history.size() - 2],
          history.back(), 0.05 * lavg, measure);
        reversals += reversed + ", ";
      }
      // The largest move near the hole (the open border of the plane moves on regardless).
      double regionMove = 0.0;
      const std::vector<double>& from = history[history.size() - 2];
      for (std::size_t i = 0; i < from.size(); i += 3)
      {
        if (measure.InRegion(&from[i]))
        {
          regionMove = std::max(
            regionMove, std::sqrt(vtkMath::Distance2BetweenPoints(&from[i], &history.back()[i])));
        }
      }
      largest = std::max(largest, regionMove);
      char move[32];
      std::snprintf(move, sizeof(move), "%.3f ", regionMove / lavg);
      moves += move;
      if (iteration == 5 || iteration == 10 || iteration == 20 || iteration == 40 ||
        iteration == 80 || iteration == 160)
      {
        std::printf("| %s | %d | %s | %.3f (so far %.3f) | %s |\n",
          mode == vtkAPSSRepulsion::AS_PRINTED ? "as printed (2 pi)" : "arc length (no 2 pi)",
          iteration, measure(current).c_str(), regionMove / lavg, largest / lavg, reversed.c_str());
        if (repulsion->GetNumberOfStuckParticles() > 0)
        {
          std::printf("(%lld particles stuck)\n",
            static_cast<long long>(repulsion->GetNumberOfStuckParticles()));
        }
      }
    }
    std::printf("largest move near the hole per iteration (Lavg), %s: %s\n",
      mode == vtkAPSSRepulsion::AS_PRINTED ? "as printed" : "arc length", moves.c_str());
    std::printf("moves reversed per iteration, %s: %s\n",
      mode == vtkAPSSRepulsion::AS_PRINTED ? "as printed" : "arc length", reversals.c_str());
  }
}

// Particles within `radius` of the centre per unit area, over that of the ring radius..2 radius
// (plane), or in the cap per unit solid angle over the whole sphere's (sphere): 1 = filled to the
// surrounding density, above 1 = overfilled.
struct SphereMeasure
{
  double Cap;
  const char* Header() const
  {
    return "pole cap (deg) | largest empty (deg) | cap fill | max abs(r - 1) | min/mean spacing";
  }
  const char* Separator() const { return "---|---|---|---|---|"; }
  // Within 1.5 cap angles of the pole.
  bool InRegion(const double x[3]) const
  {
    return x[2] / vtkMath::Norm(x) > std::cos(1.5 * this->Cap);
  }
  std::string operator()(vtkPolyData* pd) const
  {
    const SphereFigures f = MeasureSphere(pd);
    int inside = 0;
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    {
      double x[3];
      pd->GetPoint(i, x);
      inside += x[2] / vtkMath::Norm(x) > std::cos(this->Cap) ? 1 : 0;
    }
    const double expected = pd->GetNumberOfPoints() * (1.0 - std::cos(this->Cap)) / 2.0;
    char text[256];
    std::snprintf(text, sizeof(text), "%.2f | %.2f | %.2f | %.1e | %.2f", f.PoleCap / Degree,
      f.LargestEmpty / Degree, inside / expected, f.RadialError, f.MinimumSpacing / f.MeanSpacing);
    return text;
  }
};

struct PlaneMeasure
{
  PlaneFrame Frame;
  double Hole;
  const char* Header() const
  {
    return "hole radius | largest empty | hole fill | off plane | min/mean spacing | outer border "
           "growth";
  }
  const char* Separator() const { return "---|---|---|---|---|---|"; }
  // Within twice the hole radius of its centre.
  bool InRegion(const double x[3]) const
  {
    double a, b, c;
    this->Frame.InPlane(x, a, b, c);
    return std::hypot(a, b) < 2.0 * this->Hole;
  }
  std::string operator()(vtkPolyData* pd) const
  {
    const PlaneFigures f = MeasurePlane(pd, this->Frame);
    int inside = 0;
    int ring = 0;
    double extent = 0.0;
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    {
      double x[3];
      pd->GetPoint(i, x);
      double a, b, c;
      this->Frame.InPlane(x, a, b, c);
      const double r = std::hypot(a, b);
      extent = std::max(extent, std::max(std::abs(a), std::abs(b)));
      inside += r < this->Hole ? 1 : 0;
      ring += r >= this->Hole && r < 2.0 * this->Hole ? 1 : 0;
    }
    // The ring has three times the hole's area.
    const double fill = ring > 0 ? 3.0 * inside / ring : 0.0;
    char text[256];
    std::snprintf(text, sizeof(text), "%.4f | %.4f | %.2f | %.1e | %.2f | %.3f", f.HoleRadius,
      f.LargestEmpty, fill, f.OffPlane, f.MinimumSpacing / f.MeanSpacing, extent - 1.0);
    return text;
  }
};

TEST(APSSRepulsion, DISABLED_AngleModeExperiment)
{
  vtkSmartPointer<vtkPolyData> sphere = SphereWithCapHole(4000, 40.0 * Degree);
  RunExperiment(
    "unit sphere without the 40-degree polar cap", sphere, SphereMeasure{ 40.0 * Degree });
  const PlaneFrame frame;
  vtkSmartPointer<vtkPolyData> plane = PlaneWithHole(frame, 0.04, 0.3);
  RunExperiment("plane [-1, 1]^2 (spacing 0.04) without the disc of radius 0.3", plane,
    PlaneMeasure{ frame, 0.3 });
}

} // namespace
