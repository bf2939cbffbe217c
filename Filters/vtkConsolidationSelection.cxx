#include "vtkConsolidationSelection.h"

#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkUnsignedCharArray.h"

#include "Kernels/BucketedPoints.h"
#include "Kernels/Statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkConsolidationSelection);

namespace
{

// The points sorted by buckets for the nearest-point walks (Kernels/BucketedPoints.h), as fine
// as the grid allows (4 buckets per point over the bounding box: a surface fills few of them).
// Why not vtkStaticPointLocator's FindClosestNPoints / FindClosestPoint: on the 200k-point scans
// they were a quarter of a whole consolidation (every pass measures L_pnt on P); the walks give
// the same distances.
pcc::BucketedPoints Bucket(vtkPointSet* points)
{
  std::vector<double> xyz = vtkPointCloudUtilities::GetCoordinates(points->GetPoints());
  return vtkPointCloudUtilities::BucketPoints(
    xyz, 1e-6 * vtkPointCloudUtilities::GetBoundingBoxDiagonal(points));
}

// The first radius of the nearest-point walks: a quarter of the smallest bucket edge (a point's
// nearest neighbour on a surface is usually much closer than a bucket; the walk doubles it when
// needed).
double StartRadius(const pcc::BucketedPoints& grid)
{
  const double inverse =
    std::max({ grid.InverseSpacing[0], grid.InverseSpacing[1], grid.InverseSpacing[2] });
  return inverse > 0.0 ? 0.25 / inverse : 0.0;
}

// Distance of every point of `grid` (by input id) to the closest OTHER point of the same set;
// needs at least 2 points.
std::vector<double> NearestOtherDistances(const pcc::BucketedPoints& grid)
{
  const vtkIdType n = static_cast<vtkIdType>(grid.Ids.size());
  std::vector<double> distances(static_cast<std::size_t>(n));
  vtkSMPThreadLocal<std::vector<std::pair<double, std::int64_t>>> localNearest;
  const double radius = StartRadius(grid);
  vtkPointCloudUtilities::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      auto& nearest = localNearest.Local();
      for (vtkIdType s = begin; s < end; ++s)
      {
        const std::int64_t i = grid.Ids[s];
        grid.Nearest(&grid.Coordinates[3 * s], 2, radius, nearest);
        // With coincident points the other one is at distance 0 whichever it is.
        distances[i] = std::sqrt(nearest[0].second != i ? nearest[0].first : nearest[1].first);
      }
    });
  return distances;
}

// Squared distance of every point of `queries` to the closest point of `targets` (at least one
// point).
std::vector<double> NearestDistances2(vtkPointSet* queries, const pcc::BucketedPoints& targets)
{
  const vtkIdType n = queries->GetNumberOfPoints();
  std::vector<double> distances2(n);
  vtkSMPThreadLocal<std::vector<std::pair<double, std::int64_t>>> localNearest;
  const double radius = StartRadius(targets);
  vtkPointCloudUtilities::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      auto& nearest = localNearest.Local();
      double x[3];
      for (vtkIdType i = begin; i < end; ++i)
      {
        queries->GetPoint(i, x);
        targets.Nearest(x, 1, radius, nearest);
        distances2[i] = nearest[0].first;
      }
    });
  return distances2;
}

// The output's precision: double when either input has double coordinates.
int OutputPointType(vtkPointSet* p, vtkPointSet* q)
{
  const bool isDouble = (p->GetPoints() && p->GetPoints()->GetDataType() == VTK_DOUBLE) ||
    (q->GetPoints() && q->GetPoints()->GetDataType() == VTK_DOUBLE);
  return isDouble ? VTK_DOUBLE : VTK_FLOAT;
}

} // namespace

vtkConsolidationSelection::vtkConsolidationSelection()
{
  this->SetNumberOfInputPorts(2);
}

