#include "vtkIterativeConsolidation.h"

#include "vtkAPSSRepulsion.h"
#include "vtkAppendPolyData.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkConsolidationSelection.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkInterpolatoryUpsampling.h"
#include "vtkMath.h"
#include "vtkMeanShiftOutlierRemoval.h"
#include "vtkObjectFactory.h"
#include "vtkOrientedNormalEstimation.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWLOPFilter.h"

#include "Kernels/AlgebraicQuadric.h"
#include "Kernels/BucketedPoints.h"
#include "Kernels/PCANormal.h"
#include "Kernels/Statistics.h"
#include "Kernels/Surround.h"
#include "Kernels/WLOP.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkIterativeConsolidation);

namespace
{

enum Stage
{
  WLOP_STAGE,
  OUTLIER_STAGE,
  NORMAL_STAGE,
  REPULSION_STAGE,
  UPSAMPLING_STAGE,
  SELECTION_STAGE,
  NUMBER_OF_STAGES
};
// "particles": WLOP in pass 0, gathering the merged points in later passes.
const char* const StageNames[NUMBER_OF_STAGES] = { "particles", "outliers", "normals", "repulsion",
  "upsampling", "selection" };

// Runs one inner filter with its progress mapped onto [begin, end] of the composite's and its
// error messages caught; returns the message of the first error ("" = none).
class StageRunner
{
public:
  StageRunner(vtkAlgorithm* owner)
    : Owner(owner)
  {
  }

  std::string Run(vtkAlgorithm* filter, double begin, double end)
  {
    filter->SetContainerAlgorithm(this->Owner);
    this->Begin = begin;
    this->End = end;
    this->Error.clear();
    vtkNew<vtkCallbackCommand> progress;
    progress->SetClientData(this);
    progress->SetCallback(
      [](vtkObject* caller, unsigned long, void* data, void*)
      {
        auto* self = static_cast<StageRunner*>(data);
        const double p = static_cast<vtkAlgorithm*>(caller)->GetProgress();
        self->Owner->UpdateProgress(self->Begin + (self->End - self->Begin) * p);
      });
    vtkNew<vtkCallbackCommand> error;
    error->SetClientData(this);
    error->SetCallback(
      [](vtkObject*, unsigned long, void* data, void* message)
      {
        auto* self = static_cast<StageRunner*>(data);
        if (self->Error.empty() && message)
        {
          self->Error = static_cast<const char*>(message);
        }
      });
    const unsigned long progressTag = filter->AddObserver(vtkCommand::ProgressEvent, progress);
    const unsigned long errorTag = filter->AddObserver(vtkCommand::ErrorEvent, error);
    filter->Update();
    filter->RemoveObserver(progressTag);
    filter->RemoveObserver(errorTag);
    return this->Error;
  }

private:
  vtkAlgorithm* Owner;
  double Begin = 0.0;
  double End = 1.0;
  std::string Error;
};

// An unsigned char array of `n` copies of `value`.
vtkSmartPointer<vtkUnsignedCharArray> Flags(const char* name, vtkIdType n, unsigned char value)
{
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(n);
  std::fill_n(array->GetPointer(0), n, value);
  return array;
}

// A copy of `points` owned by a new poly data (what the inner filters' outputs are not).
vtkSmartPointer<vtkPolyData> Keep(vtkPolyData* data)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(data);
  return copy;
}

// The particles of the next pass: the current ones (Frozen kept) followed by one Alive, not
// Frozen particle per point of `points` merged in pass `pass`, except where that point is a
// current particle (within 1e-6 h: the up-sampling's output holds the particles too, and those the
// repulsion carried into a gap are merged): that particle is Alive instead of gaining a copy.
// Copies would move as one (the repulsion skips coincident pairs), be merged again, and double in
// number every pass until a particle's k nearest are all copies of it and it has no normal.
// A current particle is also Alive again when it lies within `wakeRadius` of a merged point: the
// front of the extrapolation is where the merged points are, and the particles just behind it
// would otherwise stay where the last pass left them.
vtkSmartPointer<vtkPolyData> NextParticles(
  vtkPolyData* particles, vtkPolyData* points, int pass, double h, double wakeRadius)
{
  vtkDataArray* iteration = points->GetPointData()->GetArray("Iteration");
  vtkDataArray* frozen = particles->GetPointData()->GetArray("Frozen");
  const vtkIdType old = particles->GetNumberOfPoints();
  std::vector<double> merged;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    if (iteration && static_cast<int>(iteration->GetComponent(i, 0)) == pass)
    {
      double x[3];
      points->GetPoint(i, x);
      merged.insert(merged.end(), x, x + 3);
    }
  }
  const vtkIdType count = static_cast<vtkIdType>(merged.size() / 3);
  std::vector<unsigned char> alive(static_cast<std::size_t>(old), 0);
  std::vector<vtkIdType> same(static_cast<std::size_t>(count), -1);
  if (count > 0)
  {
    const vtkSmartPointer<vtkStaticPointLocator> particleLocator =
      vtkPointCloudUtilities::NewLocator(particles);
    const double tolerance = 1e-6 * h;
    vtkPointCloudUtilities::For(0, count,
      [&](vtkIdType begin, vtkIdType end)
      {
        double d2 = 0.0;
        for (vtkIdType i = begin; i < end; ++i)
        {
          same[i] = particleLocator->FindClosestPointWithinRadius(tolerance, &merged[3 * i], d2);
        }
      });
    for (vtkIdType i = 0; i < count; ++i)
    {
      if (same[i] >= 0)
      {
        alive[same[i]] = 1;
      }
    }
  }
  if (wakeRadius > 0.0 && count > 0)
  {
    auto set = vtkPointCloudUtilities::WrapCoordinates(merged);
    const vtkSmartPointer<vtkStaticPointLocator> mergedLocator =
      vtkPointCloudUtilities::NewLocator(set);
    vtkPointCloudUtilities::For(0, old,
      [&](vtkIdType begin, vtkIdType end)
      {
        double x[3];
        double d2 = 0.0;
        for (vtkIdType i = begin; i < end; ++i)
        {
          particles->GetPoint(i, x);
          if (mergedLocator->FindClosestPointWithinRadius(wakeRadius, x, d2) >= 0)
          {
            alive[i] = 1;
          }
        }
      });
  }
  const vtkSmartPointer<vtkPoints> xyz =
    vtkPointCloudUtilities::CopyAsDouble(particles->GetPoints());
  for (vtkIdType i = 0; i < count; ++i)
  {
    if (same[i] < 0)
    {
      xyz->InsertNextPoint(&merged[3 * i]);
    }
  }
  const vtkIdType n = xyz->GetNumberOfPoints();
  auto next = vtkSmartPointer<vtkPolyData>::New();
  next->SetPoints(xyz);
  auto aliveArray = Flags("Alive", n, 1);
  std::copy(alive.begin(), alive.end(), aliveArray->GetPointer(0));
  next->GetPointData()->AddArray(aliveArray);
  auto frozenArray = Flags("Frozen", n, 0);
  for (vtkIdType i = 0; i < old; ++i)
  {
    frozenArray->SetValue(i, frozen && frozen->GetComponent(i, 0) != 0.0 ? 1 : 0);
  }
  next->GetPointData()->AddArray(frozenArray);
  vtkPointCloudUtilities::GenerateVertexCells(next);
  return next;
}

// A scan whose points carry their sensor's position (the point array "SensorPosition", as
// vtkVirtualScanner writes it and as scanners record their stations) tells what the sensors
// would have seen: a point off the data that faces a sensor within SeenIncidence, with nothing
// scanned between them, would have been measured, so no surface is there (the curtains under a
// chair's seat, a web between two ears, the skirt of a free rim, each facing a view that saw
// past it). Grazing fills (a band between views), undersides and occluded regions (between the
// legs) are not affected. At most MaximumSensors distinct positions (stations); more (a moving
// sensor) are not used, with a warning.
constexpr double SeenIncidence = 60.0; // degrees
constexpr std::size_t MaximumSensors = 64;

// The scanned points (P after pass 0's outlier removal), for the distance queries of the reach,
// the confidence and the far projection: hundreds of thousands a consolidation, most from points
// near the scan, so they search growing balls from a quarter of h (BucketedPoints::
// NearestDistance2). vtkStaticPointLocator::FindClosestPointWithinRadius read every point within
// the reach (1.5 h, thousands) and was 4 % of a consolidation.
struct ScannedPoints
{
  pcc::BucketedPoints Grid;
  double Start = 0.0;

  ScannedPoints() = default;
  ScannedPoints(vtkPolyData* points, double h)
    : Grid(vtkPointCloudUtilities::BucketPoints(
        vtkPointCloudUtilities::GetCoordinates(points->GetPoints()), 0.25 * h))
    , Start(0.25 * h)
  {
    points->GetBounds(this->Box);
    for (int c = 0; c < 3; ++c)
    {
      this->Box[2 * c] -= h;
      this->Box[2 * c + 1] += h;
    }
    // The distinct sensor positions (see SeenFromASensor), if the scan has them.
    vtkDataArray* sensors = points->GetPointData()->GetArray("SensorPosition");
    if (!sensors || sensors->GetNumberOfComponents() != 3)
    {
      return;
    }
    std::set<std::array<double, 3>> distinct;
    for (vtkIdType i = 0; i < sensors->GetNumberOfTuples() && distinct.size() <= MaximumSensors;
         ++i)
    {
      std::array<double, 3> s;
      sensors->GetTuple(i, s.data());
      if (std::isfinite(s[0]) && std::isfinite(s[1]) && std::isfinite(s[2]))
      {
        distinct.insert(s);
      }
    }
    if (distinct.size() <= MaximumSensors)
    {
      this->Sensors.assign(distinct.begin(), distinct.end());
    }
    else
    {
      this->TooManySensors = true;
    }
  }
  /// The squared distance from x to the nearest scanned point, infinity beyond `radius`.
  double Distance2(const double x[3], double radius) const
  {
    return this->Grid.NearestDistance2(x, radius, this->Start);
  }
  bool Within(const double x[3], double radius) const
  {
    return this->Distance2(x, radius) <= radius * radius;
  }

