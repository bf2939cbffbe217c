// vtkOrientedNormalEstimation on scans with a known answer (vtkVirtualScanner's TrueNormals): a
// torus, a trefoil-knot tube, a thin plate (dense and sparse, where neighbourhoods span both
// sides) and the two-legged body, plus the orientation kernel's edge rule against Hoppe's, the
// modes, the quadric fit (at the edge of an open patch and on raw scans), small and degenerate
// inputs, bad input, abort, and determinism across thread counts.
#include "TestHelpers.h"
#include "vtkOrientedNormalEstimation.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSampleShapeSource.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVirtualScanner.h"

#include "Kernels/NormalOrientation.h"
#include "Kernels/Random.h"
#include "Kernels/Statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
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

vtkSmartPointer<vtkPolyData> Shape(int shape)
{
  vtkNew<vtkSampleShapeSource> source;
  source->SetShape(shape);
  source->Update();
  return source->GetOutput();
}

// A box 1 x thickness x 1 centred at the origin (thin along y, so the default front/back views
// face its two sheets): 12 triangles wound counter-clockwise seen from outside, so the scanner's
// normals (from the winding) point outward.
vtkSmartPointer<vtkPolyData> ThinPlate(double thickness)
{
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 8; ++i)
  {
    points->InsertNextPoint(
      (i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 * thickness : -0.5 * thickness, (i & 4) ? 0.5 : -0.5);
  }
  // Corner i has x = bit 0, y = bit 1, z = bit 2. Each face as a quad, counter-clockwise from
  // outside.
  const vtkIdType faces[6][4] = { { 0, 4, 6, 2 }, { 1, 3, 7, 5 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 2, 3, 1 }, { 4, 5, 7, 6 } };
  vtkNew<vtkCellArray> triangles;
  for (const auto& f : faces)
  {
    const vtkIdType first[3] = { f[0], f[1], f[2] };
    const vtkIdType second[3] = { f[0], f[2], f[3] };
    triangles->InsertNextCell(3, first);
    triangles->InsertNextCell(3, second);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(triangles);
  return mesh;
}

struct ScanSettings
{
  vtkIdType Points = 50000;
  int Views = 2;
  double Elevation = 0.0;
};

// A scan with the scanner's default (realistic) depth noise, 0.1 % of the diagonal.
vtkSmartPointer<vtkPolyData> Scan(vtkPolyData* mesh, const ScanSettings& settings)
{
  vtkNew<vtkVirtualScanner> scanner;
  scanner->SetInputData(mesh);
  scanner->SetTargetNumberOfPoints(settings.Points);
  scanner->SetNumberOfViews(settings.Views);
  scanner->SetElevation(settings.Elevation);
  scanner->Update();
  return scanner->GetOutput();
}

vtkSmartPointer<vtkPolyData> Estimate(vtkPolyData* cloud, vtkOrientedNormalEstimation* filter)
{
  filter->SetInputData(cloud);
  filter->Update();
  return filter->GetOutput();
}

vtkSmartPointer<vtkPolyData> Estimate(vtkPolyData* cloud)
{
  vtkNew<vtkOrientedNormalEstimation> filter;
  return Estimate(cloud, filter);
}

// Fraction of points whose normal (array `name` of `pd`) has a positive dot product with
// TrueNormals.
double Agreement(vtkPolyData* pd, const char* name = "Normals")
{
  vtkDataArray* normals = pd->GetPointData()->GetArray(name);
  vtkDataArray* truth = pd->GetPointData()->GetArray("TrueNormals");
  if (!normals || !truth || pd->GetNumberOfPoints() == 0)
  {
    return 0.0;
  }
  vtkIdType agree = 0;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double n[3], t[3];
    normals->GetTuple(i, n);
    truth->GetTuple(i, t);
    agree += (n[0] * t[0] + n[1] * t[1] + n[2] * t[2]) > 0.0 ? 1 : 0;
  }
  return static_cast<double>(agree) / pd->GetNumberOfPoints();
}

// The same on normals given as a vector of xyz triples.
double Agreement(vtkPolyData* pd, const std::vector<double>& normals)
{
  vtkDataArray* truth = pd->GetPointData()->GetArray("TrueNormals");
  vtkIdType agree = 0;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double t[3];
    truth->GetTuple(i, t);
    agree +=
      (normals[3 * i] * t[0] + normals[3 * i + 1] * t[1] + normals[3 * i + 2] * t[2]) > 0.0 ? 1 : 0;
  }
  return static_cast<double>(agree) / pd->GetNumberOfPoints();
}

// n points on a noisy plane z = height over [0, 1]^2.
vtkSmartPointer<vtkPolyData> NoisyPlane(vtkIdType n, double height, double sigma)
{
  std::vector<double> xyz;
  for (vtkIdType i = 0; i < n; ++i)
  {
    pcc::CounterRandom random(2, 0, static_cast<std::uint64_t>(i));
    xyz.insert(
      xyz.end(), { random.Uniform(), random.Uniform(), height + sigma * random.Gaussian() });
  }
  return Cloud(xyz);
}

