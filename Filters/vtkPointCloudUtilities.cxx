#include "vtkPointCloudUtilities.h"

#include "vtkBoundingBox.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStaticPointLocator.h"

#include "Kernels/BucketedPoints.h"
#include "Kernels/Statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numeric>
#include <sstream>
#include <utility>

vtkStandardNewMacro(vtkPointCloudUtilities);

namespace
{
// vtkPointCloudUtilities::NewLocator's locator: the first BuildLocator() builds, later ones
// return at once.
class BuildOnceLocator : public vtkStaticPointLocator
{
public:
  static BuildOnceLocator* New();
  vtkTypeMacro(BuildOnceLocator, vtkStaticPointLocator);

  void BuildLocator() override
  {
    if (!this->Built)
    {
      this->Superclass::BuildLocator();
      this->Built = true;
    }
  }

private:
  bool Built = false;
};
vtkStandardNewMacro(BuildOnceLocator);
} // namespace

vtkSmartPointer<vtkStaticPointLocator> vtkPointCloudUtilities::NewLocator(vtkDataSet* set)
{
  vtkNew<BuildOnceLocator> locator;
  locator->SetDataSet(set);
  locator->BuildLocator();
  return vtkSmartPointer<vtkStaticPointLocator>(locator.GetPointer());
}

void vtkPointCloudUtilities::GenerateVertexCells(vtkPolyData* pd)
{
  const vtkIdType n = pd->GetNumberOfPoints();
  // Built from offset/connectivity arrays directly: InsertNextCell per point costs ~10x more.
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(n + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(n);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  std::iota(off, off + n + 1, vtkIdType(0));
  std::iota(conn, conn + n, vtkIdType(0));
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  pd->SetVerts(verts);
  pd->SetLines(nullptr);
  pd->SetPolys(nullptr);
  pd->SetStrips(nullptr);
}

double vtkPointCloudUtilities::GetBoundingBoxDiagonal(vtkDataSet* ds)
{
  if (!ds || ds->GetNumberOfPoints() == 0)
  {
    return 0.0;
  }
  double b[6];
  ds->GetBounds(b);
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

bool vtkPointCloudUtilities::CheckCellIds(vtkPolyData* pd, std::string& reason)
{
  const vtkIdType numberOfPoints = pd->GetNumberOfPoints();
  const std::pair<vtkCellArray*, const char*> kinds[] = { { pd->GetPolys(), "polygon" },
    { pd->GetStrips(), "triangle strip" } };
  for (const auto& kind : kinds)
  {
    if (!kind.first)
    {
      continue;
    }
    auto iter = vtk::TakeSmartPointer(kind.first->NewIterator());
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
    {
      vtkIdType npts;
      const vtkIdType* pts;
      iter->GetCurrentCell(npts, pts);
      std::ostringstream message;
      if (npts < 3)
      {
        message << kind.second << " " << iter->GetCurrentCellId() << " has " << npts
                << " point ids (at least 3 needed).";
        reason = message.str();
        return false;
      }
      for (vtkIdType k = 0; k < npts; ++k)
      {
        if (pts[k] < 0 || pts[k] >= numberOfPoints)
        {
          message << kind.second << " " << iter->GetCurrentCellId() << " uses point id " << pts[k]
                  << ", outside [0, " << numberOfPoints << ").";
          reason = message.str();
          return false;
        }
      }
    }
  }
  return true;
}

bool vtkPointCloudUtilities::CheckCoordinates(vtkPoints* points, std::string& reason)
{
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  if (n > MaximumNumberOfPoints)
  {
    reason = std::to_string(n) + " points, more than " + std::to_string(MaximumNumberOfPoints) +
      " (the bucket grids index them in 32 bits).";
    return false;
  }
  double x[3];
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->GetPoint(i, x);
    for (int c = 0; c < 3; ++c)
    {
      if (!std::isfinite(x[c]))
      {
        reason = "point " + std::to_string(i) + " has a NaN or infinite coordinate.";
        return false;
      }
      if (std::abs(x[c]) > MaximumCoordinate)
      {
        std::ostringstream message;
        message << "point " << i << " has a coordinate of magnitude " << std::abs(x[c])
                << ", more than " << MaximumCoordinate << ".";
        reason = message.str();
        return false;
      }
    }
  }
  return true;
}

int vtkPointCloudUtilities::ConfigureThreads(int numberOfThreads)
{
  // An explicit VTK_SMP_BACKEND_IN_USE wins, so a user can still force Sequential or TBB.
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  vtkSMPTools::Initialize(numberOfThreads > 0 ? numberOfThreads : 0);
  return vtkSMPTools::GetEstimatedNumberOfThreads();
}

void vtkPointCloudUtilities::ComputeNearestOtherDistances(vtkPointSet* points,
  vtkStaticPointLocator* locator, vtkIdList* scratch, vtkIdType begin, vtkIdType end,
  double* distances)
{
  double x[3];
  double y[3];
  for (vtkIdType i = begin; i < end; ++i)
  {
    points->GetPoint(i, x);
    locator->FindClosestNPoints(2, x, scratch);
    // With coincident points neither of the two found may be i itself; both are then at
    // distance 0, which is the right answer.
    double best2 = VTK_DOUBLE_MAX;
    for (vtkIdType k = 0; k < scratch->GetNumberOfIds(); ++k)
    {
      if (scratch->GetId(k) != i)
      {
        points->GetPoint(scratch->GetId(k), y);
        best2 = std::min(best2, vtkMath::Distance2BetweenPoints(x, y));
      }
    }
    distances[i] = std::sqrt(best2);
  }
}

std::vector<double> vtkPointCloudUtilities::GetCoordinates(vtkPoints* points)
{
  const vtkIdType n = points->GetNumberOfPoints();
  std::vector<double> xyz(3 * static_cast<std::size_t>(n));
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        points->GetPoint(i, &xyz[3 * i]);
      }
    });
  return xyz;
}