int vtkConsolidationSelection::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkConsolidationSelection::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->ComputedRadius = 0.0;
  this->ComputedSpacing = 0.0;
  this->NumberOfRemovedPoints = 0;
  this->NumberOfMergedPoints = 0;
  vtkPointSet* p = vtkPointSet::GetData(inputVector[0]);
  vtkPointSet* q = vtkPointSet::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!p || p->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("Input 0 (the points P) has no points.");
    return 1;
  }
  if (!q)
  {
    vtkErrorMacro("No samples: connect a point set to input port 1.");
    return 1;
  }
  std::string reason;
  if (!vtkPointCloudUtilities::CheckCoordinates(p->GetPoints(), reason))
  {
    vtkErrorMacro("The points P are refused: " << reason);
    return 1;
  }
  if (!vtkPointCloudUtilities::CheckCoordinates(q->GetPoints(), reason))
  {
    vtkErrorMacro("The samples Q are refused: " << reason);
    return 1;
  }
  const int result =
    this->Mode == REMOVE_FAR ? this->RemoveFar(p, q, output) : this->MergeNew(p, q, output);
  if (result && output->GetPoints())
  {
    vtkPointCloudUtilities::GenerateVertexCells(output);
  }
  return 1;
}

int vtkConsolidationSelection::RemoveFar(vtkPointSet* p, vtkPointSet* q, vtkPolyData* output)
{
  const vtkIdType nq = q->GetNumberOfPoints();
  const pcc::BucketedPoints qGrid = nq > 0 ? Bucket(q) : pcc::BucketedPoints();
  double radius = this->Radius;
  if (radius == 0.0)
  {
    if (nq < 2)
    {
      vtkErrorMacro("The automatic radius needs at least 2 samples on input port 1 (there are "
        << nq << "); set Radius.");
      return 0;
    }
    radius = 2.0 * pcc::Mean(NearestOtherDistances(qGrid));
  }
  this->ComputedRadius = radius;
  this->UpdateProgress(0.3);
  if (this->CheckAbort())
  {
    return 0;
  }

  const vtkIdType np = p->GetNumberOfPoints();
  vtkNew<vtkIdList> kept;
  if (nq > 0)
  {
    const std::vector<double> distances2 = NearestDistances2(p, qGrid);
    const double radius2 = radius * radius;
    kept->Allocate(np);
    for (vtkIdType i = 0; i < np; ++i)
    {
      if (distances2[i] <= radius2)
      {
        kept->InsertNextId(i);
      }
    }
  }
  this->UpdateProgress(0.8);
  if (this->CheckAbort())
  {
    return 0;
  }

  const vtkIdType nKept = kept->GetNumberOfIds();
  vtkNew<vtkPoints> points;
  points->SetDataType(OutputPointType(p, q));
  points->SetNumberOfPoints(nKept);
  vtkPointCloudUtilities::For(0, nKept,
    [&](vtkIdType begin, vtkIdType end)
    {
      double x[3];
      for (vtkIdType i = begin; i < end; ++i)
      {
        p->GetPoint(kept->GetId(i), x);
        points->SetPoint(i, x);
      }
    });
  output->SetPoints(points);
  output->GetPointData()->CopyAllocate(p->GetPointData(), nKept);
  output->GetPointData()->CopyData(p->GetPointData(), kept);
  this->NumberOfRemovedPoints = np - nKept;
  this->UpdateProgress(1.0);
  return 1;
}