class AbortAbove : public vtkCommand
{
public:
  static AbortAbove* New() { return new AbortAbove; }
  double Threshold = 0.0;
  void Execute(vtkObject* caller, unsigned long, void* data) override
  {
    if (*static_cast<double*>(data) > this->Threshold)
    {
      vtkAlgorithm::SafeDownCast(caller)->SetAbortExecuteAndUpdateTime();
    }
  }
};

} // namespace

TEST(OrientedNormalEstimation, Defaults)
{
  vtkNew<vtkOrientedNormalEstimation> filter;
  EXPECT_EQ(filter->GetNumberOfNeighbors(), 20);
  EXPECT_EQ(filter->GetRadius(), 0.0);
  EXPECT_EQ(filter->GetOrientationMode(), vtkOrientedNormalEstimation::MINIMUM_SPANNING_TREE);
  EXPECT_EQ(filter->GetFlipNormals(), 0);
  EXPECT_EQ(filter->GetFitOrder(), vtkOrientedNormalEstimation::PLANE_FIT);
  EXPECT_STREQ(vtkOrientedNormalEstimation::GetFitOrderName(2), "quadric");
  EXPECT_TRUE(filter->SetFitOrderByName("quadric"));
  EXPECT_EQ(filter->GetFitOrder(), vtkOrientedNormalEstimation::QUADRIC_FIT);
  EXPECT_FALSE(filter->SetFitOrderByName("jet"));
  EXPECT_EQ(vtkOrientedNormalEstimation::GetFitOrderName(0), nullptr);
  EXPECT_STREQ(vtkOrientedNormalEstimation::GetOrientationModeName(0), "mst");
  EXPECT_TRUE(filter->SetOrientationModeByName("none"));
  EXPECT_EQ(filter->GetOrientationMode(), vtkOrientedNormalEstimation::UNORIENTED);
  EXPECT_FALSE(filter->SetOrientationModeByName("MST"));
  EXPECT_FALSE(filter->SetOrientationModeByName(nullptr));
  EXPECT_EQ(vtkOrientedNormalEstimation::GetOrientationModeName(3), nullptr);
}

TEST(OrientedNormalEstimation, Torus)
{
  // Four views from 35 degrees above the ring, so the inside of the hole is scanned too.
  auto scan = Scan(Shape(vtkSampleShapeSource::TORUS), { 50000, 4, 35.0 });
  vtkNew<vtkOrientedNormalEstimation> filter;
  auto out = Estimate(scan, filter);
  const double agreement = Agreement(out);
  std::cout << "torus: " << scan->GetNumberOfPoints() << " points, agreement " << agreement
            << ", components " << filter->GetNumberOfComponents() << "\n";
  EXPECT_GE(agreement, 0.995);
}

TEST(OrientedNormalEstimation, TorusWithARadius)
{
  // The PCA over a radius (about 1.4 x the 20-nearest distance) instead of the 20 nearest.
  auto scan = Scan(Shape(vtkSampleShapeSource::TORUS), { 50000, 4, 35.0 });
  vtkNew<vtkOrientedNormalEstimation> filter;
  filter->SetRadius(0.06);
  auto out = Estimate(scan, filter);
  const double agreement = Agreement(out);
  std::cout << "torus, radius 0.06: agreement " << agreement << ", degenerate "
            << filter->GetNumberOfDegeneratePoints() << "\n";
  EXPECT_GE(agreement, 0.995);
}

TEST(OrientedNormalEstimation, TrefoilKnot)
{
  auto scan = Scan(Shape(vtkSampleShapeSource::TREFOIL_KNOT), { 50000, 4, 35.0 });
  vtkNew<vtkOrientedNormalEstimation> filter;
  auto out = Estimate(scan, filter);
  const double agreement = Agreement(out);
  std::cout << "trefoil: " << scan->GetNumberOfPoints() << " points, agreement " << agreement
            << ", components " << filter->GetNumberOfComponents() << "\n";
  EXPECT_GE(agreement, 0.995);
}

TEST(OrientedNormalEstimation, TwoLegsTwoViews)
{
  // The scanner's defaults: two views, front and back, 100k points.
  vtkNew<vtkVirtualScanner> scanner;
  scanner->SetInputData(Shape(vtkSampleShapeSource::TWO_LEGS));
  scanner->Update();
  vtkNew<vtkOrientedNormalEstimation> filter;
  auto out = Estimate(scanner->GetOutput(), filter);
  const double agreement = Agreement(out);
  std::cout << "twolegs: " << out->GetNumberOfPoints() << " points, agreement " << agreement
            << ", components " << filter->GetNumberOfComponents() << "\n";
  EXPECT_GE(agreement, 0.995);
}

// Angle errors (degrees, between the lines of the normal and TrueNormals, so the sign does not
// count): mean and 95th percentile.
struct AngleErrors
{
  double Mean = 0.0;
  double P95 = 0.0;
};