  /// Each scanned point's side: the normal of the nearest of `particles` (in grid order).
  void Orient(vtkPolyData* particles)
  {
    vtkDataArray* normals = particles->GetPointData()->GetNormals();
    if (!normals || normals->GetNumberOfComponents() != 3)
    {
      return;
    }
    const vtkSmartPointer<vtkStaticPointLocator> locator =
      vtkPointCloudUtilities::NewLocator(particles);
    const std::size_t n = this->Grid.Ids.size();
    this->Normals.resize(3 * n);
    vtkPointCloudUtilities::For(0, static_cast<vtkIdType>(n),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType s = begin; s < end; ++s)
        {
          normals->GetTuple(
            locator->FindClosestPoint(&this->Grid.Coordinates[3 * s]), &this->Normals[3 * s]);
        }
      });
  }

  /// Whether a scanned point within `radius` of x faces the way of n (any, if not oriented):
  /// near the rim of a thin part, the scanned points of its other sheet face the other way.
  bool Facing(const double x[3], const double n[3], double radius) const
  {
    if (this->Normals.empty())
    {
      return this->Within(x, radius);
    }
    const double radius2 = radius * radius;
    bool facing = false;
    this->Grid.Near(x, radius)(
      [&](std::int64_t s, const double* p)
      {
        const double* q = &this->Normals[3 * s];
        facing = facing ||
          (pcc::detail::Distance2(x, p) <= radius2 &&
            q[0] * n[0] + q[1] * n[1] + q[2] * n[2] >= 0.0);
      });
    return facing;
  }

  /// Whether a sensor would have seen x, a point off the data with unit normal n: one of the
  /// Sensors faces it within SeenIncidence (x faces it at most that far from head-on) and the
  /// segment from x to it holds no scanned point within h / 2 from h on (where a ray 60 degrees
  /// off the normal has risen h / 2 above the tangent plane, clear of the rims beside x), up to
  /// where it leaves the scan's box (the scan is all there is to occlude it).
  bool SeenFromASensor(const double x[3], const double n[3], double h) const
  {
    static const double cosine = std::cos(vtkMath::RadiansFromDegrees(SeenIncidence));
    for (const std::array<double, 3>& sensor : this->Sensors)
    {
      double u[3] = { sensor[0] - x[0], sensor[1] - x[1], sensor[2] - x[2] };
      const double length = vtkMath::Normalize(u);
      if (!(length > 0.0) || vtkMath::Dot(u, n) < cosine)
      {
        continue;
      }
      // Where the ray leaves the box (x is inside it: off the data, but within the reach).
      double exit = length;
      for (int c = 0; c < 3; ++c)
      {
        if (u[c] > 0.0)
        {
          exit = std::min(exit, (this->Box[2 * c + 1] - x[c]) / u[c]);
        }
        else if (u[c] < 0.0)
        {
          exit = std::min(exit, (this->Box[2 * c] - x[c]) / u[c]);
        }
      }
      bool occluded = false;
      for (double t = h; !occluded && t < exit; t += 0.5 * h)
      {
        const double y[3] = { x[0] + t * u[0], x[1] + t * u[1], x[2] + t * u[2] };
        occluded = this->Within(y, 0.5 * h);
      }
      if (!occluded)
      {
        return true;
      }
    }
    return false;
  }

  std::vector<double> Normals;
  double Box[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 }; ///< the scan's bounds grown by h
  std::vector<std::array<double, 3>> Sensors;
  bool TooManySensors = false;
};

// The points of `set` whose flag in `keep` is set, with their point data.
vtkSmartPointer<vtkPolyData> Extract(vtkPolyData* set, const std::vector<unsigned char>& keep)
{
  vtkNew<vtkIdList> ids;
  for (vtkIdType i = 0; i < set->GetNumberOfPoints(); ++i)
  {
    if (keep[i])
    {
      ids->InsertNextId(i);
    }
  }
  auto kept = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> xyz;
  xyz->SetDataTypeToDouble();
  xyz->SetNumberOfPoints(ids->GetNumberOfIds());
  set->GetPoints()->GetPoints(ids, xyz);
  kept->SetPoints(xyz);
  kept->GetPointData()->CopyAllocate(set->GetPointData(), ids->GetNumberOfIds());
  kept->GetPointData()->CopyData(set->GetPointData(), ids);
  return kept;
}

// A point of P with fewer than IsolationCount points (itself included) within IsolationFactor x
// KNearestStartingRadius(IsolationNeighbors) (1.25 x the median distance to the 8th nearest point)
// is an isolated stray sample: a surface point has about 200 there, so a region loses points only
// where it is some 30-50 x sparser than the scan's median. They leave P before WLOP, unless Frozen:
// WLOP's attraction weighs each point by the inverse of its density, so an isolated point counts
// like hundreds of surface points, and the particles drawn from them (each far from any other
// particle) inflated the automatic h (2 % box outliers: 0.175 -> 0.198 on the trefoil scan), so the
// same surface was consolidated at another scale with and without outliers (docs/ALGORITHM.md).
constexpr int IsolationNeighbors = 8;
constexpr double IsolationFactor = 4.0;
constexpr int IsolationCount = 4;

// The automatic h = SupportRadiusFactor x Lavg of the pass-0 particles (WLOP's own default is the
// paper's 2). Measured with the isolated points removed (the trefoil test's scans with 2 %
// outliers, seeds 3-11, and the bench's without, seeds 1-4; docs/ALGORITHM.md): at 2 the
// completeness target (97 %) is missed on both (97.08 / 96.96 % mean); at 2.25 residue means
// 0.114 / 0.180 %, completeness 97.93 / 97.73 %, hole fill 89.2 / 87.9 %, where the code before
// both changes gave 0.291 / 0.137 %, 97.88 / 96.96 %, 89.3 / 84.1 %.
constexpr double SupportRadiusFactor = 2.25;

// P without its isolated points (see IsolationFactor); `removed` counts them.
vtkSmartPointer<vtkPolyData> RemoveIsolated(vtkPolyData* points, vtkIdType& removed)
{
  const vtkIdType n = points->GetNumberOfPoints();
  const std::vector<double> xyz = vtkPointCloudUtilities::GetCoordinates(points->GetPoints());
  const double radius = IsolationFactor *
    vtkPointCloudUtilities::KNearestStartingRadius(
      xyz, IsolationNeighbors, vtkPointCloudUtilities::GetBoundingBoxDiagonal(points));
  const std::vector<int> counts =
    vtkPointCloudUtilities::CountNeighbors(xyz, radius, IsolationCount);
  const std::vector<unsigned char> frozen =
    vtkPointCloudUtilities::GetFlags(points->GetPointData()->GetArray("Frozen"), n, 0);
  std::vector<unsigned char> keep(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    keep[i] = frozen[i] || counts[i] >= IsolationCount;
  }
  removed = n - std::count(keep.begin(), keep.end(), 1);
  if (removed == 0)
  {
    return points;
  }
  vtkSmartPointer<vtkPolyData> kept = Extract(points, keep);
  vtkPointCloudUtilities::GenerateVertexCells(kept);
  return kept;
}

// `moved` (the repulsion's output, in the order of `before`) with every particle whose flag in
// `keep` is 0 put back where it was in `before`.
void HoldBack(vtkPolyData* moved, vtkPolyData* before, const std::vector<unsigned char>& keep)
{
  const vtkSmartPointer<vtkPoints> xyz = vtkPointCloudUtilities::CopyAsDouble(moved->GetPoints());
  for (vtkIdType i = 0; i < moved->GetNumberOfPoints(); ++i)
  {
    if (!keep[i])
    {
      xyz->SetPoint(i, before->GetPoint(i));
    }
  }
  moved->SetPoints(xyz);
}

// Growth only where data bound it (docs/ALGORITHM.md "Growth only where data bound it"). A point
// farther than SupportDistance x h from the scan is extrapolated; it is kept only where the
// particles on the data (those within SupportDistance x h of the scan) surround it on its tangent
// plane within SurroundRadius x h (Kernels/Surround.h): within SurroundElevation of the plane,
// with normals within SurroundNormalAngle of its own, leaving no empty arc wider than
// SurroundEmptyAngle. A hole or a band that the reach lets the loop fill (up to 2 x ReachFactor x
// h wide) has its rims all around its fill within the radius; a front past a free rim has the
// data behind it only (an empty arc of half the circle), and the other sheet of a thin part lies
// below the plane with its normals the other way.
constexpr double SupportDistance = 0.25;
constexpr double SurroundRadius = 8.0;
constexpr double SurroundElevation = 45.0; // degrees
constexpr double SurroundNormalAngle = 60.0;
constexpr double SurroundEmptyAngle = 160.0;
// And its normal must differ from that of the nearest particle on the data by at most
// FrontTurnSlack plus the turn of a circle of radius FrontTurnRadius x h over the distance between
// them (1 radian per h): a flap that bends off the data (the curtains under a chair's seat) turns
// faster than any surface the particles' h-wide fits hold, while the fill of a band across a
// tube of radius 1.3 h (the trefoil) turns with the tube. Measured (docs/JOURNAL.md): chair
// residue 6.1 -> 3.3 % (four views from above), eared head 0.29 -> 0.13 % (two views); with a
// slack of 20 degrees the trefoil test's completeness fell to 96.9 % (target 97 %).
constexpr double FrontTurnSlack = 30.0; // degrees
constexpr double FrontTurnRadius = 1.0;