int vtkConsolidationSelection::MergeNew(vtkPointSet* p, vtkPointSet* q, vtkPolyData* output)
{
  const vtkIdType np = p->GetNumberOfPoints();
  if (np < 2)
  {
    vtkErrorMacro("MergeNew measures the spacing L_pnt of the points P: it needs at least 2 of "
                  "them (there is 1).");
    return 0;
  }
  vtkPointData* pPD = p->GetPointData();
  vtkDataArray* pInserted = pPD->GetArray("Inserted");
  vtkDataArray* pIteration = pPD->GetArray("Iteration");
  if ((pInserted && pInserted->GetNumberOfComponents() != 1) ||
    (pIteration && pIteration->GetNumberOfComponents() != 1))
  {
    vtkErrorMacro("The \"Inserted\" and \"Iteration\" arrays of the points P must have one "
                  "component.");
    return 0;
  }

  const pcc::BucketedPoints pGrid = Bucket(p);
  // Factor 0: MinimumMergeDistance alone, so L_pnt is not measured (a walk over all of P).
  const double spacing = this->Factor > 0.0 ? pcc::Mean(NearestOtherDistances(pGrid)) : 0.0;
  this->ComputedSpacing = spacing;
  this->UpdateProgress(0.4);
  if (this->CheckAbort())
  {
    return 0;
  }

  const vtkIdType nq = q->GetNumberOfPoints();
  vtkNew<vtkIdList> merged;
  if (nq > 0)
  {
    const std::vector<double> distances2 = NearestDistances2(q, pGrid);
    const double threshold = std::max(this->Factor * spacing, this->MinimumMergeDistance);
    const double threshold2 = threshold * threshold;
    for (vtkIdType i = 0; i < nq; ++i)
    {
      if (distances2[i] > threshold2)
      {
        merged->InsertNextId(i);
      }
    }
  }
  this->UpdateProgress(0.8);
  if (this->CheckAbort())
  {
    return 0;
  }

  const vtkIdType nMerged = merged->GetNumberOfIds();
  const vtkIdType nOut = np + nMerged;
  vtkNew<vtkPoints> points;
  points->SetDataType(OutputPointType(p, q));
  points->SetNumberOfPoints(nOut);
  vtkPointCloudUtilities::For(0, nOut,
    [&](vtkIdType begin, vtkIdType end)
    {
      double x[3];
      for (vtkIdType i = begin; i < end; ++i)
      {
        if (i < np)
        {
          p->GetPoint(i, x);
        }
        else
        {
          q->GetPoint(merged->GetId(i - np), x);
        }
        points->SetPoint(i, x);
      }
    });
  output->SetPoints(points);

  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(pPD, nOut);
  outPD->CopyData(pPD, 0, np, 0);
  for (vtkIdType i = np; i < nOut; ++i)
  {
    outPD->NullData(i);
  }
  vtkDataArray* pNormals = pPD->GetNormals();
  vtkDataArray* qNormals = q->GetPointData()->GetNormals();
  vtkDataArray* outNormals = outPD->GetNormals();
  if (pNormals && qNormals && outNormals && qNormals->GetNumberOfComponents() == 3 &&
    outNormals->GetNumberOfComponents() == 3)
  {
    for (vtkIdType i = 0; i < nMerged; ++i)
    {
      outNormals->SetTuple(np + i, qNormals->GetTuple(merged->GetId(i)));
    }
  }

  vtkDataArray* inserted = outPD->GetArray("Inserted");
  if (!inserted)
  {
    vtkNew<vtkUnsignedCharArray> created;
    created->SetName("Inserted");
    created->SetNumberOfTuples(nOut);
    created->FillValue(0);
    outPD->AddArray(created);
    inserted = created;
  }
  vtkDataArray* iteration = outPD->GetArray("Iteration");
  if (!iteration)
  {
    vtkNew<vtkIntArray> created;
    created->SetName("Iteration");
    created->SetNumberOfTuples(nOut);
    created->FillValue(-1);
    outPD->AddArray(created);
    iteration = created;
  }
  for (vtkIdType i = np; i < nOut; ++i)
  {
    inserted->SetComponent(i, 0, 1.0);
    iteration->SetComponent(i, 0, static_cast<double>(this->Iteration));
  }
  this->NumberOfMergedPoints = nMerged;
  this->UpdateProgress(1.0);
  return 1;
}

void vtkConsolidationSelection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == REMOVE_FAR ? "RemoveFar" : "MergeNew") << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "Factor: " << this->Factor << "\n";
  os << indent << "MinimumMergeDistance: " << this->MinimumMergeDistance << "\n";
  os << indent << "Iteration: " << this->Iteration << "\n";
  os << indent << "ComputedRadius: " << this->ComputedRadius << "\n";
  os << indent << "ComputedSpacing: " << this->ComputedSpacing << "\n";
  os << indent << "NumberOfRemovedPoints: " << this->NumberOfRemovedPoints << "\n";
  os << indent << "NumberOfMergedPoints: " << this->NumberOfMergedPoints << "\n";
}