AngleErrors Angles(vtkPolyData* pd)
{
  vtkDataArray* normals = pd->GetPointData()->GetNormals();
  vtkDataArray* truth = pd->GetPointData()->GetArray("TrueNormals");
  std::vector<double> angles;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double n[3], t[3];
    normals->GetTuple(i, n);
    truth->GetTuple(i, t);
    double c[3];
    vtkMath::Cross(n, t, c);
    angles.push_back(
      vtkMath::DegreesFromRadians(std::atan2(vtkMath::Norm(c), std::abs(vtkMath::Dot(n, t)))));
  }
  AngleErrors errors;
  errors.Mean = pcc::Mean(angles);
  errors.P95 = pcc::Percentile(angles, 95.0);
  return errors;
}

TEST(OrientedNormalEstimation, ThinPlate)
{
  // A plate 1 x 0.02 x 1 (thickness 2 % of its size): two sheets 0.02 apart, noise 0.0014 (the
  // scanner's default, 0.1 % of the diagonal). Front and back views: from 2000 points (the 21
  // nearest span 0.08, both sheets) through 10000 (they span about the thickness, where the PCA
  // axis of a neighbourhood is at its worst) to 50000 (one sheet except near the border). Four
  // views 30 degrees up also see the rim, a strip 0.02 wide: at 2000 and 5000 points it is one or
  // two points across and its neighbourhoods have no defined normal (97.8 % and 98.8 % measured).
  struct Case
  {
    ScanSettings Settings;
    double Minimum;
  };
  for (const Case& test : { Case{ { 2000, 2, 0.0 }, 0.995 }, Case{ { 5000, 2, 0.0 }, 0.995 },
         Case{ { 10000, 2, 0.0 }, 0.995 }, Case{ { 20000, 2, 0.0 }, 0.995 },
         Case{ { 50000, 2, 0.0 }, 0.995 }, Case{ { 2000, 4, 30.0 }, 0.97 },
         Case{ { 5000, 4, 30.0 }, 0.98 }, Case{ { 20000, 4, 30.0 }, 0.995 },
         Case{ { 50000, 4, 30.0 }, 0.995 } })
  {
    auto scan = Scan(ThinPlate(0.02), test.Settings);
    vtkNew<vtkOrientedNormalEstimation> filter;
    auto out = Estimate(scan, filter);
    const double agreement = Agreement(out);
    std::cout << "plate, " << test.Settings.Views << " views: " << scan->GetNumberOfPoints()
              << " points, agreement " << agreement << ", two-sided "
              << filter->GetNumberOfTwoSidedPoints() << ", components "
              << filter->GetNumberOfComponents() << "\n";
    EXPECT_GE(agreement, test.Minimum)
      << test.Settings.Points << " points, " << test.Settings.Views << " views";
    EXPECT_GT(filter->GetNumberOfTwoSidedPoints(), 0);
  }
}

TEST(OrientedNormalEstimation, ReflectedRuleBeatsHoppeAcrossAThinPlate)
{
  // The kernel on the sparse plate, with the filter's unoriented normals and projected points
  // replaced by the raw ones: Hoppe's rule carries the sign straight across the plate (its weight
  // is lowest there) and flips whole regions; the reflected rule does not.
  auto scan = Scan(ThinPlate(0.02), { 5000, 2, 0.0 });
  vtkNew<vtkOrientedNormalEstimation> filter;
  filter->SetOrientationModeToUnoriented();
  auto unoriented = Estimate(scan, filter);
  const vtkIdType n = unoriented->GetNumberOfPoints();
  std::vector<double> points(3 * n);
  std::vector<double> normals(3 * n);
  vtkDataArray* array = unoriented->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < n; ++i)
  {
    unoriented->GetPoint(i, &points[3 * i]);
    array->GetTuple(i, &normals[3 * i]);
  }
  pcc::NeighborGraph graph;
  graph.NumberOfPoints = static_cast<std::size_t>(n);
  graph.K = 20;
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(unoriented);
  locator->BuildLocator();
  vtkNew<vtkIdList> ids;
  for (vtkIdType i = 0; i < n; ++i)
  {
    locator->FindClosestNPoints(21, &points[3 * i], ids);
    for (vtkIdType j = 0, written = 0; j < ids->GetNumberOfIds() && written < 20; ++j)
    {
      if (ids->GetId(j) != i)
      {
        graph.Ids.push_back(static_cast<std::uint32_t>(ids->GetId(j)));
        ++written;
      }
    }
  }
  std::vector<double> hoppe = normals;
  pcc::OrientNormals(points.data(), hoppe.data(), nullptr, graph, pcc::OrientationRule::Hoppe);
  std::vector<double> reflected = normals;
  pcc::OrientNormals(
    points.data(), reflected.data(), nullptr, graph, pcc::OrientationRule::Reflected);
  const double hoppeAgreement = Agreement(scan, hoppe);
  const double reflectedAgreement = Agreement(scan, reflected);
  std::cout << "sparse plate, raw points: Hoppe " << hoppeAgreement << ", reflected "
            << reflectedAgreement << "\n";
  EXPECT_LT(hoppeAgreement, 0.9);
  EXPECT_GE(reflectedAgreement, 0.99);
}