// The particles on the data (see SupportDistance) in a grid, with their unit normals in its order.
struct DataParticles
{
  pcc::BucketedPoints Grid;
  std::vector<double> Normals;
};

// The point normals of `set` ("Normals" or the active normals), or null.
vtkDataArray* NormalsOf(vtkPolyData* set)
{
  vtkDataArray* normals = set->GetPointData()->GetNormals();
  if (!normals)
  {
    normals = set->GetPointData()->GetArray("Normals");
  }
  return normals && normals->GetNumberOfComponents() == 3 ? normals : nullptr;
}

DataParticles MakeDataParticles(vtkPolyData* particles, const ScannedPoints& scanned, double h)
{
  vtkDataArray* normals = NormalsOf(particles);
  std::vector<double> xyz;
  std::vector<double> unit;
  for (vtkIdType i = 0; normals && i < particles->GetNumberOfPoints(); ++i)
  {
    double n[3];
    normals->GetTuple(i, n);
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    double x[3];
    particles->GetPoint(i, x);
    if (length > 0.0 && scanned.Facing(x, n, SupportDistance * h))
    {
      xyz.insert(xyz.end(), x, x + 3);
      unit.insert(unit.end(), { n[0] / length, n[1] / length, n[2] / length });
    }
  }
  DataParticles data;
  data.Grid = vtkPointCloudUtilities::BucketPoints(xyz, 0.25 * SurroundRadius * h);
  data.Normals.resize(unit.size());
  for (std::size_t s = 0; s < data.Grid.Ids.size(); ++s)
  {
    std::copy_n(&unit[3 * data.Grid.Ids[s]], 3, &data.Normals[3 * s]);
  }
  return data;
}

// For each point of `set`: 1 where it lies within `reach` of the scan (no bound where `reach` is
// 0) and is on the data, or surrounded by the data particles (see SupportDistance) where no
// sensor would have seen it (see SeenIncidence), else 0. A point without a normal counts as on
// the data.
std::vector<unsigned char> Supported(
  vtkPolyData* set, const ScannedPoints& scanned, const DataParticles& data, double h, double reach)
{
  vtkDataArray* normals = NormalsOf(set);
  pcc::SurroundOptions options;
  options.Radius = SurroundRadius * h;
  options.MaxElevationTan = std::tan(vtkMath::RadiansFromDegrees(SurroundElevation));
  options.MinNormalDot = std::cos(vtkMath::RadiansFromDegrees(SurroundNormalAngle));
  options.MaxEmptyAngle = vtkMath::RadiansFromDegrees(SurroundEmptyAngle);
  const double turnSlack = vtkMath::RadiansFromDegrees(FrontTurnSlack);
  std::vector<unsigned char> supported(static_cast<std::size_t>(set->GetNumberOfPoints()), 0);
  vtkPointCloudUtilities::For(0, set->GetNumberOfPoints(),
    [&](vtkIdType begin, vtkIdType end)
    {
      double x[3];
      double n[3];
      std::vector<std::pair<double, std::int64_t>> nearest;
      for (vtkIdType i = begin; i < end; ++i)
      {
        set->GetPoint(i, x);
        const double d2 = scanned.Distance2(x, reach > 0.0 ? reach : SurroundRadius * h);
        if (reach > 0.0 && d2 > reach * reach)
        {
          continue;
        }
        const double near = SupportDistance * h;
        if (!normals)
        {
          supported[i] = 1;
          continue;
        }
        normals->GetTuple(i, n);
        const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (!(length > 0.0) || (d2 <= near * near && scanned.Facing(x, n, near)))
        {
          supported[i] = 1;
          continue;
        }
        for (double& c : n)
        {
          c /= length;
        }
        // The nearest particle on the data (every surrounded point has one within the radius).
        data.Grid.NearestSorted(x, 1, options.Radius, nearest);
        if (nearest.empty() || std::sqrt(nearest[0].first) > options.Radius)
        {
          continue;
        }
        const double* m = &data.Normals[3 * nearest[0].second];
        const double turn =
          std::min(turnSlack + std::sqrt(nearest[0].first) / (FrontTurnRadius * h), vtkMath::Pi());
        if (m[0] * n[0] + m[1] * n[1] + m[2] * n[2] < std::cos(turn))
        {
          continue;
        }
        supported[i] =
          pcc::Surrounded(x, n, data.Grid.Near(x, options.Radius), data.Normals.data(), options) &&
          !scanned.SeenFromASensor(x, n, h);
      }
    });
  return supported;
}

// Fronts that cannot close (OnlyClosingFills). After the last pass a particle off the data (no
// scanned point within SupportDistance x h) is on a front when the
// particles within FrontRadius x h around it (near its tangent plane and facing its way, as in
// Supported) leave an empty arc wider than FrontArc (Kernels/Surround.h); the front faces the
// middle of that arc. It can close when a particle on the data, facing its way, lies ahead of it
// within the widest gap the reach closes (2 x ReachFactor x h) and within FrontCone of that
// direction (a particle with no living particle within FrontRadius x h faces no way, and goes). A
// front that cannot close is growth into a hole too wide to fill: past a rounded edge onto a face
// that no view saw (a mug's base, a chair seat's underside, a box on the floor) it continues the
// edge's curve and lands 1-3 % of D off the face. Such fronts are taken back row by row until none
// is left (at most PeelRounds rows); a hole's fill whose fronts met, and a band whose fronts
// stopped at most 2 x ReachFactor x h apart, keep theirs. The partial fills of wider bands go too,
// and they are mostly right (the trefoil test's completeness 97.0 -> 92.7 %), but nothing in the
// data tells them from the skirts (docs/JOURNAL.md): on by default, since a surface the data do
// not bound is worse than a hole (the chair's residue 2.8-4.5 -> 0.04-0.32 %).
constexpr double FrontRadius = 1.0;
constexpr double FrontArc = 150.0; // degrees
constexpr double FrontCone = 45.0; // degrees
constexpr int PeelRounds = 16;

// Every particle of a set in one grid (cells of FrontRadius x h), with its unit normal in the
// grid's order, and whether it may move: it has a normal and is not Frozen.
struct ParticleGrid : pcc::BucketedPoints
{
  ParticleGrid(vtkPolyData* particles, vtkDataArray* normals, double h)
    : pcc::BucketedPoints(vtkPointCloudUtilities::BucketPoints(
        vtkPointCloudUtilities::GetCoordinates(particles->GetPoints()), FrontRadius * h))
    , Unit(3 * this->Ids.size())
    , Moves(vtkPointCloudUtilities::GetFlags(
        particles->GetPointData()->GetArray("Frozen"), particles->GetNumberOfPoints(), 0))
  {
    for (std::size_t g = 0; g < this->Ids.size(); ++g)
    {
      const vtkIdType i = this->Ids[g];
      double* m = &this->Unit[3 * g];
      normals->GetTuple(i, m);
      const double length = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
      this->Moves[i] = length > 0.0 && !this->Moves[i];
      for (int c = 0; c < 3 && length > 0.0; ++c)
      {
        m[c] /= length;
      }
    }
  }
  std::vector<double> Unit;
  std::vector<unsigned char> Moves; ///< by input id
};

// The tangent-plane neighbourhood of a front (see FrontRadius).
pcc::SurroundOptions FrontOptions(double h)
{
  pcc::SurroundOptions options;
  options.Radius = FrontRadius * h;
  options.MaxElevationTan = std::tan(vtkMath::RadiansFromDegrees(SurroundElevation));
  options.MinNormalDot = std::cos(vtkMath::RadiansFromDegrees(SurroundNormalAngle));
  return options;
}

// Per particle of `particles`: 0 where it lies on a row of a front that cannot close (see
// FrontRadius), else 1.
std::vector<unsigned char> ClosingFills(vtkPolyData* particles, const ScannedPoints& scanned,
  const DataParticles& data, double h, double reach)
{
  vtkDataArray* normals = NormalsOf(particles);
  const vtkIdType n = particles->GetNumberOfPoints();
  std::vector<unsigned char> alive(static_cast<std::size_t>(n), 1);
  if (!normals || reach <= 0.0)
  {
    return alive;
  }
  // The rows taken back are skipped through `alive`.
  const ParticleGrid grid(particles, normals, h);
  std::vector<unsigned char> off(static_cast<std::size_t>(n));
  for (std::size_t g = 0; g < grid.Ids.size(); ++g)
  {
    const vtkIdType i = grid.Ids[g];
    // Off the data: no scanned point within SupportDistance x h, whichever way it faces. What is
    // taken back must be no measured surface; with the facing test of Supported, the particles
    // on the walls of the pieces that face each other across their gaps went too (completeness of
    // the pieces from above 72.4 -> 60.8 %).
    off[i] = grid.Moves[i] && !scanned.Within(&grid.Coordinates[3 * g], SupportDistance * h);
  }
  const pcc::SurroundOptions options = FrontOptions(h);
  const double arc = vtkMath::RadiansFromDegrees(FrontArc);
  const double cone = std::cos(vtkMath::RadiansFromDegrees(FrontCone));
  const double ahead = 2.0 * reach;
  const double ahead2 = ahead * ahead;
  for (int row = 0; row < PeelRounds; ++row)
  {
    std::vector<unsigned char> peel(static_cast<std::size_t>(n), 0);
    vtkPointCloudUtilities::For(0, static_cast<vtkIdType>(grid.Ids.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        double middle[3];
        for (vtkIdType g = begin; g < end; ++g)
        {
          const vtkIdType i = grid.Ids[g];
          if (!alive[i] || !off[i])
          {
            continue;
          }
          const double* x = &grid.Coordinates[3 * g];
          const double* m = &grid.Unit[3 * g];
          const auto living = [&](auto&& f)
          {
            grid.Near(x, options.Radius)(
              [&](std::int64_t s, const double* p)
              {
                if (alive[grid.Ids[s]])
                {
                  f(s, p);
                }
              });
          };
          if (pcc::WidestEmptyArc(x, m, living, grid.Unit.data(), options, middle) <= arc)
          {
            continue;
          }
          bool closes = false;
          data.Grid.Near(x, ahead)(
            [&](std::int64_t s, const double* p)
            {
              const double d[3] = { p[0] - x[0], p[1] - x[1], p[2] - x[2] };
              const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
              const double* q = &data.Normals[3 * s];
              closes = closes ||
                (r2 <= ahead2 && r2 > 0.0 && q[0] * m[0] + q[1] * m[1] + q[2] * m[2] > 0.0 &&
                  vtkMath::Dot(d, middle) >= cone * std::sqrt(r2));
            });
          peel[i] = !closes;
        }
      });
    if (std::find(peel.begin(), peel.end(), 1) == peel.end())
    {
      break;
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      alive[i] = alive[i] && !peel[i];
    }
  }
  return alive;
}