vtkSmartPointer<vtkPolyData> vtkPointCloudUtilities::WrapCoordinates(std::vector<double>& xyz)
{
  vtkNew<vtkDoubleArray> array;
  array->SetNumberOfComponents(3);
  array->SetArray(xyz.data(), static_cast<vtkIdType>(xyz.size()), 1);
  vtkNew<vtkPoints> points;
  points->SetData(array);
  auto set = vtkSmartPointer<vtkPolyData>::New();
  set->SetPoints(points);
  return set;
}

std::vector<unsigned char> vtkPointCloudUtilities::GetFlags(
  vtkDataArray* array, vtkIdType n, unsigned char missing)
{
  std::vector<unsigned char> flags(static_cast<std::size_t>(n), missing);
  if (array)
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      flags[i] = array->GetComponent(i, 0) != 0.0 ? 1 : 0;
    }
  }
  return flags;
}

namespace
{
double Distance2(const double* a, const double* b)
{
  const double dx = a[0] - b[0];
  const double dy = a[1] - b[1];
  const double dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}
} // namespace

void vtkPointCloudUtilities::FindNearestPoints(vtkStaticPointLocator* locator,
  const std::vector<double>& xyz, const double* x, int count, double radius, vtkIdList* ids,
  std::vector<std::pair<double, vtkIdType>>& nearest)
{
  bool found = false;
  for (int attempt = 0; attempt < 5 && radius > 0.0 && !found; ++attempt, radius *= 2.0)
  {
    locator->FindPointsWithinRadius(radius, x, ids);
    found = ids->GetNumberOfIds() >= count;
  }
  if (!found)
  {
    locator->FindClosestNPoints(count, x, ids);
  }
  const vtkIdType size = ids->GetNumberOfIds();
  nearest.resize(static_cast<std::size_t>(size));
  for (vtkIdType m = 0; m < size; ++m)
  {
    const vtkIdType q = ids->GetId(m);
    nearest[m] = { Distance2(x, &xyz[3 * q]), q };
  }
  const auto last = nearest.begin() + std::min<vtkIdType>(count, size);
  std::partial_sort(nearest.begin(), last, nearest.end());
  nearest.erase(last, nearest.end());
}