TEST(OrientedNormalEstimation, EdgeRuleOnKnownConfigurations)
{
  const double up[3] = { 0.0, 0.0, 1.0 };
  const double down[3] = { 0.0, 0.0, -1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  // Along a flat surface: both rules keep the sign.
  const double beside[3] = { 1.0, 0.0, 0.0 };
  EXPECT_NEAR(
    pcc::EdgeAgreement(origin, up, beside, up, pcc::OrientationRule::Reflected), 1.0, 1e-15);
  EXPECT_NEAR(pcc::EdgeAgreement(origin, up, beside, up, pcc::OrientationRule::Hoppe), 1.0, 1e-15);
  // Straight across a thin part: the reflected rule says "opposite", with full confidence.
  const double across[3] = { 0.0, 0.0, 0.02 };
  EXPECT_NEAR(
    pcc::EdgeAgreement(origin, down, across, up, pcc::OrientationRule::Reflected), 1.0, 1e-15);
  EXPECT_NEAR(
    pcc::EdgeAgreement(origin, down, across, up, pcc::OrientationRule::Hoppe), -1.0, 1e-15);
  // Two points of a unit circle with outward normals: the mirror image is exact.
  const double a = 0.3;
  const double b = 1.1;
  const double pa[3] = { std::cos(a), std::sin(a), 0.0 };
  const double pb[3] = { std::cos(b), std::sin(b), 0.0 };
  EXPECT_NEAR(pcc::EdgeAgreement(pa, pa, pb, pb, pcc::OrientationRule::Reflected), 1.0, 1e-15);
  EXPECT_NEAR(pcc::EdgeAgreement(pb, pb, pa, pa, pcc::OrientationRule::Reflected), 1.0, 1e-15);
  // At 45 degrees to the normals neither reading holds: weight 1.
  const double diagonal[3] = { 1.0, 0.0, 1.0 };
  EXPECT_NEAR(
    pcc::EdgeAgreement(origin, up, diagonal, up, pcc::OrientationRule::Reflected), 0.0, 1e-15);
  // Coincident points: as along the surface.
  EXPECT_NEAR(
    pcc::EdgeAgreement(origin, up, origin, down, pcc::OrientationRule::Reflected), -1.0, 1e-15);
}

TEST(OrientedNormalEstimation, KernelComponentsAndOutwardSign)
{
  // Two spheres far apart, each sampled on 400 points, with random signs and a graph of the 8
  // nearest points: two components, each turned outward.
  std::vector<double> points;
  std::vector<double> normals;
  for (int sphere = 0; sphere < 2; ++sphere)
  {
    const double centre = sphere == 0 ? -10.0 : 10.0;
    for (int i = 0; i < 400; ++i)
    {
      // A Fibonacci sphere: well spread, deterministic.
      const double z = 1.0 - (2.0 * i + 1.0) / 400.0;
      const double r = std::sqrt(1.0 - z * z);
      const double phi = 2.399963229728653 * i;
      const double n[3] = { r * std::cos(phi), r * std::sin(phi), z };
      const double sign = pcc::CounterRandom(9, sphere, i).Uniform() < 0.5 ? -1.0 : 1.0;
      points.insert(points.end(), { centre + n[0], n[1], n[2] });
      normals.insert(normals.end(), { sign * n[0], sign * n[1], sign * n[2] });
    }
  }
  auto cloud = Cloud(points);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  pcc::NeighborGraph graph;
  graph.NumberOfPoints = 800;
  graph.K = 8;
  vtkNew<vtkIdList> ids;
  for (int i = 0; i < 800; ++i)
  {
    locator->FindClosestNPoints(9, &points[3 * i], ids);
    for (vtkIdType j = 1; j < 9; ++j)
    {
      graph.Ids.push_back(static_cast<std::uint32_t>(ids->GetId(j)));
    }
  }
  const pcc::OrientationSummary summary =
    pcc::OrientNormals(points.data(), normals.data(), nullptr, graph);
  EXPECT_TRUE(summary.Completed);
  EXPECT_EQ(summary.NumberOfComponents, 2u);
  EXPECT_EQ(summary.NumberOfOpenComponents, 0u);
  for (int i = 0; i < 800; ++i)
  {
    const double centre = i < 400 ? -10.0 : 10.0;
    const double radial = (points[3 * i] - centre) * normals[3 * i] +
      points[3 * i + 1] * normals[3 * i + 1] + points[3 * i + 2] * normals[3 * i + 2];
    ASSERT_NEAR(radial, 1.0, 1e-12) << "point " << i;
  }

  // Invalid points stay out of the graph and untouched; a progress callback that says stop stops.
  std::vector<unsigned char> valid(800, 1);
  valid[5] = 0;
  std::vector<double> copy = normals;
  copy[15] = 7.0;
  pcc::OrientNormals(points.data(), copy.data(), valid.data(), graph);
  EXPECT_EQ(copy[15], 7.0);
  int calls = 0;
  const pcc::OrientationSummary stopped =
    pcc::OrientNormals(points.data(), copy.data(), nullptr, graph, pcc::OrientationRule::Reflected,
      [&](double)
      {
        ++calls;
        return false;
      });
  // 800 points finish before the first progress report, which then cannot stop anything.
  EXPECT_TRUE(stopped.Completed);
  EXPECT_EQ(calls, 1);
}

TEST(OrientedNormalEstimation, PlanarInputFacesPlusZ)
{
  // A noisy plane is an open, flat component: it faces +z (the dominant axis), -z when flipped.
  auto plane = NoisyPlane(3000, 5.0, 0.002);
  vtkNew<vtkOrientedNormalEstimation> filter;
  auto out = Estimate(plane, filter);
  EXPECT_EQ(filter->GetNumberOfComponents(), 1);
  EXPECT_EQ(filter->GetNumberOfOpenComponents(), 1);
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  double smallest = 1.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    smallest = std::min(smallest, normals->GetComponent(i, 2));
  }
  EXPECT_GT(smallest, 0.9);
  filter->FlipNormalsOn();
  filter->Update();
  normals = filter->GetOutput()->GetPointData()->GetNormals();
  double largest = -1.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    largest = std::max(largest, normals->GetComponent(i, 2));
  }
  EXPECT_LT(largest, -0.9);
}