// Free rims held at the data's edge. The repulsion pushes the last particle of a free rim (a
// border where the data end, or the rim of a hole left open) outward, and the support test stops
// it only once no scanned point lies within SupportDistance x h (0.23 h past the last one), or
// never where a stray point past the border (a box outlier near the surface's extension, a
// scanner's mixed pixel at a silhouette) keeps it on the data. After the last pass a particle on
// the data whose neighbours leave an empty arc wider than FrontArc (as for the fronts, see
// FrontRadius) is moved back along the middle of that arc to the RimRank-th farthest scanned
// point within h that faces its way: one or two stray points do not count as the data's extent,
// and where the data end, the rim ends. Particles off the data (the fronts of the fills that
// close) keep their places.
constexpr int RimRank = 3;

// Moves the rim particles of `particles` (see RimRank); returns how many moved. A rim particle
// whose neighbours along the rim lay farther out before they moved back has its empty arc
// narrowed by them, so the moves repeat (at most RimRounds times) until none is left.
constexpr int RimRounds = 4;
vtkIdType HoldRimsAtTheData(vtkPolyData* particles, const ScannedPoints& scanned, double h)
{
  vtkDataArray* normals = NormalsOf(particles);
  if (!normals)
  {
    return 0;
  }
  const pcc::SurroundOptions options = FrontOptions(h);
  const double arc = vtkMath::RadiansFromDegrees(FrontArc);
  const double near = SupportDistance * h;
  const double h2 = h * h;
  std::vector<unsigned char> moved(static_cast<std::size_t>(particles->GetNumberOfPoints()), 0);
  for (int round = 0; round < RimRounds; ++round)
  {
    const ParticleGrid grid(particles, normals, h);
    // Shifts along the arc's middle, from the positions before this round's moves (the same at
    // any thread count and in any order).
    std::vector<double> shift(grid.Coordinates.size(), 0.0);
    vtkPointCloudUtilities::For(0, static_cast<vtkIdType>(grid.Ids.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        double middle[3];
        double side[3];
        for (vtkIdType g = begin; g < end; ++g)
        {
          const double* x = &grid.Coordinates[3 * g];
          const double* m = &grid.Unit[3 * g];
          if (!grid.Moves[grid.Ids[g]] || !scanned.Within(x, near) ||
            pcc::WidestEmptyArc(
              x, m, grid.Near(x, options.Radius), grid.Unit.data(), options, middle) <= arc)
          {
            continue;
          }
          // The RimRank largest extents along the middle, largest first, of the scanned points
          // within h in a strip SupportDistance x h wide each side of it (a wider one reaches
          // the data beside the rim where the middle is oblique to it).
          vtkMath::Cross(m, middle, side);
          std::array<double, RimRank> extent;
          extent.fill(-std::numeric_limits<double>::infinity());
          scanned.Grid.Near(x, h)(
            [&](std::int64_t s, const double* p)
            {
              const double d[3] = { p[0] - x[0], p[1] - x[1], p[2] - x[2] };
              if (vtkMath::Dot(d, d) > h2 || std::abs(vtkMath::Dot(d, side)) > near ||
                (!scanned.Normals.empty() && vtkMath::Dot(&scanned.Normals[3 * s], m) < 0.0))
              {
                return;
              }
              double t = vtkMath::Dot(d, middle);
              for (double& e : extent)
              {
                if (t > e)
                {
                  std::swap(t, e);
                }
              }
            });
          const double back = extent.back();
          if (back < 0.0 && std::isfinite(back))
          {
            for (int c = 0; c < 3; ++c)
            {
              shift[3 * g + c] = back * middle[c];
            }
          }
        }
      });
    bool any = false;
    for (std::size_t g = 0; g < grid.Ids.size(); ++g)
    {
      const double* d = &shift[3 * g];
      if (d[0] != 0.0 || d[1] != 0.0 || d[2] != 0.0)
      {
        const double* x = &grid.Coordinates[3 * g];
        particles->GetPoints()->SetPoint(grid.Ids[g], x[0] + d[0], x[1] + d[1], x[2] + d[2]);
        moved[grid.Ids[g]] = 1;
        any = true;
      }
    }
    particles->GetPoints()->Modified();
    if (!any)
    {
      break;
    }
  }
  return std::count(moved.begin(), moved.end(), 1);
}

// Input that is no surface at the scale h: a particle lies on a curve (or a strand thinner than
// h) when its NonSurfaceNeighbors nearest particles spread along one direction only (PCA,
// lambda_1 < CurveRatio lambda_2: a disc of neighbours gives about 1, a line of them the square
// of its width over its length), and in a scattered volume (vegetation, a noise cloud) when the
// confidence of its normal is below ScatterConfidence (vtkOrientedNormalEstimation's
// NormalConfidence separates the two sheets of a thin plate first, so a plate stays a surface).
// The loop treats every particle as a piece of surface and would turn curves and clouds into
// sheets that are not in the data. Past NonSurfaceWarning of the particles it says so, and the
// particles in regions on no surface (SetAside) leave the loop and come out as they are. Below
// it (the scans of the built-in shapes: at most 4 %, near outliers over the surface) nothing
// changes: the repulsion projects those particles onto the surface, and set aside they came out
// where they were (the NN CV of the eared head's Fig. 10 scan 0.158 -> 0.173).
constexpr int NonSurfaceNeighbors = 16;
constexpr double CurveRatio = 0.05;
constexpr double ScatterConfidence = 0.5;
constexpr double NonSurfaceWarning = 0.2;
// Where fewer than SurfaceMinimum of the particles are left on a surface after a set-aside, the
// input is taken for no surface at all (a figure-eight curve leaves 3 % at its crossing):
// nothing is consolidated, and the outputs are all the particles, flagged NoSurface 1.
constexpr double SurfaceMinimum = 0.1;

struct NonSurface
{
  std::vector<unsigned char> Kind; ///< per particle: 0 surface, 1 curve, 2 scattered
  /// per particle, its NonSurfaceNeighbors + 1 nearest (itself first), as particle ids
  std::vector<std::int64_t> Nearest;
  double Curves = 0.0;    ///< fraction of the particles on curves
  double Scattered = 0.0; ///< fraction in scattered volumes
};

NonSurface MeasureNonSurface(vtkPolyData* particles)
{
  const std::vector<double> xyz = vtkPointCloudUtilities::GetCoordinates(particles->GetPoints());
  const vtkIdType n = particles->GetNumberOfPoints();
  vtkDataArray* confidence = particles->GetPointData()->GetArray("NormalConfidence");
  NonSurface result;
  result.Kind.assign(static_cast<std::size_t>(n), 0);
  if (n <= NonSurfaceNeighbors || !confidence)
  {
    return result;
  }
  const double start = vtkPointCloudUtilities::KNearestStartingRadius(
    xyz, NonSurfaceNeighbors, vtkPointCloudUtilities::GetBoundingBoxDiagonal(particles));
  const pcc::BucketedPoints grid = vtkPointCloudUtilities::BucketPoints(xyz, start);
  std::vector<unsigned char>& kind = result.Kind;
  const std::size_t k = NonSurfaceNeighbors + 1;
  result.Nearest.resize(k * static_cast<std::size_t>(n));
  vtkPointCloudUtilities::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<std::pair<double, std::int64_t>> nearest;
      std::vector<std::int64_t> sorted;
      for (vtkIdType i = begin; i < end; ++i)
      {
        grid.NearestSorted(&xyz[3 * i], k, start, nearest);
        sorted.clear();
        for (std::size_t j = 0; j < k; ++j)
        {
          sorted.push_back(nearest[j].second);
          result.Nearest[k * i + j] = grid.Ids[nearest[j].second];
        }
        if (confidence->GetComponent(i, 0) < ScatterConfidence)
        {
          kind[i] = 2;
          continue;
        }
        const pcc::PCANormalResult pca =
          pcc::PCANormal(grid.Coordinates.data(), sorted.data(), sorted.size());
        kind[i] = pca.Eigenvalues[1] < CurveRatio * pca.Eigenvalues[2] ? 1 : 0;
      }
    });
  result.Curves = static_cast<double>(std::count(kind.begin(), kind.end(), 1)) / n;
  result.Scattered = static_cast<double>(std::count(kind.begin(), kind.end(), 2)) / n;
  return result;
}

// The particles that leave the loop (see NonSurfaceWarning): those where at least half of the
// NonSurfaceNeighbors + 1 nearest particles (itself included) lie on no surface (`kind`
// nonzero). The vote keeps the few near outliers over a surface, which the repulsion projects
// onto it, and takes the particles of a vegetation blob whose own neighbourhood happens to look
// flat.
std::vector<unsigned char> SetAside(const NonSurface& nonSurface)
{
  const std::vector<unsigned char>& kind = nonSurface.Kind;
  std::vector<unsigned char> aside(kind.size(), 0);
  const std::size_t k = NonSurfaceNeighbors + 1;
  if (nonSurface.Nearest.size() != k * kind.size())
  {
    return aside; // too few particles, or no confidences: nothing was classified
  }
  for (std::size_t i = 0; i < kind.size(); ++i)
  {
    const std::int64_t* nearest = &nonSurface.Nearest[k * i];
    const auto votes =
      std::count_if(nearest, nearest + k, [&](std::int64_t j) { return kind[j] != 0; });
    aside[i] = 2 * static_cast<std::size_t>(votes) >= k;
  }
  return aside;
}

