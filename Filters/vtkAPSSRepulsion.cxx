#include "vtkAPSSRepulsion.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"

#include "Kernels/APSS.h"
#include "Kernels/Repulsion.h"
#include "Kernels/Statistics.h"
#include "Kernels/WLOP.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkAPSSRepulsion);

//------------------------------------------------------------------------------
int vtkAPSSRepulsion::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkAPSSRepulsion::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->ComputedSupportRadius = 0.0;
  this->ComputedAverageSpacing = 0.0;
  this->NumberOfIterationsRun = 0;
  this->LargestMove = 0.0;
  this->FinalMaximumMove = 0.0;
  this->NumberOfStuckParticles = 0;

  // --- Validate the particles.
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  if (n < pcc::APSSMinimumPoints)
  {
    vtkErrorMacro(
      "The repulsion needs at least " << pcc::APSSMinimumPoints << " particles (got " << n << ").");
    return 1;
  }
  std::string reason;
  if (!vtkPointCloudUtilities::CheckCoordinates(input->GetPoints(), reason))
  {
    vtkErrorMacro("The particles are refused: " << reason);
    return 1;
  }
  // Before any neighbour search: on a single location every radius query returns all points.
  if (vtkPointCloudUtilities::GetBoundingBoxDiagonal(input) == 0.0)
  {
    vtkErrorMacro("All particles coincide: there is no surface to move along.");
    return 1;
  }
  vtkPointData* inPD = input->GetPointData();
  vtkDataArray* normalArray = inPD->GetNormals() ? inPD->GetNormals() : inPD->GetArray("Normals");
  if (!normalArray)
  {
    vtkErrorMacro("The particles have no normals (active point normals or an array "
                  "\"Normals\"): estimate oriented normals first (vtkOrientedNormalEstimation).");
    return 1;
  }
  if (normalArray->GetNumberOfComponents() != 3 || normalArray->GetNumberOfTuples() != n)
  {
    vtkErrorMacro("The normals must have 3 components and one tuple per particle (got "
      << normalArray->GetNumberOfComponents() << " components, " << normalArray->GetNumberOfTuples()
      << " tuples for " << n << " particles).");
    return 1;
  }
  vtkDataArray* aliveArray = inPD->GetArray("Alive");
  vtkDataArray* frozenArray = inPD->GetArray("Frozen");
  for (vtkDataArray* mask : { aliveArray, frozenArray })
  {
    if (mask && mask->GetNumberOfTuples() != n)
    {
      vtkErrorMacro("The array \"" << mask->GetName() << "\" has " << mask->GetNumberOfTuples()
                                   << " tuples for " << n << " particles.");
      return 1;
    }
  }
  std::vector<double> particles = vtkPointCloudUtilities::GetCoordinates(input->GetPoints());
  // The normals, made unit (the fit assumes it); a zero or non-finite one has no direction.
  std::vector<double> normals(3 * static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double* m = &normals[3 * i];
    normalArray->GetTuple(i, m);
    const double norm = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    if (!(norm > 0.0) || !std::isfinite(norm))
    {
      vtkErrorMacro("The normal of particle " << i << " is zero or not finite.");
      return 1;
    }
    for (int c = 0; c < 3; ++c)
    {
      m[c] /= norm;
    }
  }
  const std::vector<unsigned char> alive = vtkPointCloudUtilities::GetFlags(aliveArray, n, 1);
  const std::vector<unsigned char> frozen = vtkPointCloudUtilities::GetFlags(frozenArray, n, 0);

  // --- Lavg and the support radius.
  double averageSpacing = this->AverageSpacing;
  if (averageSpacing == 0.0)
  {
    averageSpacing = vtkPointCloudUtilities::ComputeAverageSpacing(
      particles, static_cast<int>(std::min<vtkIdType>(AverageSpacingNeighbors, n - 1)));
    if (!(averageSpacing > 0.0))
    {
      vtkErrorMacro("The particles' average spacing is 0 (each one has only coincident "
                    "neighbours); set AverageSpacing and SupportRadius.");
      return 1;
    }
  }
  const double h =
    this->SupportRadius > 0.0 ? this->SupportRadius : this->SupportRadiusFactor * averageSpacing;
  this->ComputedAverageSpacing = averageSpacing;
  this->ComputedSupportRadius = h;

  pcc::RepulsionSettings settings;
  settings.SupportRadius = h;
  settings.RepulsionMu = this->RepulsionMu;
  settings.AverageSpacing = averageSpacing;
  settings.AngleMode = this->AngleMode == ARC_LENGTH ? pcc::RepulsionAngleMode::ArcLength
                                                     : pcc::RepulsionAngleMode::AsPrinted;
  settings.NumberOfProjections = this->NumberOfProjections;

  // --- The iterations: Jacobi, every move from the previous positions and normals.
  std::vector<double> next(particles.size());
  std::vector<double> nextNormals(normals.size());
  std::vector<double> density(static_cast<std::size_t>(n));
  std::vector<unsigned char> moved(static_cast<std::size_t>(n), 0);
  vtkSMPThreadLocalObject<vtkIdList> localIds;
  vtkSMPThreadLocalObject<vtkIdList> localCandidates;
  vtkSMPThreadLocalObject<vtkIdList> localSurfaceIds;
  vtkSMPThreadLocalObject<vtkIdList> localSurfaceCandidates;
  const double cutoff = pcc::WLOPCutoff(h);
  // The surface the particles move along: the APSS of the particles as they come in (see
  // Kernels/Repulsion.h for why it must not follow them).
  std::vector<double> surface = particles;
  const std::vector<double> surfaceNormals = normals;
  vtkSmartPointer<vtkPolyData> surfaceSet = vtkPointCloudUtilities::WrapCoordinates(surface);
  vtkNew<vtkStaticPointLocator> surfaceLocator;
  surfaceLocator->SetDataSet(surfaceSet);
  surfaceLocator->BuildLocator();
  // Larger than a move of the AS_PRINTED reading (at most Lavg / (2 pi) = h / (4 pi) with the
  // automatic h) and most of ARC_LENGTH's (mu x the cut-off = 0.34 h at most); farther moves
  // query again.
  const double margin = 0.25 * h;
  this->UpdateProgress(0.0);
  for (int iteration = 0; iteration < this->NumberOfIterations; ++iteration)
  {
    vtkSmartPointer<vtkPolyData> set = vtkPointCloudUtilities::WrapCoordinates(particles);
    vtkNew<vtkStaticPointLocator> locator;
    locator->SetDataSet(set);
    locator->BuildLocator();

    vtkSMPTools::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        vtkIdList* ids = localIds.Local();
        for (vtkIdType q = begin; q < end; ++q)
        {
          locator->FindPointsWithinRadius(cutoff, &particles[3 * q], ids);
          density[q] = pcc::WLOPDensity(&particles[3 * q], q,
            pcc::Neighbors(particles.data(), ids->GetPointer(0),
              static_cast<std::size_t>(ids->GetNumberOfIds())),
            h);
        }
      });

    vtkSMPThreadLocal<double> localMaximumMove(0.0);
    vtkSMPThreadLocal<vtkIdType> localStuck(0);
    vtkSMPTools::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        vtkIdList* candidates = localCandidates.Local();
        vtkIdList* list = localIds.Local();
        vtkIdList* surfaceCandidates = localSurfaceCandidates.Local();
        vtkIdList* surfaceList = localSurfaceIds.Local();
        double& maximumMove = localMaximumMove.Local();
        vtkIdType& stuck = localStuck.Local();
        const double* anchor = nullptr;
        // The fit and the projections all happen within a short distance of the particle: one
        // query of radius h + margin at the particle serves every point within the margin
        // (the kernels give the extra candidates no weight, and the locator lists the ones
        // within h in the same order either way, so the sums are unchanged).
        const auto neighbors = [&](const double* y, const vtkIdType*& ids) -> std::size_t
        {
          vtkIdList* source = candidates;
          if (pcc::detail::Distance2(y, anchor) > margin * margin)
          {
            locator->FindPointsWithinRadius(h, y, list);
            source = list;
          }
          ids = source->GetPointer(0);
          return static_cast<std::size_t>(source->GetNumberOfIds());
        };
        const auto surfaceNeighbors = [&](const double* y, const vtkIdType*& ids) -> std::size_t
        {
          vtkIdList* source = surfaceCandidates;
          if (pcc::detail::Distance2(y, anchor) > margin * margin)
          {
            surfaceLocator->FindPointsWithinRadius(h, y, surfaceList);
            source = surfaceList;
          }
          ids = source->GetPointer(0);
          return static_cast<std::size_t>(source->GetNumberOfIds());
        };
        for (vtkIdType i = begin; i < end; ++i)
        {
          if (vtkPointCloudUtilities::IsDesignatedThread())
          {
            this->CheckAbort();
          }
          if (this->GetAbortOutput())
          {
            return;
          }
          double* y = &next[3 * i];
          double* m = &nextNormals[3 * i];
          if (!alive[i] || frozen[i])
          {
            std::copy_n(&particles[3 * i], 3, y);
            std::copy_n(&normals[3 * i], 3, m);
            continue;
          }
          anchor = &particles[3 * i];
          locator->FindPointsWithinRadius(h + margin, anchor, candidates);
          surfaceLocator->FindPointsWithinRadius(h + margin, anchor, surfaceCandidates);
          const pcc::RepulsionOutcome outcome =
            pcc::RepulsionStep<vtkIdType>(i, particles.data(), normals.data(), density.data(),
              neighbors, surface.data(), surfaceNormals.data(), surfaceNeighbors, settings, y, m);
          if (outcome == pcc::RepulsionOutcome::Degenerate)
          {
            ++stuck;
          }
          else if (outcome == pcc::RepulsionOutcome::Moved)
          {
            moved[i] = 1;
          }
          maximumMove =
            std::max(maximumMove, std::sqrt(pcc::detail::Distance2(&particles[3 * i], y)));
        }
      });
    if (this->CheckAbort())
    {
      return 1;
    }
    // The maximum and the count do not depend on the order the threads' values are combined in.
    double maximumMove = 0.0;
    for (double value : localMaximumMove)
    {
      maximumMove = std::max(maximumMove, value);
    }
    vtkIdType stuck = 0;
    for (vtkIdType value : localStuck)
    {
      stuck += value;
    }
    particles.swap(next);
    normals.swap(nextNormals);
    this->NumberOfIterationsRun = iteration + 1;
    this->FinalMaximumMove = maximumMove;
    this->LargestMove = std::max(this->LargestMove, maximumMove);
    this->NumberOfStuckParticles = stuck;
    this->UpdateProgress(static_cast<double>(iteration + 1) / this->NumberOfIterations);
  }

  // --- Output: the input's point data, with the normals replaced.
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(n);
  std::copy(particles.begin(), particles.end(), coordinates->GetPointer(0));
  vtkNew<vtkPoints> outputPoints;
  outputPoints->SetData(coordinates);
  output->SetPoints(outputPoints);

  vtkNew<vtkFloatArray> outputNormals;
  outputNormals->SetName("Normals");
  outputNormals->SetNumberOfComponents(3);
  outputNormals->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    // A particle that never moved keeps its input normal as given (not re-normalised).
    double value[3];
    if (moved[i])
    {
      std::copy_n(&normals[3 * i], 3, value);
    }
    else
    {
      normalArray->GetTuple(i, value);
    }
    outputNormals->SetTuple(i, value);
  }
  vtkPointData* outPD = output->GetPointData();
  outPD->PassData(inPD);
  for (int a = outPD->GetNumberOfArrays() - 1; a >= 0; --a)
  {
    vtkAbstractArray* array = outPD->GetAbstractArray(a);
    const char* name = array->GetName();
    if (array == normalArray || (name && std::string(name) == "Normals"))
    {
      outPD->RemoveArray(a);
    }
  }
  outPD->SetNormals(outputNormals);
  vtkPointCloudUtilities::GenerateVertexCells(output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkAPSSRepulsion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RepulsionMu: " << this->RepulsionMu << "\n";
  os << indent << "SupportRadius: " << this->SupportRadius << "\n";
  os << indent << "SupportRadiusFactor: " << this->SupportRadiusFactor << "\n";
  os << indent << "AverageSpacing: " << this->AverageSpacing << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "NumberOfProjections: " << this->NumberOfProjections << "\n";
  os << indent << "AngleMode: " << (this->AngleMode == ARC_LENGTH ? "ArcLength" : "AsPrinted")
     << "\n";
  os << indent << "ComputedSupportRadius: " << this->ComputedSupportRadius << "\n";
  os << indent << "ComputedAverageSpacing: " << this->ComputedAverageSpacing << "\n";
  os << indent << "NumberOfIterationsRun: " << this->NumberOfIterationsRun << "\n";
  os << indent << "LargestMove: " << this->LargestMove << "\n";
  os << indent << "FinalMaximumMove: " << this->FinalMaximumMove << "\n";
  os << indent << "NumberOfStuckParticles: " << this->NumberOfStuckParticles << "\n";
}