TEST(OrientedNormalEstimation, ViewpointAndUnorientedModes)
{
  // Points of the unit sphere: towards a viewpoint at the centre every normal points inward.
  std::vector<double> xyz;
  for (int i = 0; i < 2000; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / 2000.0;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = 2.399963229728653 * i;
    xyz.insert(xyz.end(), { r * std::cos(phi), r * std::sin(phi), z });
  }
  auto sphere = Cloud(xyz);
  vtkNew<vtkOrientedNormalEstimation> filter;
  filter->SetOrientationModeToViewpoint();
  auto out = Estimate(sphere, filter);
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double n[3];
    normals->GetTuple(i, n);
    ASSERT_LT(n[0] * xyz[3 * i] + n[1] * xyz[3 * i + 1] + n[2] * xyz[3 * i + 2], -0.99) << i;
  }
  // The default MST mode: outward.
  filter->SetOrientationModeToMinimumSpanningTree();
  filter->Update();
  normals = filter->GetOutput()->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double n[3];
    normals->GetTuple(i, n);
    ASSERT_GT(n[0] * xyz[3 * i] + n[1] * xyz[3 * i + 1] + n[2] * xyz[3 * i + 2], 0.99) << i;
  }
  // Unoriented: the largest-magnitude component positive.
  filter->SetOrientationModeToUnoriented();
  filter->Update();
  normals = filter->GetOutput()->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double n[3];
    normals->GetTuple(i, n);
    const int axis = std::abs(n[0]) >= std::abs(n[1]) ? (std::abs(n[0]) >= std::abs(n[2]) ? 0 : 2)
                                                      : (std::abs(n[1]) >= std::abs(n[2]) ? 1 : 2);
    ASSERT_GT(n[axis], 0.0) << i;
  }
}

TEST(OrientedNormalEstimation, OutputKeepsInputAndPrecision)
{
  // Double points stay double (shared); arrays are passed; an active normals array under another
  // name stays in the point data; "Normals" and "NormalConfidence" are added, "Normals" active.
  auto plane = NoisyPlane(500, 0.0, 0.001);
  vtkNew<vtkFloatArray> old;
  old->SetName("OldNormals");
  old->SetNumberOfComponents(3);
  old->SetNumberOfTuples(500);
  old->Fill(0.0);
  plane->GetPointData()->SetNormals(old);
  vtkNew<vtkDoubleArray> extra;
  extra->SetName("Extra");
  extra->SetNumberOfValues(500);
  extra->Fill(4.0);
  plane->GetPointData()->AddArray(extra);
  auto out = Estimate(plane);
  EXPECT_EQ(out->GetPoints(), plane->GetPoints());
  EXPECT_EQ(out->GetPoints()->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(out->GetNumberOfVerts(), 500);
  ASSERT_NE(out->GetPointData()->GetNormals(), nullptr);
  EXPECT_STREQ(out->GetPointData()->GetNormals()->GetName(), "Normals");
  EXPECT_EQ(out->GetPointData()->GetNormals()->GetDataType(), VTK_FLOAT);
  EXPECT_NE(out->GetPointData()->GetArray("OldNormals"), nullptr);
  EXPECT_NE(out->GetPointData()->GetArray("Extra"), nullptr);
  vtkDataArray* confidence = out->GetPointData()->GetArray("NormalConfidence");
  ASSERT_NE(confidence, nullptr);
  EXPECT_GT(confidence->GetRange()[0], 0.9);
  EXPECT_LE(confidence->GetRange()[1], 1.0);
  // The input is not changed.
  EXPECT_EQ(plane->GetPointData()->GetNormals(), old.GetPointer());
  EXPECT_EQ(plane->GetPointData()->GetArray("Normals"), nullptr);

  // An unstructured grid of points also works, and gets vertex cells.
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(plane->GetPoints());
  vtkNew<vtkOrientedNormalEstimation> filter;
  filter->SetInputData(grid);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfVerts(), 500);
  EXPECT_NE(filter->GetOutput()->GetPointData()->GetNormals(), nullptr);
}