// `set` with the flag array NoSurface (unsigned char, all `value`) and vertex cells.
vtkSmartPointer<vtkPolyData> Flagged(vtkPolyData* set, unsigned char value)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(set);
  out->GetPointData()->AddArray(Flags("NoSurface", set->GetNumberOfPoints(), value));
  if (out->GetNumberOfCells() == 0)
  {
    vtkPointCloudUtilities::GenerateVertexCells(out);
  }
  return out;
}

// The set-aside particles as consolidated output points, with the refinement's arrays: their
// normals, Inserted 0 and Iteration -1 (as the refinement gives its particles), NoSurface 1.
vtkSmartPointer<vtkPolyData> AsideOutput(vtkPolyData* aside)
{
  const vtkIdType n = aside->GetNumberOfPoints();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(aside->GetPoints());
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  vtkDataArray* own = NormalsOf(aside);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double m[3] = { 0.0, 0.0, 0.0 };
    if (own)
    {
      own->GetTuple(i, m);
    }
    normals->SetTuple(i, m);
  }
  out->GetPointData()->SetNormals(normals);
  out->GetPointData()->AddArray(Flags("Inserted", n, 0));
  vtkNew<vtkIntArray> iteration;
  iteration->SetName("Iteration");
  iteration->SetNumberOfValues(n);
  iteration->FillValue(-1);
  out->GetPointData()->AddArray(iteration);
  return Flagged(out, 1);
}

// The fits of the repulsion weigh a particle by exp(-(d / (ConfidenceScale h))^2), d its distance
// to the nearest scanned point (at most 2 h: a weight of e^-100, never 0). Each pass extrapolates
// from the surface of the particles so far, so with equal weights a front extrapolates from the
// front of the pass before, and its errors compound pass by pass; weighted, wherever scanned-side
// particles are within h the surface follows them. Measured on the 200k trefoil scan (seeds 3, 5,
// 7; docs/ALGORITHM.md): residue 0.46 / 0.81 / 0.85 % with equal weights, 0.27 / 0.30 / 0.36 %
// with the scale 1/5, and accuracy, completeness and hole fill better too; scales from 1/6.3 to
// 1/3.2 did about as well, 1/10 lost hole fill (84-87 %).
constexpr double ConfidenceScale = 0.2;

// `particles` with the array "Confidence" (see ConfidenceScale) from the scanned points.
void AddScanConfidence(vtkPolyData* particles, const ScannedPoints& scanned, double h)
{
  vtkNew<vtkDoubleArray> confidence;
  confidence->SetName("Confidence");
  confidence->SetNumberOfValues(particles->GetNumberOfPoints());
  const double farthest = 2.0 * h;
  const double scale2 = ConfidenceScale * ConfidenceScale * h * h;
  vtkPointCloudUtilities::For(0, particles->GetNumberOfPoints(),
    [&](vtkIdType begin, vtkIdType end)
    {
      double x[3];
      for (vtkIdType i = begin; i < end; ++i)
      {
        particles->GetPoint(i, x);
        const double d2 = std::min(scanned.Distance2(x, farthest), farthest * farthest);
        confidence->SetValue(i, std::exp(-d2 / scale2));
      }
    });
  particles->GetPointData()->AddArray(confidence);
}

// After the last pass, each particle farther than FarDistance x h from the scan (not Frozen) is
// moved onto the general quadric (Kernels/AlgebraicQuadric.h) fitted over FarSupport x h to the
// particles weighted by their confidence (ConfidenceScale): in effect to the scanned-side
// particles around it, FarIterations times (fit at the point, project, fit again), and it keeps
// the move if it is at most FarMove x h, more than FarSignificance x the last fit's residual,
// that residual is at most FarResidual x h, and it stays within the reach. Why: the repulsion
// extrapolates a hole's front from the front of the pass before, and the errors of those local
// fits compound pass by pass (the trefoil tube's flaps and sheets, docs/ALGORITHM.md); one fit of
// ten coefficients to the scanned sides on both banks of the band, over a support as wide as the
// tube, closes the circle they lie on. Measured on the final particles of nine trefoil scans
// (200k points; the test's with 2 % outliers, seeds 3-11, the bench's without, seeds 1-4):
// particles beyond 1 % of D 149 -> 32 with a support of 3h and one fit, 18 with 3.5h and three,
// 14 with 4h and three; the support must be wider than the band's fronts are apart.
constexpr double FarDistance = 0.5;
constexpr double FarSupport = 4.0;
constexpr int FarIterations = 3;
constexpr double FarMove = 1.0;
// A particle moves only where it is off the wide quadric by more than FarSignificance x the
// quadric's own misfit to the particles it was fitted to (AlgebraicQuadricResult::Residual):
// where the quadric does not describe the surroundings well (the soles and the head of the
// 60k-point two-legs scan, where 4h is a fifth of the shape), the projection moved 30 particles
// by 0.02-0.18 h and made them worse (mean distance 0.19 -> 0.48 % of D; the output's mean
// 0.059 -> 0.063 %); with the rule 2 of them move. On the trefoil it keeps the far moves of the
// stray particles and skips three quarters of the small ones (numpy, seeds 3 / 11 and bench
// seed 3: particles beyond 1 % of D 18 / 30 / 24 -> 2 / 4 / 8, against 3 / 1 / 5 without the
// rule; moved particles made worse by more than 0.1 % of D 46 / 30 / 44 against 208 / 156 /
// 211).
constexpr double FarSignificance = 2.0;
// And only where that residual is at most FarResidual x h: over the crotch of the feet and the
// two legs (four views from above) the quadric spans the arch no view saw and the legs' inner
// walls, which it cannot follow (0.09-0.16 h), and its moves carried the fill, which the passes
// had closed near the arch, 0.02-0.03 below it (residue 0.157-0.313 -> 0.000-0.123 % with the
// bound); the fits that help, on the trefoil and the torus, stay below 0.11 h (medians 0.03-0.04
// h; docs/JOURNAL.md).
constexpr double FarResidual = 0.1;

// The points the far particles' quadrics are fitted to: the particles sorted by a grid of half the
// support, with their normals and scan confidences (the fits' weights).
struct FarSurface
{
  pcc::BucketedPoints Grid;
  std::vector<double> Normals;
  std::vector<double> Confidence;
};

FarSurface MakeFarSurface(vtkPolyData* particles, const ScannedPoints& scanned, double h)
{
  const vtkIdType n = particles->GetNumberOfPoints();
  AddScanConfidence(particles, scanned, h);
  vtkDataArray* confidenceArray = particles->GetPointData()->GetArray("Confidence");
  vtkDataArray* normalArray = particles->GetPointData()->GetNormals();
  FarSurface surface;
  surface.Grid = vtkPointCloudUtilities::BucketPoints(
    vtkPointCloudUtilities::GetCoordinates(particles->GetPoints()), 0.5 * FarSupport * h);
  surface.Normals.resize(3 * static_cast<std::size_t>(n));
  surface.Confidence.resize(static_cast<std::size_t>(n));
  for (vtkIdType s = 0; s < n; ++s)
  {
    normalArray->GetTuple(surface.Grid.Ids[s], &surface.Normals[3 * s]);
    surface.Confidence[s] = confidenceArray->GetComponent(surface.Grid.Ids[s], 0);
  }
  particles->GetPointData()->RemoveArray("Confidence");
  return surface;
}

// The far particles' projection (see FarDistance), in place: the points of `target` that are not
// Frozen (and, with `insertedOnly`, have a nonzero "Inserted") and lie farther than FarDistance x
// h from the scan move onto the wide quadrics of `surface`; their normals, where `target` has
// them, become the quadric's. Returns how many moved.
vtkIdType ProjectFarPoints(vtkPolyData* target, bool insertedOnly, const FarSurface& surface,
  const ScannedPoints& scanned, double h, double reach)
{
  const vtkIdType m = target->GetNumberOfPoints();
  const std::vector<unsigned char> frozen =
    vtkPointCloudUtilities::GetFlags(target->GetPointData()->GetArray("Frozen"), m, 0);
  const std::vector<unsigned char> inserted =
    vtkPointCloudUtilities::GetFlags(target->GetPointData()->GetArray("Inserted"), m, 0);
  const pcc::APSSPoints oriented(surface.Normals.data(), surface.Confidence.data());
  const double support = FarSupport * h;

  // Every fit reads the particles as they came (`surface`, Jacobi): the same result for any
  // thread count.
  vtkDataArray* targetNormals = target->GetPointData()->GetNormals();
  if (targetNormals && targetNormals->GetNumberOfComponents() != 3)
  {
    targetNormals = nullptr;
  }
  std::vector<double> moved(3 * static_cast<std::size_t>(m));
  std::vector<double> movedNormals(3 * static_cast<std::size_t>(m));
  std::vector<unsigned char> changed(static_cast<std::size_t>(m), 0);
  vtkPointCloudUtilities::For(0, m,
    [&](vtkIdType begin, vtkIdType end)
    {
      double x[3];
      for (vtkIdType i = begin; i < end; ++i)
      {
        target->GetPoint(i, x);
        if (frozen[i] || (insertedOnly && !inserted[i]) || scanned.Within(x, FarDistance * h))
        {
          continue;
        }
        double* y = &moved[3 * i];
        double* normal = &movedNormals[3 * i];
        std::copy_n(x, 3, y);
        bool projected = true;
        double residual = 0.0;
        for (int iteration = 0; projected && iteration < FarIterations; ++iteration)
        {
          const pcc::AlgebraicQuadricResult fit =
            pcc::AlgebraicQuadricFit(y, surface.Grid.Near(y, support), oriented, support);
          residual = fit.Residual;
          projected = fit.Project(y, y, normal);
        }
        const double move = std::sqrt(pcc::detail::Distance2(x, y));
        changed[i] = projected && move <= FarMove * h && move > FarSignificance * residual &&
          residual <= FarResidual * h && (reach <= 0.0 || scanned.Within(y, reach));
      }
    });
  const vtkIdType count = std::count(changed.begin(), changed.end(), 1);
  if (count == 0)
  {
    return 0;
  }
  const vtkSmartPointer<vtkPoints> points =
    vtkPointCloudUtilities::CopyAsDouble(target->GetPoints());
  vtkSmartPointer<vtkDataArray> normals;
  if (targetNormals)
  {
    normals.TakeReference(targetNormals->NewInstance());
    normals->DeepCopy(targetNormals);
  }
  for (vtkIdType i = 0; i < m; ++i)
  {
    if (!changed[i])
    {
      continue;
    }
    points->SetPoint(i, &moved[3 * i]);
    if (normals)
    {
      // The quadric's gradient follows the particles' normals; kept on the side of the point's.
      double old[3];
      normals->GetTuple(i, old);
      double* normal = &movedNormals[3 * i];
      if (normal[0] * old[0] + normal[1] * old[1] + normal[2] * old[2] < 0.0)
      {
        std::transform(normal, normal + 3, normal, [](double c) { return -c; });
      }
      normals->SetTuple(i, normal);
    }
  }
  target->SetPoints(points);
  if (normals)
  {
    target->GetPointData()->SetNormals(normals);
  }
  return count;
}

