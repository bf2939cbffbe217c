#include "vtkVirtualScanner.h"

#include "vtkBoundingBox.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include "Kernels/DepthRaster.h"
#include "Kernels/Random.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkVirtualScanner);

namespace
{

// Random streams: the raster's pixel jitter uses stream = view (see pcc::DepthRaster), the
// per-pixel dropout and noise PixelStream + view, the outliers their own streams.
constexpr std::uint64_t PixelStream = std::uint64_t(1) << 32;
constexpr std::uint64_t BoxOutlierStream = std::uint64_t(2) << 32;
constexpr std::uint64_t NearOutlierStream = std::uint64_t(3) << 32;

// The fitted field of view is widened by this factor so no part of the object touches the
// image border.
constexpr double FieldOfViewMargin = 1.02;
// Box outliers fill the bounding box grown by this fraction of the diagonal on every side.
constexpr double OutlierBoxGrowth = 0.025;
// Near outliers lie at [NearOutlierMinimum, 1] x range from the surface.
constexpr double NearOutlierMinimum = 0.25;
// Passes at the estimated resolution before giving up on the tolerance (the first one almost
// always lands within it).
constexpr int MaximumPasses = 3;
// Relative tolerance on the number of surface points (and 2 sqrt(target) for small targets).
constexpr double CountTolerance = 0.02;

// One camera of the ring: where it is, where it looks, and the half extents of the image
// plane (tangents of the half opening angles) that contain the object.
struct View
{
  double Position[3];
  double Direction[3];
  double Up[3];
  double TanHalfWidth;
  double TanHalfHeight;
};

// Scanner settings in absolute units.
struct Settings
{
  std::uint64_t Seed;
  double NoiseSigma;
  double CosMaximumAngle;
  double Falloff;
  double NearClip;
};

// Surface points of one band of one view, in pixel order.
struct BandPoints
{
  double Expected = 0.0; // sum of the keep probabilities
  std::vector<double> Measured;
  std::vector<double> Surface;
  std::vector<float> Normal;
};

// All surface points of a pass.
struct Scan
{
  double Expected = 0.0;
  vtkIdType NumberOfRays = 0;
  bool Aborted = false;
  // In double whatever the output precision: float would lose the hits of an object far from
  // the origin, and the near outliers are placed from the true hits.
  std::vector<double> Measured; // with noise
  std::vector<double> Surface;  // the true hit
  std::vector<float> Normal;    // the true normal
  std::vector<int> View;
  vtkIdType Size() const { return static_cast<vtkIdType>(this->View.size()); }
};

class ScanPass
{
public:
  ScanPass(const std::vector<double>& points, const std::vector<std::int64_t>& triangles,
    const std::vector<double>& pointNormals, const std::vector<View>& views,
    const Settings& settings, vtkAlgorithm* algorithm)
    : Points(points)
    , Triangles(triangles)
    , PointNormals(pointNormals)
    , Views(views)
    , Config(settings)
    , Algorithm(algorithm)
  {
  }