double vtkPointCloudUtilities::SampleSearchRadius(vtkStaticPointLocator* locator,
  const std::vector<double>& xyz, const std::vector<vtkIdType>& points, int count, vtkIdList* ids)
{
  if (points.empty())
  {
    return 0.0;
  }
  const std::size_t step = std::max<std::size_t>(1, points.size() / 64);
  std::vector<double> radii;
  for (std::size_t i = 0; i < points.size(); i += step)
  {
    const double* x = &xyz[3 * points[i]];
    locator->FindClosestNPoints(count, x, ids);
    double r2 = 0.0;
    for (vtkIdType m = 0; m < ids->GetNumberOfIds(); ++m)
    {
      r2 = std::max(r2, Distance2(x, &xyz[3 * ids->GetId(m)]));
    }
    radii.push_back(std::sqrt(r2));
  }
  return 1.25 * pcc::Median(radii);
}

double vtkPointCloudUtilities::ComputeAverageSpacing(std::vector<double>& xyz, int k)
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  vtkSmartPointer<vtkPolyData> set = WrapCoordinates(xyz);
  const vtkSmartPointer<vtkStaticPointLocator> locator = NewLocator(set);
  std::vector<vtkIdType> all(static_cast<std::size_t>(n));
  std::iota(all.begin(), all.end(), vtkIdType(0));
  vtkNew<vtkIdList> sampleIds;
  const double radius = SampleSearchRadius(locator, xyz, all, k + 1, sampleIds);
  std::vector<double> spacing(static_cast<std::size_t>(n));
  vtkSMPThreadLocalObject<vtkIdList> localIds;
  vtkSMPThreadLocal<std::vector<std::pair<double, vtkIdType>>> localNearest;
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdList* ids = localIds.Local();
      auto& nearest = localNearest.Local();
      for (vtkIdType i = begin; i < end; ++i)
      {
        FindNearestPoints(locator, xyz, &xyz[3 * i], k + 1, radius, ids, nearest);
        // The point itself is among them unless k + 1 duplicates are.
        double sum = 0.0;
        int used = 0;
        for (std::size_t m = 0; m < nearest.size() && used < k; ++m)
        {
          if (nearest[m].second != i)
          {
            sum += std::sqrt(nearest[m].first);
            ++used;
          }
        }
        spacing[i] = used > 0 ? sum / used : 0.0;
      }
    });
  return pcc::Mean(spacing);
}

double vtkPointCloudUtilities::KNearestStartingRadius(
  const std::vector<double>& xyz, int k, double diagonal)
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  const vtkIdType samples = std::min<vtkIdType>(n, 1000);
  const pcc::BucketedPoints coarse =
    BucketPoints(xyz, diagonal / std::cbrt(static_cast<double>(std::max<vtkIdType>(n, 1))));
  std::vector<double> distances(static_cast<std::size_t>(samples));
  vtkSMPThreadLocal<std::vector<std::pair<double, std::int64_t>>> localNearest;
  vtkSMPTools::For(0, samples,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<std::pair<double, std::int64_t>>& nearest = localNearest.Local();
      for (vtkIdType s = begin; s < end; ++s)
      {
        coarse.Nearest(&xyz[3 * (s * n / samples)], static_cast<std::size_t>(k + 1), 0.0, nearest);
        distances[s] = nearest.empty() ? 0.0 : std::sqrt(nearest.back().first);
      }
    });
  const double median = distances.empty() ? 0.0 : pcc::Median(distances);
  return median > 0.0 ? 1.25 * median : 1e-3 * diagonal;
}

std::vector<int> vtkPointCloudUtilities::CountNeighbors(
  const std::vector<double>& xyz, double radius, int cap)
{
  std::vector<int> counts(xyz.size() / 3, 1);
  if (!(radius > 0.0))
  {
    return counts;
  }
  const pcc::BucketedPoints grid = BucketPoints(xyz, 0.5 * radius);
  const double r2 = radius * radius;
  vtkSMPTools::For(0, static_cast<vtkIdType>(counts.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType s = begin; s < end; ++s)
      {
        const double* p = &grid.Coordinates[3 * s];
        int near = 0;
        grid.Near(p, radius).Runs(
          [&](std::int64_t first, std::int64_t last, const double* q)
          {
            for (std::int64_t t = first; t < last && near < cap; ++t, q += 3)
            {
              const double dx = p[0] - q[0];
              const double dy = p[1] - q[1];
              const double dz = p[2] - q[2];
              near += dx * dx + dy * dy + dz * dz < r2;
            }
          });
        counts[grid.Ids[s]] = near;
      }
    });
  return counts;
}