TEST(OrientedNormalEstimation, FewerPointsThanNeighbors)
{
  // 3 points: one triangle, its normal everywhere. 10 points: k drops to 9.
  auto triangle = Cloud({ 0, 0, 0, 1, 0, 0, 0, 1, 0 });
  vtkNew<vtkOrientedNormalEstimation> filter;
  ErrorCounter errors(filter);
  auto out = Estimate(triangle, filter);
  EXPECT_EQ(errors.Count, 0);
  EXPECT_EQ(filter->GetComputedNumberOfNeighbors(), 2);
  ASSERT_EQ(out->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < 3; ++i)
  {
    EXPECT_NEAR(std::abs(out->GetPointData()->GetNormals()->GetComponent(i, 2)), 1.0, 1e-6);
  }
  auto small = NoisyPlane(10, 0.0, 0.0);
  out = Estimate(small, filter);
  EXPECT_EQ(errors.Count, 0);
  EXPECT_EQ(filter->GetComputedNumberOfNeighbors(), 9);
  EXPECT_EQ(out->GetNumberOfPoints(), 10);
  EXPECT_EQ(filter->GetNumberOfDegeneratePoints(), 0);
}

TEST(OrientedNormalEstimation, DegeneratePointsTakeANeighboursNormal)
{
  // With a radius of 2 spacings, a point far off the grid has only itself in its neighbourhood:
  // no normal of its own, so it takes its nearest neighbour's, with confidence 0.
  std::vector<double> xyz;
  for (int i = 0; i < 30; ++i)
  {
    for (int j = 0; j < 30; ++j)
    {
      xyz.insert(xyz.end(), { 0.01 * i, 0.01 * j, 0.0 });
    }
  }
  xyz.insert(xyz.end(), { 0.15, 0.15, 0.5 });
  vtkNew<vtkOrientedNormalEstimation> filter;
  filter->SetRadius(0.02);
  ErrorCounter errors(filter);
  auto out = Estimate(Cloud(xyz), filter);
  EXPECT_EQ(errors.Count, 0);
  EXPECT_EQ(filter->GetNumberOfDegeneratePoints(), 1);
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  EXPECT_NEAR(normals->GetComponent(900, 2), normals->GetComponent(0, 2), 0.0);
  EXPECT_NEAR(std::abs(normals->GetComponent(900, 2)), 1.0, 1e-6);
  EXPECT_EQ(out->GetPointData()->GetArray("NormalConfidence")->GetComponent(900, 0), 0.0);

  // A radius that holds fewer than 3 points anywhere: no normal at all, an error.
  filter->SetRadius(0.001);
  filter->Update();
  EXPECT_EQ(errors.Count, 1);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(OrientedNormalEstimation, CopiesOfOnePointTakeTheNearestValidNormal)
{
  // More than k copies of one point (what the iterative consolidation once made by merging a
  // particle again every pass): the k nearest of each copy are copies, no point of the row has a
  // normal, and the copies must still get one: the nearest valid point's. One cluster of 40
  // copies sits on a grid point of the plane z = 0 (so that grid point has none of its own
  // either), one floats 0.2 above the plane.
  std::vector<double> xyz;
  for (int i = 0; i < 30; ++i)
  {
    for (int j = 0; j < 30; ++j)
    {
      xyz.insert(xyz.end(), { 0.01 * i, 0.01 * j, 0.0 });
    }
  }
  for (int c = 0; c < 40; ++c)
  {
    xyz.insert(xyz.end(), { 0.1, 0.1, 0.0 });
  }
  for (int c = 0; c < 40; ++c)
  {
    xyz.insert(xyz.end(), { 0.2, 0.2, 0.2 });
  }
  vtkNew<vtkOrientedNormalEstimation> filter;
  ErrorCounter errors(filter);
  auto out = Estimate(Cloud(xyz), filter);
  EXPECT_EQ(errors.Count, 0);
  // The 80 copies and the grid point (10, 10) under the first cluster.
  EXPECT_EQ(filter->GetNumberOfDegeneratePoints(), 81);
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double n[3];
    normals->GetTuple(i, n);
    ASSERT_NEAR(vtkMath::Norm(n), 1.0, 1e-6) << "point " << i;
    // The plane faces +z (an open flat component), and every copy takes a grid point's normal.
    EXPECT_NEAR(n[2], 1.0, 1e-6) << "point " << i;
  }
}