  /**
   * Scan every view with square pixels of angular size `pixel` (tangent units). With
   * `collect` false only the expected number of surface points is computed. `progress(f)` is
   * called after each view with the fraction of views done.
   */
  Scan Run(double pixel, bool collect, const std::function<void(double)>& progress) const
  {
    Scan scan;
    pcc::DepthRaster raster(this->Points.data(), this->Points.size() / 3, this->Triangles.data(),
      this->Triangles.size() / 3);
    for (std::size_t v = 0; v < this->Views.size(); ++v)
    {
      const View& view = this->Views[v];
      pcc::RasterCamera camera;
      std::copy_n(view.Position, 3, camera.Position);
      std::copy_n(view.Direction, 3, camera.Direction);
      std::copy_n(view.Up, 3, camera.Up);
      camera.Width = std::max(1, static_cast<int>(std::ceil(2.0 * view.TanHalfWidth / pixel)));
      camera.Height = std::max(1, static_cast<int>(std::ceil(2.0 * view.TanHalfHeight / pixel)));
      camera.FieldOfView = 2.0 * std::atan(0.5 * camera.Height * pixel) * 180.0 / M_PI;
      camera.NearClip = this->Config.NearClip;
      raster.SetJitter(true, this->Config.Seed, v);
      raster.Setup(camera);
      scan.NumberOfRays += static_cast<vtkIdType>(camera.Width) * camera.Height;

      const std::size_t numberOfBands = raster.GetNumberOfBands();
      std::vector<BandPoints> bands(numberOfBands);
      vtkPointCloudUtilities::For(0, static_cast<vtkIdType>(numberOfBands), 1,
        [&](vtkIdType begin, vtkIdType end)
        {
          const bool designated = vtkPointCloudUtilities::IsDesignatedThread();
          for (vtkIdType b = begin; b < end; ++b)
          {
            if (designated)
            {
              this->Algorithm->CheckAbort();
            }
            if (this->Algorithm->GetAbortOutput())
            {
              return;
            }
            raster.RenderBand(static_cast<std::size_t>(b));
            this->Shade(raster, v, static_cast<std::size_t>(b), collect, bands[b]);
          }
        });
      if (this->Algorithm->CheckAbort())
      {
        scan.Aborted = true;
        return scan;
      }
      // Bands in order: the sums and the point order do not depend on the threads.
      for (const BandPoints& band : bands)
      {
        scan.Expected += band.Expected;
        if (collect)
        {
          scan.Measured.insert(scan.Measured.end(), band.Measured.begin(), band.Measured.end());
          scan.Surface.insert(scan.Surface.end(), band.Surface.begin(), band.Surface.end());
          scan.Normal.insert(scan.Normal.end(), band.Normal.begin(), band.Normal.end());
          scan.View.insert(scan.View.end(), band.Measured.size() / 3, static_cast<int>(v));
        }
      }
      progress((v + 1.0) / this->Views.size());
    }
    return scan;
  }

private:
  // Incidence dropout and depth noise for the hits of one band.
  void Shade(const pcc::DepthRaster& raster, std::size_t view, std::size_t band, bool collect,
    BandPoints& out) const
  {
    const int width = raster.GetWidth();
    const std::size_t p0 = static_cast<std::size_t>(raster.GetBandBegin(band)) * width;
    const std::size_t p1 = static_cast<std::size_t>(raster.GetBandEnd(band)) * width;
    const bool interpolate = !this->PointNormals.empty();
    for (std::size_t p = p0; p < p1; ++p)
    {
      const std::int64_t tri = raster.GetTriangle(p);
      if (tri == pcc::DepthRaster::NoHit)
      {
        continue;
      }
      const std::int64_t* ids = &this->Triangles[3 * tri];
      double normal[3] = { 0.0, 0.0, 0.0 };
      bool haveNormal = false;
      if (interpolate)
      {
        double w[3];
        raster.GetBarycentric(p, w);
        for (int k = 0; k < 3; ++k)
        {
          for (int c = 0; c < 3; ++c)
          {
            normal[c] += w[k] * this->PointNormals[3 * ids[k] + c];
          }
        }
        haveNormal = vtkMath::Normalize(normal) > 0.0;
      }
      if (!haveNormal)
      {
        const double* a = &this->Points[3 * ids[0]];
        const double* b = &this->Points[3 * ids[1]];
        const double* c = &this->Points[3 * ids[2]];
        const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
        const double e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
        vtkMath::Cross(e1, e2, normal);
        vtkMath::Normalize(normal);
      }
      double d[3];
      raster.GetRayDirection(p, d);
      const double cosine = std::abs(vtkMath::Dot(d, normal));
      if (cosine < this->Config.CosMaximumAngle)
      {
        continue;
      }
      const double keep = this->Config.Falloff > 0.0 ? std::pow(cosine, this->Config.Falloff) : 1.0;
      out.Expected += keep;
      // Both draws are made for every hit, so the dropout does not depend on the noise level.
      pcc::CounterRandom rng(this->Config.Seed, PixelStream + view, p);
      const double u = rng.Uniform();
      const double g = rng.Gaussian();
      if (!collect || !(u < keep))
      {
        continue;
      }
      double hit[3];
      raster.GetHitPoint(p, hit);
      const double offset = this->Config.NoiseSigma * g;
      for (int c = 0; c < 3; ++c)
      {
        out.Measured.push_back(hit[c] + offset * d[c]);
        out.Surface.push_back(hit[c]);
        out.Normal.push_back(static_cast<float>(normal[c]));
      }
    }
  }

