#include "BucketPoints.h"

#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pcc
{

BucketedPoints BucketPoints(std::vector<double>& xyz, double size)
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  vtkSmartPointer<vtkPolyData> set = vtkPointCloudUtilities::WrapCoordinates(xyz);
  double bounds[6];
  set->GetBounds(bounds);
  double divisions[3];
  double total = 1.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    divisions[axis] = std::max(1.0, std::ceil((bounds[2 * axis + 1] - bounds[2 * axis]) / size));
    total *= divisions[axis];
  }
  const double cap = 4.0 * std::max<double>(n, 1000.0);
  const double shrink = total > cap ? std::cbrt(cap / total) : 1.0;
  int requested[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    requested[axis] = static_cast<int>(std::max(1.0, std::floor(divisions[axis] * shrink)));
  }
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(set);
  locator->AutomaticOff();
  locator->SetDivisions(requested);
  locator->BuildLocator();

  BucketedPoints grid;
  locator->GetDivisions(grid.Divisions);
  const double* origin = locator->GetBounds();
  const double* spacing = locator->GetSpacing();
  for (int axis = 0; axis < 3; ++axis)
  {
    grid.Origin[axis] = origin[2 * axis];
    grid.InverseSpacing[axis] = spacing[axis] > 0.0 ? 1.0 / spacing[axis] : 0.0;
  }
  const vtkIdType buckets =
    static_cast<vtkIdType>(grid.Divisions[0]) * grid.Divisions[1] * grid.Divisions[2];
  grid.Offsets.assign(static_cast<std::size_t>(buckets) + 1, 0);
  for (vtkIdType b = 0; b < buckets; ++b)
  {
    grid.Offsets[b + 1] = grid.Offsets[b] + locator->GetNumberOfPointsInBucket(b);
  }
  grid.Ids.resize(static_cast<std::size_t>(n));
  grid.Coordinates.resize(3 * static_cast<std::size_t>(n));
  vtkSMPThreadLocalObject<vtkIdList> localIds;
  vtkSMPTools::For(0, buckets,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdList* ids = localIds.Local();
      for (vtkIdType b = begin; b < end; ++b)
      {
        locator->GetBucketIds(b, ids);
        vtkIdType* first = ids->GetPointer(0);
        std::sort(first, first + ids->GetNumberOfIds());
        for (vtkIdType m = 0; m < ids->GetNumberOfIds(); ++m)
        {
          const std::int64_t s = grid.Offsets[b] + m;
          grid.Ids[s] = first[m];
          std::copy_n(&xyz[3 * first[m]], 3, &grid.Coordinates[3 * s]);
        }
      }
    });
  return grid;
}

} // namespace pcc