pcc::BucketedPoints vtkPointCloudUtilities::BucketPoints(
  const std::vector<double>& xyz, double size)
{
  pcc::BucketedPoints grid;
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  if (n == 0)
  {
    return grid;
  }
  double bounds[6] = { xyz[0], xyz[0], xyz[1], xyz[1], xyz[2], xyz[2] };
  for (vtkIdType i = 1; i < n; ++i)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      bounds[2 * axis] = std::min(bounds[2 * axis], xyz[3 * i + axis]);
      bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], xyz[3 * i + axis]);
    }
  }
  double divisions[3];
  double total = 1.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double extent = bounds[2 * axis + 1] - bounds[2 * axis];
    divisions[axis] = size > 0.0 && extent > 0.0 ? std::max(1.0, std::ceil(extent / size)) : 1.0;
    total *= divisions[axis];
  }
  // At most 2^32 - 1 entries of 32-bit offsets.
  const double cap = std::min(4.0 * std::max<double>(static_cast<double>(n), 1000.0), 4294967294.0);
  const double shrink = total > cap ? std::cbrt(cap / total) : 1.0;
  // vtkStaticPointLocator's grid with fixed divisions (the rule the kernels' walks assume, and
  // the one the filters used when this copied a locator's buckets out, 8 % of a consolidation's
  // time in 320 rebuilds of the repulsion's grid): the bounds inflated to a nonzero volume
  // (vtkBoundingBox::Inflate), buckets of bounds / divisions, bucket = int((x - low) / spacing)
  // clamped per axis.
  vtkBoundingBox box(bounds);
  box.Inflate();
  box.GetBounds(bounds);
  for (int axis = 0; axis < 3; ++axis)
  {
    grid.Divisions[axis] = static_cast<int>(std::max(1.0, std::floor(divisions[axis] * shrink)));
    const double spacing = (bounds[2 * axis + 1] - bounds[2 * axis]) / grid.Divisions[axis];
    grid.Origin[axis] = bounds[2 * axis];
    grid.InverseSpacing[axis] = 1.0 / spacing;
  }
  const std::int64_t row = grid.Divisions[0];
  const std::int64_t slab = row * grid.Divisions[1];
  std::vector<std::uint32_t> bucket(static_cast<std::size_t>(n));
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        std::int64_t index[3];
        for (int axis = 0; axis < 3; ++axis)
        {
          const int cell =
            static_cast<int>((xyz[3 * i + axis] - grid.Origin[axis]) * grid.InverseSpacing[axis]);
          index[axis] = std::min(std::max(cell, 0), grid.Divisions[axis] - 1);
        }
        bucket[i] = static_cast<std::uint32_t>(index[0] + index[1] * row + index[2] * slab);
      }
    });
  // A counting sort: the points of a bucket in increasing id, so the sorted index of a point is a
  // function of the data only, for any thread count, and a walk visits the points within a ball
  // in increasing sorted index.
  grid.Offsets.assign(static_cast<std::size_t>(slab * grid.Divisions[2]) + 1, 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    ++grid.Offsets[bucket[i] + 1];
  }
  std::partial_sum(grid.Offsets.begin(), grid.Offsets.end(), grid.Offsets.begin());
  grid.Ids.resize(static_cast<std::size_t>(n));
  grid.Coordinates.resize(3 * static_cast<std::size_t>(n));
  // Each point goes to the first free place of its bucket, Offsets[b] counting up to the start of
  // bucket b + 1; then the offsets move up by one bucket.
  for (vtkIdType i = 0; i < n; ++i)
  {
    const std::uint32_t s = grid.Offsets[bucket[i]]++;
    grid.Ids[s] = i;
    std::copy_n(&xyz[3 * i], 3, &grid.Coordinates[3 * s]);
  }
  std::copy_backward(grid.Offsets.begin(), grid.Offsets.end() - 1, grid.Offsets.end());
  grid.Offsets[0] = 0;
  return grid;
}

bool vtkPointCloudUtilities::IsDesignatedThread()
{
  return !vtkSMPTools::IsParallelScope() || vtkSMPTools::GetSingleThread();
}

void vtkPointCloudUtilities::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