  const std::vector<double>& Points;
  const std::vector<std::int64_t>& Triangles;
  const std::vector<double>& PointNormals;
  const std::vector<View>& Views;
  Settings Config;
  vtkAlgorithm* Algorithm;
};

} // namespace

int vtkVirtualScanner::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkVirtualScanner::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfSurfacePoints = 0;
  this->NumberOfOutliers = 0;
  this->NumberOfNearOutliers = 0;
  this->ComputedPixelAngle = 0.0;
  this->ComputedNumberOfRays = 0;
  output->Initialize();

  // --- Validate and triangulate the input.
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input mesh has no points.");
    return 1;
  }
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    vtkErrorMacro("The input has no polygons or triangle strips to scan.");
    return 1;
  }
  // Before vtkTriangleFilter, which indexes the points without checking the ids.
  std::string reason;
  if (!vtkPointCloudUtilities::CheckCellIds(input, reason) ||
    !vtkPointCloudUtilities::CheckCoordinates(input->GetPoints(), reason))
  {
    vtkErrorMacro("The input mesh is refused: " << reason);
    return 1;
  }
  const bool doublePrecision = input->GetPoints()->GetDataType() == VTK_DOUBLE;
  vtkSmartPointer<vtkPolyData> mesh = input;
  if (input->GetNumberOfStrips() > 0 || input->GetPolys()->IsHomogeneous() != 3)
  {
    vtkNew<vtkPolyData> surface;
    surface->SetPoints(input->GetPoints());
    surface->GetPointData()->PassData(input->GetPointData());
    surface->SetPolys(input->GetPolys());
    surface->SetStrips(input->GetStrips());
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetContainerAlgorithm(this);
    triangulate->SetInputData(surface);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    triangulate->Update();
    mesh = triangulate->GetOutput();
  }
  const vtkIdType numberOfPoints = mesh->GetNumberOfPoints();
  std::vector<double> points(3 * numberOfPoints);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    mesh->GetPoint(i, &points[3 * i]);
  }
  std::vector<std::int64_t> triangles;
  {
    vtkCellArray* polys = mesh->GetPolys();
    triangles.reserve(3 * polys->GetNumberOfCells());
    vtkIdType npts;
    const vtkIdType* pts;
    for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
    {
      if (npts == 3)
      {
        triangles.insert(triangles.end(), { pts[0], pts[1], pts[2] });
      }
    }
  }
  if (triangles.empty())
  {
    vtkErrorMacro("The input has no triangles after triangulation.");
    return 1;
  }
  std::vector<double> pointNormals;
  vtkDataArray* inputNormals = mesh->GetPointData()->GetNormals();
  if (inputNormals && inputNormals->GetNumberOfComponents() == 3 &&
    inputNormals->GetNumberOfTuples() == numberOfPoints)
  {
    pointNormals.resize(3 * numberOfPoints);
    for (vtkIdType i = 0; i < numberOfPoints; ++i)
    {
      inputNormals->GetTuple(i, &pointNormals[3 * i]);
    }
  }
  // The bounds of the triangle corners alone: a vertex that no triangle uses is not scanned and
  // must neither set the lengths nor widen the views.
  std::vector<vtkIdType> corners(triangles.begin(), triangles.end());
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  vtkBoundingBox box;
  for (const vtkIdType i : corners)
  {
    box.AddPoint(&points[3 * i]);
  }
  double bounds[6];
  box.GetBounds(bounds);
  const double diagonal = box.GetDiagonalLength();
  if (!(diagonal > 0.0))
  {
    vtkErrorMacro("The triangles of the input mesh are a single point (zero bounding-box "
                  "diagonal).");
    return 1;
  }
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };

  // --- The ring of cameras, each with the smallest symmetric field of view holding every
  // triangle corner.
  std::vector<View> views(this->NumberOfViews);
  {
    double up[3] = { 0.0, 0.0, 0.0 };
    up[this->UpAxis] = 1.0;
    double front[3] = { 0.0, 0.0, 0.0 };
    front[(this->UpAxis + 2) % 3] = 1.0;
    double side[3];
    vtkMath::Cross(up, front, side);
    const double elevation = this->Elevation * M_PI / 180.0;
    for (int v = 0; v < this->NumberOfViews; ++v)
    {
      View& view = views[v];
      const double azimuth = 2.0 * M_PI * v / this->NumberOfViews;
      for (int c = 0; c < 3; ++c)
      {
        const double horizontal = std::cos(azimuth) * front[c] + std::sin(azimuth) * side[c];
        view.Direction[c] = std::cos(elevation) * horizontal - std::sin(elevation) * up[c];
        view.Position[c] = centre[c] - this->CameraDistance * diagonal * view.Direction[c];
        view.Up[c] = up[c];
      }
      double right[3], upOrtho[3];
      vtkMath::Cross(view.Direction, up, right);
      vtkMath::Normalize(right);
      vtkMath::Cross(right, view.Direction, upOrtho);
      double tw = 0.0;
      double th = 0.0;
      for (const vtkIdType i : corners)
      {
        const double rel[3] = { points[3 * i] - view.Position[0],
          points[3 * i + 1] - view.Position[1], points[3 * i + 2] - view.Position[2] };
        // The camera is outside the bounding sphere, so every vertex is in front of it.
        const double z = vtkMath::Dot(rel, view.Direction);
        tw = std::max(tw, std::abs(vtkMath::Dot(rel, right)) / z);
        th = std::max(th, std::abs(vtkMath::Dot(rel, upOrtho)) / z);
      }
      // A flat object seen edge-on has zero extent in one direction: keep one pixel row.
      const double floor = 1e-6;
      view.TanHalfWidth = FieldOfViewMargin * std::max(tw, floor);
      view.TanHalfHeight = FieldOfViewMargin * std::max(th, floor);
    }
  }

  Settings settings;
  settings.Seed = static_cast<std::uint64_t>(this->RandomSeed);
  settings.NoiseSigma = this->DepthNoise * diagonal;
  settings.CosMaximumAngle = std::cos(this->MaximumIncidenceAngle * M_PI / 180.0);
  settings.Falloff = this->IncidenceFalloff;
  settings.NearClip = 1e-6 * diagonal;
  const ScanPass pass(points, triangles, pointNormals, views, settings, this);

  // --- Resolution: the number of hits grows as 1 / pixel^2. A pre-pass at about a quarter of
  // the target in rays estimates the coverage; then scan, rescale and rescan if needed.
  const double target = static_cast<double>(this->TargetNumberOfPoints);
  double imageArea = 0.0; // summed over the views, in tangent units squared
  for (const View& view : views)
  {
    imageArea += 4.0 * view.TanHalfWidth * view.TanHalfHeight;
  }
  // Never cast more than this many rays in one pass (an object covering a sliver of the
  // images would otherwise ask for huge ones).
  const double maximumRays = 20.0 * target + 1048576.0;
  double pixel = std::sqrt(imageArea / std::max(10000.0, 0.25 * target));
  this->UpdateProgress(0.0);
  const Scan estimate = pass.Run(pixel, false, [this](double f) { this->UpdateProgress(0.1 * f); });
  if (estimate.Aborted)
  {
    return 1;
  }
  Scan scan;
  if (estimate.Expected > 0.0)
  {
    const double progressStart[MaximumPasses + 1] = { 0.1, 0.9, 0.95, 0.98 };
    double expected = estimate.Expected;
    bool capped = false;
    const double tolerance = std::max(CountTolerance * target, 2.0 * std::sqrt(target));
    for (int attempt = 0; attempt < MaximumPasses; ++attempt)
    {
      pixel *= std::sqrt(expected / target);
      if (imageArea / (pixel * pixel) > maximumRays)
      {
        pixel = std::sqrt(imageArea / maximumRays);
        capped = true;
      }
      const double p0 = progressStart[attempt];
      const double p1 = progressStart[attempt + 1];
      scan = pass.Run(
        pixel, true, [this, p0, p1](double f) { this->UpdateProgress(p0 + (p1 - p0) * f); });
      if (scan.Aborted)
      {
        return 1;
      }
      if (std::abs(scan.Size() - target) <= tolerance || capped || scan.Expected <= 0.0)
      {
        break;
      }
      expected = scan.Expected;
    }
    if (capped && scan.Size() < target * (1.0 - CountTolerance))
    {
      vtkWarningMacro("The object covers a small part of the views: "
        << scan.Size() << " surface points instead of " << this->TargetNumberOfPoints << ".");
    }
    else if (std::abs(scan.Size() - target) > tolerance)
    {
      vtkWarningMacro("The number of surface points missed its tolerance after "
        << MaximumPasses << " passes: " << scan.Size() << " instead of "
        << this->TargetNumberOfPoints << ".");
    }
  }
  else
  {
    vtkWarningMacro("No part of the surface is visible within the maximum incidence angle: no "
                    "surface points.");
  }
  this->ComputedPixelAngle = 2.0 * std::atan(0.5 * pixel);
  this->ComputedNumberOfRays = scan.NumberOfRays;

  // --- Outliers.
  const vtkIdType numberOfSurface = scan.Size();
  const vtkIdType numberOfBox = std::llround(this->OutlierFraction * numberOfSurface);
  const vtkIdType numberOfNear =
    numberOfSurface > 0 ? std::llround(this->NearOutlierFraction * numberOfSurface) : 0;
  const vtkIdType total = numberOfSurface + numberOfBox + numberOfNear;

  // Coordinates in double, stored at the input's precision at the end.
  std::vector<double> xyz(3 * total);
  vtkNew<vtkUnsignedCharArray> isOutlier;
  isOutlier->SetName("IsOutlier");
  isOutlier->SetNumberOfValues(total);
  vtkNew<vtkIntArray> viewIndex;
  viewIndex->SetName("ViewIndex");
  viewIndex->SetNumberOfValues(total);
  vtkNew<vtkDoubleArray> sensorPosition;
  sensorPosition->SetName("SensorPosition");
  sensorPosition->SetNumberOfComponents(3);
  sensorPosition->SetNumberOfTuples(total);
  vtkNew<vtkFloatArray> trueNormals;
  trueNormals->SetName("TrueNormals");
  trueNormals->SetNumberOfComponents(3);
  trueNormals->SetNumberOfTuples(total);
  float* normalsOut = trueNormals->GetPointer(0);

  std::copy(scan.Measured.begin(), scan.Measured.end(), xyz.begin());
  std::copy(scan.Normal.begin(), scan.Normal.end(), normalsOut);
  std::copy(scan.View.begin(), scan.View.end(), viewIndex->GetPointer(0));
  std::fill_n(isOutlier->GetPointer(0), numberOfSurface, 0);
  std::fill_n(isOutlier->GetPointer(0) + numberOfSurface, numberOfBox, 1);
  std::fill_n(isOutlier->GetPointer(0) + numberOfSurface + numberOfBox, numberOfNear, 2);
  std::fill_n(viewIndex->GetPointer(0) + numberOfSurface, numberOfBox + numberOfNear, -1);
  std::fill_n(normalsOut + 3 * numberOfSurface, 3 * (numberOfBox + numberOfNear), 0.0f);

  // The camera of each point's view; a box outlier is given view i mod NumberOfViews, a near
  // outlier the view of the hit it was made from (a real scanner's outliers come from a sensor
  // too).
  double* sensors = sensorPosition->GetPointer(0);
  const auto sensorOf = [&](vtkIdType i, int view)
  { std::copy_n(views[view].Position, 3, sensors + 3 * i); };
  for (vtkIdType i = 0; i < numberOfSurface; ++i)
  {
    sensorOf(i, scan.View[i]);
  }
  for (vtkIdType i = 0; i < numberOfBox; ++i)
  {
    sensorOf(numberOfSurface + i, static_cast<int>(i % this->NumberOfViews));
  }

  const std::uint64_t seed = settings.Seed;
  double lo[3], hi[3];
  for (int c = 0; c < 3; ++c)
  {
    lo[c] = bounds[2 * c] - OutlierBoxGrowth * diagonal;
    hi[c] = bounds[2 * c + 1] + OutlierBoxGrowth * diagonal;
  }
  vtkPointCloudUtilities::For(0, numberOfBox,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        pcc::CounterRandom rng(seed, BoxOutlierStream, static_cast<std::uint64_t>(i));
        double* x = &xyz[3 * (numberOfSurface + i)];
        for (int c = 0; c < 3; ++c)
        {
          x[c] = rng.Uniform(lo[c], hi[c]);
        }
      }
    });
  const double range = this->NearOutlierRange * diagonal;
  vtkPointCloudUtilities::For(0, numberOfNear,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        pcc::CounterRandom rng(seed, NearOutlierStream, static_cast<std::uint64_t>(i));
        const std::uint64_t source = rng.Below(static_cast<std::uint64_t>(numberOfSurface));
        sensorOf(numberOfSurface + numberOfBox + i, scan.View[static_cast<std::size_t>(source)]);
        const double distance = range * rng.Uniform(NearOutlierMinimum, 1.0);
        const double side = rng.Uniform() < 0.5 ? -1.0 : 1.0;
        const double* s = &scan.Surface[3 * source];
        const float* n = &scan.Normal[3 * source];
        double* x = &xyz[3 * (numberOfSurface + numberOfBox + i)];
        for (int c = 0; c < 3; ++c)
        {
          x[c] = s[c] + side * distance * n[c];
        }
      }
    });
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataType(doublePrecision ? VTK_DOUBLE : VTK_FLOAT);
  outPoints->SetNumberOfPoints(total);
  if (doublePrecision)
  {
    std::copy(xyz.begin(), xyz.end(), static_cast<double*>(outPoints->GetVoidPointer(0)));
  }
  else
  {
    std::transform(xyz.begin(), xyz.end(), static_cast<float*>(outPoints->GetVoidPointer(0)),
      [](double x) { return static_cast<float>(x); });
  }
  this->UpdateProgress(1.0);

  output->SetPoints(outPoints);
  vtkPointCloudUtilities::GenerateVertexCells(output);
  output->GetPointData()->AddArray(isOutlier);
  output->GetPointData()->AddArray(viewIndex);
  output->GetPointData()->AddArray(sensorPosition);
  if (this->GenerateTrueNormals)
  {
    output->GetPointData()->AddArray(trueNormals);
  }
  this->NumberOfSurfacePoints = numberOfSurface;
  this->NumberOfOutliers = numberOfBox;
  this->NumberOfNearOutliers = numberOfNear;
  return 1;
}