// Mean distance of the points of `set` (at least 2) to their nearest other point.
double MeanSpacing(vtkPolyData* set)
{
  const vtkSmartPointer<vtkStaticPointLocator> locator = vtkPointCloudUtilities::NewLocator(set);
  std::vector<double> distances(static_cast<std::size_t>(set->GetNumberOfPoints()));
  vtkSMPThreadLocalObject<vtkIdList> scratch;
  vtkPointCloudUtilities::For(0, set->GetNumberOfPoints(),
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkPointCloudUtilities::ComputeNearestOtherDistances(
        set, locator, scratch.Local(), begin, end, distances.data());
    });
  return pcc::Mean(distances);
}

} // namespace

//------------------------------------------------------------------------------
vtkIterativeConsolidation::vtkIterativeConsolidation()
{
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkIterativeConsolidation::~vtkIterativeConsolidation()
{
  this->SetFrozenArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkIterativeConsolidation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkIterativeConsolidation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* particleOutput = vtkPolyData::GetData(outputVector, 1);
  output->Initialize();
  particleOutput->Initialize();
  this->ComputedParticleFraction = 0.0;
  this->ComputedSupportRadius = 0.0;
  this->ComputedAverageSpacing = 0.0;
  this->ComputedTargetSpacing = 0.0;
  this->NumberOfIterationsRun = 0;
  this->NumberOfOutlierParticles = 0;
  this->NumberOfOutlierPoints = 0;
  this->NumberOfMergedPoints = 0;
  this->NumberOfProjectedParticles = 0;
  this->NumberOfOpenFrontParticles = 0;
  this->NumberOfRimParticles = 0;
  this->NonSurfaceFraction = 0.0;
  this->NumberOfSensors = 0;

  // --- Validate, and P^0: the input's points (double) and point data, Inserted, Iteration.
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  if (n < MinimumNumberOfPoints)
  {
    vtkErrorMacro("Consolidation needs at least " << MinimumNumberOfPoints << " input points (got "
                                                  << n << ").");
    return 1;
  }
  std::string reason;
  if (!vtkPointCloudUtilities::CheckCoordinates(input->GetPoints(), reason))
  {
    vtkErrorMacro("The input points are refused: " << reason);
    return 1;
  }
  if (vtkPointCloudUtilities::GetBoundingBoxDiagonal(input) == 0.0)
  {
    vtkErrorMacro("All input points coincide: there is no surface to consolidate.");
    return 1;
  }
  auto points = vtkSmartPointer<vtkPolyData>::New();
  {
    const vtkSmartPointer<vtkPoints> xyz = vtkPointCloudUtilities::CopyAsDouble(input->GetPoints());
    // A line has no surface: locally, rounding of the coordinates would decide the normals.
    if (pcc::PCANormal(
          static_cast<const double*>(xyz->GetVoidPointer(0)), static_cast<std::size_t>(n))
          .Status == pcc::PCANormalStatus::Collinear)
    {
      vtkErrorMacro("All input points lie on one line: there is no surface to consolidate.");
      return 1;
    }
    points->SetPoints(xyz);
    points->GetPointData()->PassData(input->GetPointData());
    points->GetPointData()->AddArray(Flags("Inserted", n, 0));
    vtkNew<vtkIntArray> iteration;
    iteration->SetName("Iteration");
    iteration->SetNumberOfValues(n);
    iteration->FillValue(-1);
    points->GetPointData()->AddArray(iteration);
    auto frozen = Flags("Frozen", n, 0);
    if (this->FrozenArrayName && *this->FrozenArrayName)
    {
      vtkDataArray* mask = input->GetPointData()->GetArray(this->FrozenArrayName);
      if (!mask)
      {
        vtkErrorMacro(
          "FrozenArrayName '" << this->FrozenArrayName << "' names no point array of the input.");
        return 1;
      }
      for (vtkIdType i = 0; i < n; ++i)
      {
        frozen->SetValue(i, mask->GetComponent(i, 0) != 0.0 ? 1 : 0);
      }
    }
    points->GetPointData()->AddArray(frozen);
    vtkPointCloudUtilities::GenerateVertexCells(points);
  }

  this->ComputedParticleFraction = this->ParticleFraction > 0.0
    ? this->ParticleFraction
    : std::min(0.2, std::max(0.05, 2000.0 / static_cast<double>(n)));

  // Per-pass figures for the field data.
  std::vector<int> passParticles, passAlive, passOutliers, passRemoved, passInserted, passMerged;
  std::vector<double> passSeconds;
  std::vector<std::array<double, NUMBER_OF_STAGES>> stageSeconds;

  StageRunner runner(this);
  const int passes = this->MaximumNumberOfIterations;
  // Progress: pass k covers [k, k + 1] / (passes + 1); the final up-sampling the last share.
  const double share = 1.0 / (passes + 1);
  vtkSmartPointer<vtkPolyData> particles;
  double h = this->SupportRadius;
  double lavg = 0.0;
  vtkIdType inliers = n;
  // The scanned points after the outlier removal (a copy of P after pass 0; `points` grows): the
  // reach is measured from them.
  ScannedPoints scanned;
  double reach = 0.0;
  // The first pass's classification (MeasureNonSurface), the particles that leave the loop
  // (SetAside), and `surfaceless` when too few others remain for a surface.
  NonSurface nonSurface;
  vtkSmartPointer<vtkPolyData> aside;
  bool surfaceless = false;
  const auto fail = [&](int pass, Stage stage, const std::string& message)
  {
    vtkErrorMacro("Pass " << pass << ", " << StageNames[stage] << ": " << message);
    output->Initialize();
    particleOutput->Initialize();
    return 1;
  };

  for (int pass = 0; pass < passes; ++pass)
  {
    const auto passStart = std::chrono::steady_clock::now();
    std::array<double, NUMBER_OF_STAGES> seconds{};
    auto clock = std::chrono::steady_clock::now();
    const auto lap = [&](Stage stage)
    {
      const auto now = std::chrono::steady_clock::now();
      seconds[stage] += std::chrono::duration<double>(now - clock).count();
      clock = now;
    };
    const double base = pass * share;
    std::string error;

    // Pass 0, with EnableOutlierRemoval: the isolated points leave P first (see IsolationFactor).
    vtkIdType isolated = 0;
    if (pass == 0 && this->EnableOutlierRemoval)
    {
      points = RemoveIsolated(points, isolated);
      lap(OUTLIER_STAGE);
    }

    // 1. Particles. Pass 0: drawn from P and relaxed by WLOP. Later passes: the particles so far
    // (no longer Alive) plus the points merged in the previous pass, Alive, as they are: they
    // come from the up-sampling of denoised particles, already on the surface and evenly spaced,
    // and a WLOP relaxation on P pulls the extrapolated front back towards the scanned side (its
    // attraction averages the input around a particle, which lies behind the front): on the demo
    // scan that held the hole fill at 79 % instead of 94 % (docs/ALGORITHM.md).
    if (pass == 0)
    {
      vtkNew<vtkWLOPFilter> wlop;
      wlop->SetInputData(points);
      wlop->SetParticleFraction(this->ComputedParticleFraction);
      wlop->SetRandomSeed(this->RandomSeed);
      wlop->SetRepulsionMu(this->RepulsionMu);
      wlop->SetSupportRadius(h);
      wlop->SetNumberOfIterations(this->WLOPIterations);
      wlop->SetSupportRadiusFactor(SupportRadiusFactor);
      if (!(error = runner.Run(wlop, base, base + 0.3 * share)).empty())
      {
        return fail(pass, WLOP_STAGE, error);
      }
      particles = Keep(wlop->GetOutput());
      h = wlop->GetComputedSupportRadius();
      lavg = wlop->GetComputedAverageSpacing() > 0.0 ? wlop->GetComputedAverageSpacing() : h / 2;
      this->ComputedSupportRadius = h;
      this->ComputedAverageSpacing = lavg;
    }
    else
    {
      particles = NextParticles(particles, points, pass - 1, h, this->WakeFactor * h);
    }
    lap(WLOP_STAGE);
    if (this->CheckAbort())
    {
      return 1;
    }

    // 2. Pass 0: outlier particles.
    int outliers = 0;
    if (pass == 0 && this->EnableOutlierRemoval)
    {
      vtkNew<vtkMeanShiftOutlierRemoval> removal;
      removal->SetInputData(particles);
      if (!(error = runner.Run(removal, base + 0.3 * share, base + 0.35 * share)).empty())
      {
        return fail(pass, OUTLIER_STAGE, error);
      }
      outliers = static_cast<int>(removal->GetNumberOfRemovedPoints());
      this->NumberOfOutlierParticles = outliers;
      particles = Keep(removal->GetOutput());
      lap(OUTLIER_STAGE);
    }

    // 3. Oriented normals on all particles.
    // The quadric fit: the particles at the open edge of a scanned patch have all their neighbours
    // on one side, where the PCA normal leans inwards; the repulsion's sphere fits then come out
    // too flat and carry the extrapolated front off the surface, farther each pass
    // (TestConsolidationOutliers).
    vtkNew<vtkOrientedNormalEstimation> normals;
    normals->SetFitOrderToQuadric();
    normals->SetInputData(particles);
    if (!(error = runner.Run(normals, base + 0.35 * share, base + 0.45 * share)).empty())
    {
      return fail(pass, NORMAL_STAGE, error);
    }
    particles = Keep(normals->GetOutput());
    lap(NORMAL_STAGE);
    if (pass == 0)
    {
      nonSurface = MeasureNonSurface(particles);
      this->NonSurfaceFraction = nonSurface.Curves + nonSurface.Scattered;
      if (this->NonSurfaceFraction > NonSurfaceWarning)
      {
        vtkWarningMacro("the input looks like no surface in places: "
          << std::lround(100.0 * nonSurface.Curves) << " % of the particles lie on curves or "
          << "strands thinner than h = " << h << ", " << std::lround(100.0 * nonSurface.Scattered)
          << " % in scattered volumes (vegetation, noise); the particles where half of their "
             "nearest are on no surface are left out of the consolidation, so that no sheet is "
             "made of them, and come out as they are (NoSurface 1). If they are thin parts of a "
             "surface, make h smaller (a larger ParticleFraction or a smaller SupportRadius)");
      }
    }

    // Pass 0: the simple selection removes from P what is far from the clean surface.
    int removed = 0;
    if (pass == 0 && this->EnableOutlierRemoval)
    {
      vtkNew<vtkInterpolatoryUpsampling> surface;
      surface->SetInputData(particles);
      surface->SetSupportRadius(h);
      surface->OutputUnionOn();
      if (!(error = runner.Run(surface, base + 0.45 * share, base + 0.5 * share)).empty())
      {
        return fail(pass, UPSAMPLING_STAGE, error);
      }
      lap(UPSAMPLING_STAGE);
      vtkNew<vtkConsolidationSelection> selection;
      selection->SetModeToRemoveFar();
      selection->SetInputData(0, points);
      selection->SetInputData(1, surface->GetOutput());
      selection->SetRadius(h);
      if (!(error = runner.Run(selection, base + 0.5 * share, base + 0.55 * share)).empty())
      {
        return fail(pass, SELECTION_STAGE, error);
      }
      removed = static_cast<int>(isolated + selection->GetNumberOfRemovedPoints());
      this->NumberOfOutlierPoints = removed;
      points = Keep(selection->GetOutput());
      lap(SELECTION_STAGE);
    }
    if (pass == 0)
    {
      inliers = points->GetNumberOfPoints();
      scanned = ScannedPoints(points, h);
      this->NumberOfSensors = static_cast<int>(scanned.Sensors.size());
      if (scanned.TooManySensors)
      {
        vtkWarningMacro("the scan's SensorPosition array holds more than "
          << MaximumSensors << " distinct positions (a moving sensor?): it is not used to keep "
          << "the fills off the surface the sensors saw");
      }
      scanned.Orient(particles);
      reach = this->ReachFactor * h;
      if (this->NonSurfaceFraction > NonSurfaceWarning)
      {
        const std::vector<unsigned char> apart = SetAside(nonSurface);
        const vtkSmartPointer<vtkPolyData> particleAll = particles;
        if (std::find(apart.begin(), apart.end(), 1) != apart.end())
        {
          std::vector<unsigned char> keep(apart.size());
          std::transform(
            apart.begin(), apart.end(), keep.begin(), [](unsigned char a) { return !a; });
          aside = Extract(particles, apart);
          particles = Extract(particles, keep);
          vtkPointCloudUtilities::GenerateVertexCells(particles);
        }
        if (aside &&
          (particles->GetNumberOfPoints() <= NonSurfaceNeighbors ||
            static_cast<double>(particles->GetNumberOfPoints()) <
              SurfaceMinimum * static_cast<double>(apart.size())))
        {
          surfaceless = true;
          aside = Keep(particleAll);
          break;
        }
      }
      nonSurface = NonSurface(); // the neighbour lists are not needed past here
    }
    if (this->CheckAbort())
    {
      return 1;
    }

    // 4. Repulsion of the Alive particles along the APSS.
    if (this->EnableRepulsion && this->RepulsionIterations > 0)
    {
      AddScanConfidence(particles, scanned, h);
      vtkNew<vtkAPSSRepulsion> repulsion;
      repulsion->SetInputData(particles);
      repulsion->SetRepulsionMu(this->RepulsionMu);
      repulsion->SetSupportRadius(h);
      repulsion->SetAverageSpacing(lavg);
      repulsion->SetNumberOfIterations(this->RepulsionIterations);
      // The quadric keeps both curvatures of a tube whose radius is near h (docs/ALGORITHM.md).
      repulsion->SetSurfaceFitToQuadric();
      // Two projections a step instead of the filter's three (a step moves by at most
      // Lavg / (2 pi), so it starts close to the APSS), for speed at the same quality. Measured
      // (200k points, seed 3; 3 -> 2): CPU of the trefoil test's run 27.8 -> 23.7 s (7 passes
      // instead of 6); trefoil residue 0.43 -> 0.46 %, completeness(1 %) 97.2 -> 97.4 %, hole
      // fill 86.7 -> 87.2 %; two-legs and Fig. 10 scans unchanged or better (Fig. 10 residue
      // 0.051 -> 0.007 %). One projection: 21.2 s, but trefoil completeness 96.8 % (target 97 %).
      repulsion->SetNumberOfProjections(2);
      // And the second only where the first moved the particle by more than 1e-3 h (most land
      // closer): the repulsion 22 % faster, the figures of eleven scans the same or better
      // (docs/ALGORITHM.md).
      repulsion->SetProjectionTolerance(1e-3);
      if (!(error = runner.Run(repulsion, base + 0.55 * share, base + 0.85 * share)).empty())
      {
        return fail(pass, REPULSION_STAGE, error);
      }
      auto moved = Keep(repulsion->GetOutput());
      moved->GetPointData()->RemoveArray("Confidence");
      // A particle carried past the reach, or off the data where the data do not surround it
      // (see SupportDistance), goes back rather than away: a free border keeps its particles,
      // and a hole's fronts stop once the band within the reach is full.
      const DataParticles data = MakeDataParticles(moved, scanned, h);
      HoldBack(moved, particles, Supported(moved, scanned, data, h, reach));
      particles = moved;
      lap(REPULSION_STAGE);
    }

    // 5. Up-sampling from the Alive particles.
    vtkNew<vtkInterpolatoryUpsampling> upsampling;
    upsampling->SetInputData(particles);
    upsampling->SetSupportRadius(h);
    upsampling->SetCentersModeToAliveOnly();
    upsampling->SetIteration(pass);
    // The particles too: those the repulsion carried into a hole are merged like new points.
    upsampling->OutputUnionOn();
    if (!(error = runner.Run(upsampling, base + 0.85 * share, base + 0.95 * share)).empty())
    {
      return fail(pass, UPSAMPLING_STAGE, error);
    }
    lap(UPSAMPLING_STAGE);

    // 6. Merge into P what lies in its gaps, within the reach of the scanned points and
    // supported by the data (see SupportDistance).
    vtkPolyData* upsampled = upsampling->GetOutput();
    const vtkSmartPointer<vtkPolyData> candidates = Extract(
      upsampled, Supported(upsampled, scanned, MakeDataParticles(particles, scanned, h), h, reach));
    vtkNew<vtkConsolidationSelection> merge;
    merge->SetModeToMergeNew();
    merge->SetInputData(0, points);
    merge->SetInputData(1, candidates);
    merge->SetIteration(pass);
    // The floor h / 3 alone: the paper's L_pnt / 2 of the dense P is always below it (P's
    // spacing is that of the particles, about h / 2, times the square root of the particle
    // fraction), so measuring L_pnt on all of P every pass would change nothing.
    merge->SetFactor(0.0);
    merge->SetMinimumMergeDistance(h / 3.0);
    if (!(error = runner.Run(merge, base + 0.95 * share, base + share)).empty())
    {
      return fail(pass, SELECTION_STAGE, error);
    }
    const vtkIdType merged = merge->GetNumberOfMergedPoints();
    this->NumberOfMergedPoints += merged;
    points = Keep(merge->GetOutput());
    lap(SELECTION_STAGE);

    vtkDataArray* alive = particles->GetPointData()->GetArray("Alive");
    int aliveCount = 0;
    for (vtkIdType i = 0; alive && i < alive->GetNumberOfTuples(); ++i)
    {
      aliveCount += alive->GetComponent(i, 0) != 0.0;
    }
    passParticles.push_back(static_cast<int>(particles->GetNumberOfPoints()));
    passAlive.push_back(aliveCount);
    passOutliers.push_back(outliers);
    passRemoved.push_back(removed);
    passInserted.push_back(static_cast<int>(upsampling->GetNumberOfInsertedPoints()));
    passMerged.push_back(static_cast<int>(merged));
    passSeconds.push_back(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - passStart).count());
    stageSeconds.push_back(seconds);
    this->NumberOfIterationsRun = pass + 1;
    if (this->CheckAbort())
    {
      return 1;
    }
    if (merged == 0 ||
      static_cast<double>(merged) < this->StopFraction * particles->GetNumberOfPoints())
    {
      break;
    }
    if (pass + 1 == passes && this->StopFraction > 0.0)
    {
      // On a closed, well sampled surface the fronts meet within a few passes; one still merging
      // after the last pass is, in our measurements, a front extrapolated off a feature thinner
      // than about 2h (the trefoil tube: error growing by ~1 % of the diagonal per pass).
      vtkWarningMacro("the holes' fronts still grew in pass "
        << passes << " (" << merged << " points merged): parts thinner than about 2 x h = " << 2 * h
        << " may have been extrapolated off the surface; make h smaller (a larger "
           "ParticleFraction or a smaller SupportRadius), use a smaller ReachFactor or fewer "
           "passes, freeze the thin parts (FrozenArrayName), or turn the repulsion off");
    }
  }

  // The far particles onto the wide quadric (see FarDistance); in Augmented mode the far merged
  // points too, onto the same quadrics (the input's points never move).
  if (!surfaceless && this->EnableRepulsion && this->RepulsionIterations > 0)
  {
    const FarSurface surface = MakeFarSurface(particles, scanned, h);
    if (this->OutputMode == AUGMENTED)
    {
      ProjectFarPoints(points, true, surface, scanned, h, reach);
    }
    this->NumberOfProjectedParticles =
      ProjectFarPoints(particles, false, surface, scanned, h, reach);
    if (this->OnlyClosingFills)
    {
      const std::vector<unsigned char> keep =
        ClosingFills(particles, scanned, MakeDataParticles(particles, scanned, h), h, reach);
      this->NumberOfOpenFrontParticles = std::count(keep.begin(), keep.end(), 0);
      if (this->NumberOfOpenFrontParticles > 0)
      {
        if (this->OutputMode == AUGMENTED)
        {
          // The inserted points go with their nearest particle.
          const vtkSmartPointer<vtkStaticPointLocator> locator =
            vtkPointCloudUtilities::NewLocator(particles);
          const std::vector<unsigned char> inserted = vtkPointCloudUtilities::GetFlags(
            points->GetPointData()->GetArray("Inserted"), points->GetNumberOfPoints(), 0);
          std::vector<unsigned char> keepPoints(inserted.size(), 1);
          for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
          {
            keepPoints[i] = !inserted[i] || keep[locator->FindClosestPoint(points->GetPoint(i))];
          }
          this->NumberOfMergedPoints -= std::count(keepPoints.begin(), keepPoints.end(), 0);
          points = Extract(points, keepPoints);
          vtkPointCloudUtilities::GenerateVertexCells(points);
        }
        particles = Extract(particles, keep);
        vtkPointCloudUtilities::GenerateVertexCells(particles);
      }
    }
    this->NumberOfRimParticles = HoldRimsAtTheData(particles, scanned, h);
    if (this->CheckAbort())
    {
      return 1;
    }
  }

  // --- Outputs.
  // Automatic: the spacing at which the particles' coverage holds as many points as the cleaned
  // input (each sqrt(3) refinement round divides the spacing by sqrt(3), so the output ends with
  // one to three times that many).
  // (Without a surface, nothing is refined: the spacing of the set-aside particles.)
  // The surface's particles stand for their share of the inliers: (all particles) / inliers.
  vtkPolyData* spaced = surfaceless ? aside.GetPointer() : particles.GetPointer();
  const vtkIdType allParticles =
    (surfaceless ? 0 : particles->GetNumberOfPoints()) + (aside ? aside->GetNumberOfPoints() : 0);
  this->ComputedTargetSpacing = this->TargetSpacing > 0.0 ? this->TargetSpacing
                                                          : MeanSpacing(spaced) *
      std::sqrt(static_cast<double>(allParticles) / static_cast<double>(inliers));
  // The set-aside particles join both outputs, flagged NoSurface (Consolidated mode; in Augmented
  // mode the input's points stay as they are).
  const auto withAside = [&](vtkPolyData* surface, vtkPolyData* asideSet, vtkPolyData* out)
  {
    if (!aside)
    {
      out->ShallowCopy(surface);
      return;
    }
    vtkNew<vtkAppendPolyData> append;
    if (!surfaceless)
    {
      append->AddInputData(Flagged(surface, 0));
    }
    append->AddInputData(asideSet);
    append->Update();
    out->ShallowCopy(append->GetOutput());
  };
  if (this->OutputMode == CONSOLIDATED)
  {
    // P and the scanned points are not needed here: released before the refinement, the peak.
    points = nullptr;
    scanned = ScannedPoints();
    vtkSmartPointer<vtkPolyData> refined = vtkSmartPointer<vtkPolyData>::New();
    if (!surfaceless)
    {
      vtkNew<vtkInterpolatoryUpsampling> refinement;
      refinement->SetInputData(particles);
      refinement->SetSupportRadius(h);
      refinement->SetTargetSpacing(this->ComputedTargetSpacing);
      refinement->OutputUnionOn();
      const std::string error = runner.Run(refinement, passes * share, 1.0);
      if (!error.empty())
      {
        return fail(this->NumberOfIterationsRun, UPSAMPLING_STAGE, error);
      }
      refined = refinement->GetOutput();
    }
    withAside(refined, aside ? AsideOutput(aside).GetPointer() : nullptr, output);
  }
  else
  {
    output->ShallowCopy(points);
  }
  withAside(particles, aside ? Flagged(aside, 1).GetPointer() : nullptr, particleOutput);

  const auto addInts = [&](const char* name, const std::vector<int>& values)
  {
    vtkNew<vtkIntArray> array;
    array->SetName(name);
    array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
    std::copy(values.begin(), values.end(), array->GetPointer(0));
    output->GetFieldData()->AddArray(array);
  };
  addInts("PassParticles", passParticles);
  addInts("PassAlive", passAlive);
  addInts("PassOutliersRemoved", passOutliers);
  addInts("PassPointsRemoved", passRemoved);
  addInts("PassInserted", passInserted);
  addInts("PassMerged", passMerged);
  vtkNew<vtkDoubleArray> secondsArray;
  secondsArray->SetName("PassSeconds");
  secondsArray->SetNumberOfValues(static_cast<vtkIdType>(passSeconds.size()));
  std::copy(passSeconds.begin(), passSeconds.end(), secondsArray->GetPointer(0));
  output->GetFieldData()->AddArray(secondsArray);
  vtkNew<vtkDoubleArray> stages;
  stages->SetName("StageSeconds");
  stages->SetNumberOfComponents(NUMBER_OF_STAGES);
  for (int s = 0; s < NUMBER_OF_STAGES; ++s)
  {
    stages->SetComponentName(s, StageNames[s]);
  }
  for (const auto& row : stageSeconds)
  {
    stages->InsertNextTypedTuple(row.data());
  }
  output->GetFieldData()->AddArray(stages);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkIterativeConsolidation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputMode: " << this->OutputMode << "\n";
  os << indent << "ParticleFraction: " << this->ParticleFraction << "\n";
  os << indent << "RepulsionMu: " << this->RepulsionMu << "\n";
  os << indent << "SupportRadius: " << this->SupportRadius << "\n";
  os << indent << "WLOPIterations: " << this->WLOPIterations << "\n";
  os << indent << "RepulsionIterations: " << this->RepulsionIterations << "\n";
  os << indent << "EnableOutlierRemoval: " << (this->EnableOutlierRemoval ? "On" : "Off") << "\n";
  os << indent << "EnableRepulsion: " << (this->EnableRepulsion ? "On" : "Off") << "\n";
  os << indent << "WakeFactor: " << this->WakeFactor << "\n";
  os << indent << "ReachFactor: " << this->ReachFactor << "\n";
  os << indent << "OnlyClosingFills: " << (this->OnlyClosingFills ? "On" : "Off") << "\n";
  os << indent << "TargetSpacing: " << this->TargetSpacing << "\n";
  os << indent << "MaximumNumberOfIterations: " << this->MaximumNumberOfIterations << "\n";
  os << indent << "StopFraction: " << this->StopFraction << "\n";
  os << indent << "FrozenArrayName: " << (this->FrozenArrayName ? this->FrozenArrayName : "(none)")
     << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "ComputedParticleFraction: " << this->ComputedParticleFraction << "\n";
  os << indent << "ComputedSupportRadius: " << this->ComputedSupportRadius << "\n";
  os << indent << "ComputedAverageSpacing: " << this->ComputedAverageSpacing << "\n";
  os << indent << "ComputedTargetSpacing: " << this->ComputedTargetSpacing << "\n";
  os << indent << "NumberOfIterationsRun: " << this->NumberOfIterationsRun << "\n";
  os << indent << "NumberOfOutlierParticles: " << this->NumberOfOutlierParticles << "\n";
  os << indent << "NumberOfOutlierPoints: " << this->NumberOfOutlierPoints << "\n";
  os << indent << "NumberOfMergedPoints: " << this->NumberOfMergedPoints << "\n";
  os << indent << "NumberOfProjectedParticles: " << this->NumberOfProjectedParticles << "\n";
  os << indent << "NumberOfOpenFrontParticles: " << this->NumberOfOpenFrontParticles << "\n";
  os << indent << "NumberOfRimParticles: " << this->NumberOfRimParticles << "\n";
  os << indent << "NonSurfaceFraction: " << this->NonSurfaceFraction << "\n";
  os << indent << "NumberOfSensors: " << this->NumberOfSensors << "\n";
}
