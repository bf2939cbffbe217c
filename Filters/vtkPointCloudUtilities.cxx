#include "vtkPointCloudUtilities.h"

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

pcc::BucketedPoints vtkPointCloudUtilities::BucketPoints(std::vector<double>& xyz, double size)
{
  pcc::BucketedPoints grid;
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  if (n == 0)
  {
    // The locator reports an error on an empty set; the default grid is one empty bucket.
    return grid;
  }
  vtkSmartPointer<vtkPolyData> set = WrapCoordinates(xyz);
  double bounds[6];
  set->GetBounds(bounds);
  double divisions[3];
  double total = 1.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double extent = bounds[2 * axis + 1] - bounds[2 * axis];
    divisions[axis] = size > 0.0 && extent > 0.0 ? std::max(1.0, std::ceil(extent / size)) : 1.0;
    total *= divisions[axis];
  }
  const double cap = 4.0 * std::max<double>(static_cast<double>(n), 1000.0);
  const double shrink = total > cap ? std::cbrt(cap / total) : 1.0;
  int requested[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    requested[axis] = static_cast<int>(std::max(1.0, std::floor(divisions[axis] * shrink)));
  }
  // Its threaded build: points binned in parallel, then one sort of (bucket, id) pairs.
  vtkNew<BuildOnceLocator> locator;
  locator->SetDataSet(set);
  locator->AutomaticOff();
  locator->SetDivisions(requested);
  locator->BuildLocator();

  // The locator's own rule (bucket = int((x - bounds low) / spacing), clamped), read back rather
  // than recomputed: it inflates the bounds on a flat axis.
  locator->GetDivisions(grid.Divisions);
  const double* origin = locator->GetBounds();
  const double* spacing = locator->GetSpacing();
  for (int axis = 0; axis < 3; ++axis)
  {
    grid.Origin[axis] = origin[2 * axis];
    grid.InverseSpacing[axis] = spacing[axis] > 0.0 ? 1.0 / spacing[axis] : 0.0;
  }
  // VTK 9.2 has no bulk accessor for the buckets' offsets or ids, only these two per-bucket
  // calls (each without the up-to-date check: the locator builds once, see NewLocator): both
  // loops are threaded, and the empty buckets (most of them: a surface in a 3D grid) cost one
  // count each.
  const vtkIdType buckets =
    static_cast<vtkIdType>(grid.Divisions[0]) * grid.Divisions[1] * grid.Divisions[2];
  grid.Offsets.assign(static_cast<std::size_t>(buckets) + 1, 0);
  vtkSMPTools::For(0, buckets,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType b = begin; b < end; ++b)
      {
        grid.Offsets[b + 1] = locator->GetNumberOfPointsInBucket(b);
      }
    });
  std::partial_sum(grid.Offsets.begin(), grid.Offsets.end(), grid.Offsets.begin());
  grid.Ids.resize(static_cast<std::size_t>(n));
  grid.Coordinates.resize(3 * static_cast<std::size_t>(n));
  vtkSMPThreadLocalObject<vtkIdList> localIds;
  vtkSMPTools::For(0, buckets,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdList* ids = localIds.Local();
      for (vtkIdType b = begin; b < end; ++b)
      {
        const std::int64_t first = grid.Offsets[b];
        const std::int64_t count = grid.Offsets[b + 1] - first;
        if (count == 0)
        {
          continue;
        }
        locator->GetBucketIds(b, ids);
        vtkIdType* bucket = ids->GetPointer(0);
        std::sort(bucket, bucket + count);
        for (std::int64_t m = 0; m < count; ++m)
        {
          grid.Ids[first + m] = bucket[m];
          std::copy_n(&xyz[3 * bucket[m]], 3, &grid.Coordinates[3 * (first + m)]);
        }
      }
    });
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