void vtkVirtualScanner::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfViews: " << this->NumberOfViews << "\n";
  os << indent << "UpAxis: " << this->UpAxis << "\n";
  os << indent << "Elevation: " << this->Elevation << "\n";
  os << indent << "CameraDistance: " << this->CameraDistance << "\n";
  os << indent << "TargetNumberOfPoints: " << this->TargetNumberOfPoints << "\n";
  os << indent << "DepthNoise: " << this->DepthNoise << "\n";
  os << indent << "IncidenceFalloff: " << this->IncidenceFalloff << "\n";
  os << indent << "MaximumIncidenceAngle: " << this->MaximumIncidenceAngle << "\n";
  os << indent << "OutlierFraction: " << this->OutlierFraction << "\n";
  os << indent << "NearOutlierFraction: " << this->NearOutlierFraction << "\n";
  os << indent << "NearOutlierRange: " << this->NearOutlierRange << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "GenerateTrueNormals: " << (this->GenerateTrueNormals ? "On" : "Off") << "\n";
  os << indent << "NumberOfSurfacePoints: " << this->NumberOfSurfacePoints << "\n";
  os << indent << "NumberOfOutliers: " << this->NumberOfOutliers << "\n";
  os << indent << "NumberOfNearOutliers: " << this->NumberOfNearOutliers << "\n";
  os << indent << "ComputedPixelAngle: " << this->ComputedPixelAngle << "\n";
  os << indent << "ComputedNumberOfRays: " << this->ComputedNumberOfRays << "\n";
}