TEST(OrientedNormalEstimation, BadInputGivesAnErrorAndEmptyOutput)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> line;
  for (int i = 0; i < 50; ++i)
  {
    line.insert(line.end(), { 0.1 * i, 0.2 * i, -0.3 * i });
  }
  std::vector<double> same;
  for (int i = 0; i < 50; ++i)
  {
    same.insert(same.end(), { 1.0, 2.0, 3.0 });
  }
  auto withNaN = NoisyPlane(100, 0.0, 0.01);
  withNaN->GetPoints()->SetPoint(17, 0.5, nan, 0.0);
  // Float coordinates of a line leave it by about 1e-7 of its length, which passes the
  // neighbourhoods' collinear test: rounding must not decide the normals.
  auto floatLine = Cloud({});
  vtkNew<vtkPoints> floats;
  floats->SetDataTypeToFloat();
  for (int i = 0; i < 5000; ++i)
  {
    const double t = 0.000731 * i;
    floats->InsertNextPoint(t, 2.0 * t, 3.0 * t + 0.5);
  }
  floatLine->SetPoints(floats);
  const std::vector<vtkSmartPointer<vtkPolyData>> inputs = { Cloud({}), Cloud({ 0, 0, 0 }),
    Cloud({ 0, 0, 0, 1, 1, 1 }), Cloud(line), Cloud(same), withNaN, floatLine };
  for (std::size_t c = 0; c < inputs.size(); ++c)
  {
    vtkNew<vtkOrientedNormalEstimation> filter;
    ErrorCounter errors(filter);
    auto out = Estimate(inputs[c], filter);
    EXPECT_EQ(errors.Count, 1) << "case " << c;
    EXPECT_EQ(out->GetNumberOfPoints(), 0) << "case " << c;
  }
}

TEST(OrientedNormalEstimation, AbortLeavesAnEmptyOutput)
{
  auto plane = NoisyPlane(100000, 0.0, 0.001);
  for (double threshold : { -1.0, 0.6 })
  {
    vtkNew<vtkOrientedNormalEstimation> filter;
    vtkNew<AbortAbove> abort;
    abort->Threshold = threshold;
    filter->AddObserver(vtkCommand::ProgressEvent, abort);
    auto out = Estimate(plane, filter);
    EXPECT_EQ(out->GetNumberOfPoints(), 0) << threshold;
  }
}

TEST(OrientedNormalEstimation, ProgressRisesToOne)
{
  auto plane = NoisyPlane(100000, 0.0, 0.001);
  vtkNew<vtkOrientedNormalEstimation> filter;
  std::vector<double> reports;
  vtkNew<vtkCallbackCommand> record;
  record->SetClientData(&reports);
  record->SetCallback([](vtkObject*, unsigned long, void* client, void* data)
    { static_cast<std::vector<double>*>(client)->push_back(*static_cast<double*>(data)); });
  filter->AddObserver(vtkCommand::ProgressEvent, record);
  Estimate(plane, filter);
  ASSERT_GT(reports.size(), 20u);
  EXPECT_EQ(reports.front(), 0.0);
  EXPECT_EQ(reports.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(reports.begin(), reports.end()));
}

TEST(OrientedNormalEstimation, SameOutputForOneAndTwoThreads)
{
  // The two-legged body and a sparse plate (where nearly every neighbourhood is two-sided).
  for (auto scan : { Scan(Shape(vtkSampleShapeSource::TWO_LEGS), { 30000, 2, 0.0 }),
         Scan(ThinPlate(0.02), { 5000, 2, 0.0 }) })
  {
    auto run = [&](int threads)
    {
      vtkPointCloudUtilities::ConfigureThreads(threads);
      auto out = Estimate(scan);
      vtkFloatArray* normals = vtkFloatArray::SafeDownCast(out->GetPointData()->GetNormals());
      vtkFloatArray* confidence =
        vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("NormalConfidence"));
      const vtkIdType n = out->GetNumberOfPoints();
      std::vector<float> values(normals->GetPointer(0), normals->GetPointer(0) + 3 * n);
      values.insert(values.end(), confidence->GetPointer(0), confidence->GetPointer(0) + n);
      return values;
    };
    const auto one = run(1);
    const auto two = run(2);
    vtkPointCloudUtilities::ConfigureThreads(0);
    ASSERT_EQ(one.size(), two.size());
    EXPECT_TRUE(one == two);
  }
}

TEST(OrientedNormalEstimation, QuadricFitStaysRightAtTheEdgeOfAPatch)
{
  // 2000 noise-free points on the cap of the unit sphere within polar angle 1 (a Fibonacci
  // lattice; spacing about 0.04, like the particles of a small scan): at the open edge all 20
  // neighbours lie inward and the PCA normal leans with them; the quadric's does not (measured
  // mean error over the 145 points beyond polar angle 0.96: 2.09 degrees against 0.0054; inside
  // 0.20 against 0.0045).
  const int n = 2000;
  const double capArea = 2.0 * vtkMath::Pi() * (1.0 - std::cos(1.0));
  std::vector<double> xyz;
  std::vector<double> polar;
  for (int i = 0; i < n; ++i)
  {
    const double z = 1.0 - (i + 0.5) * capArea / (2.0 * vtkMath::Pi() * n);
    const double r = std::sqrt(1.0 - z * z);
    const double phi = 2.399963229728653 * i; // the golden angle
    xyz.insert(xyz.end(), { r * std::cos(phi), r * std::sin(phi), z });
    polar.push_back(std::acos(z));
  }
  double edge[2] = { 0.0, 0.0 };
  double inside[2] = { 0.0, 0.0 };
  int edgeCount = 0;
  for (int order :
    { vtkOrientedNormalEstimation::PLANE_FIT, vtkOrientedNormalEstimation::QUADRIC_FIT })
  {
    vtkNew<vtkOrientedNormalEstimation> filter;
    filter->SetFitOrder(order);
    auto out = Estimate(Cloud(xyz), filter);
    vtkDataArray* normals = out->GetPointData()->GetNormals();
    edgeCount = 0;
    int insideCount = 0;
    for (int i = 0; i < n; ++i)
    {
      double m[3];
      normals->GetTuple(i, m);
      const double angle = vtkMath::DegreesFromRadians(std::acos(std::min(
        1.0, std::abs(m[0] * xyz[3 * i] + m[1] * xyz[3 * i + 1] + m[2] * xyz[3 * i + 2]))));
      ASSERT_GT(m[0] * xyz[3 * i] + m[1] * xyz[3 * i + 1] + m[2] * xyz[3 * i + 2], 0.0) << i;
      if (polar[i] > 0.96)
      {
        edge[order - 1] += angle;
        ++edgeCount;
      }
      else if (polar[i] < 0.8)
      {
        inside[order - 1] += angle;
        ++insideCount;
      }
    }
    edge[order - 1] /= edgeCount;
    inside[order - 1] /= insideCount;
  }
  std::cout << "cap, " << edgeCount << " edge points: mean error plane " << edge[0]
            << " deg, quadric " << edge[1] << " deg; inside plane " << inside[0] << ", quadric "
            << inside[1] << "\n";
  EXPECT_GT(edge[0], 1.0);
  EXPECT_LT(edge[1], 0.05 * edge[0]);
  EXPECT_LT(inside[1], 0.05);
}

TEST(OrientedNormalEstimation, FitOrderOnRawScans)
{
  // The quadric fit on raw scans (depth noise 0.1 % of the diagonal), where the noise, not the
  // curvature, sets the error: signs as good, angle errors within +-8 % of the plane's either way
  // (measured mean / p95 degrees, plane -> quadric: sphere 25k 2.46 / 5.80 -> 2.58 / 6.15, torus
  // 50k 3.12 / 6.68 -> 3.32 / 7.18, two-legs 25k 2.86 / 6.14 -> 2.76 / 5.98, plate 20k
  // 3.47 / 4.70 -> 3.01 / 4.70; also trefoil 50k 4.51 -> 4.39, two-legs 100k 5.23 -> 5.45). Hence
  // the plane as the default; the quadric pays off on the particles, where the noise is gone and
  // the patch edges remain (TestConsolidationOutliers).
  struct Case
  {
    const char* Name;
    vtkSmartPointer<vtkPolyData> Scan;
  };
  const std::vector<Case> cases = {
    { "sphere 25k", Scan(Shape(vtkSampleShapeSource::SPHERE), { 25000, 2, 0.0 }) },
    { "torus 50k", Scan(Shape(vtkSampleShapeSource::TORUS), { 50000, 4, 35.0 }) },
    { "two-legs 25k", Scan(Shape(vtkSampleShapeSource::TWO_LEGS), { 25000, 2, 0.0 }) },
    { "plate 20k", Scan(ThinPlate(0.02), { 20000, 2, 0.0 }) },
  };
  for (const Case& test : cases)
  {
    AngleErrors errors[2];
    for (int order :
      { vtkOrientedNormalEstimation::PLANE_FIT, vtkOrientedNormalEstimation::QUADRIC_FIT })
    {
      vtkNew<vtkOrientedNormalEstimation> filter;
      filter->SetFitOrder(order);
      auto out = Estimate(test.Scan, filter);
      const double agreement = Agreement(out);
      errors[order - 1] = Angles(out);
      std::cout << test.Name << ", " << vtkOrientedNormalEstimation::GetFitOrderName(order)
                << ": agreement " << agreement << ", angle mean " << errors[order - 1].Mean
                << " deg, p95 " << errors[order - 1].P95 << "\n";
      EXPECT_GE(agreement, 0.995) << test.Name << ", order " << order;
    }
    EXPECT_LT(errors[1].Mean, 1.15 * errors[0].Mean) << test.Name;
    EXPECT_GT(errors[1].Mean, 0.8 * errors[0].Mean) << test.Name;
  }
}
