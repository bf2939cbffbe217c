#include "vtkWLOPFilter.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include "Kernels/BucketedPoints.h"
#include "Kernels/Random.h"
#include "Kernels/Statistics.h"
#include "Kernels/TargetClones.h"
#include "Kernels/WLOP.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkWLOPFilter);

namespace
{

// Random stream of the particle draw.
constexpr std::uint64_t DrawStream = 1;

// The `count` ids of [0, n) with the smallest keys E_i x weight(i), E_i = -log(U_i) standard
// exponential draws of the counter-based stream, in increasing id order: a random draw without
// replacement where id i comes with probability proportional to 1 / weight(i) (Efraimidis and
// Spirakis' keys; a constant weight is the uniform draw).
template<typename Weight>
std::vector<vtkIdType> Draw(vtkIdType n, vtkIdType count, std::uint64_t seed, Weight weight)
{
  std::vector<std::pair<double, vtkIdType>> keys(static_cast<std::size_t>(n));
  vtkPointCloudUtilities::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        pcc::CounterRandom random(seed, DrawStream, static_cast<std::uint64_t>(i));
        // 1 - U is in (0, 1]: the logarithm is finite.
        keys[i] = { -std::log(1.0 - random.Uniform()) * weight(i), i };
      }
    });
  // Pairs compare the id on equal keys: a strict total order, so the draw is unique.
  std::nth_element(keys.begin(), keys.begin() + (count - 1), keys.end());
  std::vector<vtkIdType> ids(static_cast<std::size_t>(count));
  for (vtkIdType i = 0; i < count; ++i)
  {
    ids[i] = keys[i].second;
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

// The hot loops, for the AVX2 clones (Kernels/TargetClones.h): 11 % of a WLOP run.
PCC_AVX2_CLONES void InputDensities(
  const pcc::BucketedPoints& grid, double h, std::int64_t begin, std::int64_t end, double* density)
{
  pcc::WLOPDensities(grid, h, begin, end, density);
}

PCC_AVX2_CLONES void ParticleDensities(
  const pcc::BucketedPoints& particles, double h, vtkIdType begin, vtkIdType end, double* density)
{
  const double cutoff = pcc::WLOPCutoff(h);
  for (vtkIdType s = begin; s < end; ++s)
  {
    const double* x = &particles.Coordinates[3 * s];
    density[s] = pcc::WLOPDensity(x, s, particles.Near(x, cutoff), h);
  }
}

// One WLOP update of the particles of sorted indices [begin, end) of `grid` (positions `x` by
// id, moved to `y`; the dead and the frozen copied), returning the largest move.
PCC_AVX2_CLONES double UpdateParticles(const pcc::BucketedPoints& grid,
  const pcc::BucketedPoints& input, const double* inputDensity, const double* particleDensity,
  const unsigned char* alive, const unsigned char* frozen, double h, double mu, vtkIdType begin,
  vtkIdType end, const double* x, double* y)
{
  const double cutoff = pcc::WLOPCutoff(h);
  double maximumMove = 0.0;
  for (vtkIdType s = begin; s < end; ++s)
  {
    const vtkIdType i = grid.Ids[s];
    const double* xi = x + 3 * i;
    double* yi = y + 3 * i;
    if (!alive[i] || frozen[i])
    {
      std::copy_n(xi, 3, yi);
      continue;
    }
    pcc::WLOPUpdate(xi, mu > 0.0 ? s : -1, input.Near(xi, cutoff), inputDensity,
      grid.Near(xi, cutoff), particleDensity, h, mu, yi);
    maximumMove = std::max(maximumMove, std::sqrt(pcc::detail::Distance2(xi, yi)));
  }
  return maximumMove;
}

// The coordinates of the points `ids` of `points`.
std::vector<double> Gather(const std::vector<double>& points, const std::vector<vtkIdType>& ids)
{
  std::vector<double> gathered(3 * ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    std::copy_n(&points[3 * ids[i]], 3, &gathered[3 * i]);
  }
  return gathered;
}

} // namespace

//------------------------------------------------------------------------------
vtkWLOPFilter::vtkWLOPFilter()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
int vtkWLOPFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkWLOPFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPointSet* initial = vtkPointSet::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->ComputedSupportRadius = 0.0;
  this->ComputedAverageSpacing = 0.0;
  this->NumberOfIterationsRun = 0;
  this->FinalMaximumMove = 0.0;

  // --- Validate the input points.
  const vtkIdType numberOfPoints = input ? input->GetNumberOfPoints() : 0;
  if (numberOfPoints < 2)
  {
    vtkErrorMacro("WLOP needs at least 2 input points (got " << numberOfPoints << ").");
    return 1;
  }
  std::string reason;
  if (!vtkPointCloudUtilities::CheckCoordinates(input->GetPoints(), reason))
  {
    vtkErrorMacro("The input points are refused: " << reason);
    return 1;
  }
  // Before any neighbour search: on a single location every radius query returns all points.
  if (vtkPointCloudUtilities::GetBoundingBoxDiagonal(input) == 0.0)
  {
    vtkErrorMacro("All input points coincide: there is no surface to project onto.");
    return 1;
  }
  std::vector<double> points = vtkPointCloudUtilities::GetCoordinates(input->GetPoints());

  // --- The initial particles: port 1, or drawn from the input.
  std::vector<double> particles;
  std::vector<unsigned char> alive;
  std::vector<unsigned char> frozen;
  bool hasFrozen = false;
  if (initial)
  {
    const vtkIdType n = initial->GetNumberOfPoints();
    if (n == 0)
    {
      vtkErrorMacro("The initial particles (port 1) are empty.");
      return 1;
    }
    if (!vtkPointCloudUtilities::CheckCoordinates(initial->GetPoints(), reason))
    {
      vtkErrorMacro("The initial particles are refused: " << reason);
      return 1;
    }
    particles = vtkPointCloudUtilities::GetCoordinates(initial->GetPoints());
    vtkDataArray* aliveArray = initial->GetPointData()->GetArray("Alive");
    vtkDataArray* frozenArray = initial->GetPointData()->GetArray("Frozen");
    alive = vtkPointCloudUtilities::GetFlags(aliveArray, n, 1);
    frozen = vtkPointCloudUtilities::GetFlags(frozenArray, n, 0);
    hasFrozen = frozenArray != nullptr;
  }
  else
  {
    const vtkIdType count = this->NumberOfParticles > 0
      ? std::min(this->NumberOfParticles, numberOfPoints)
      : static_cast<vtkIdType>(std::llround(this->ParticleFraction * numberOfPoints));
    if (count == 0)
    {
      vtkErrorMacro("ParticleFraction " << this->ParticleFraction << " of " << numberOfPoints
                                        << " input points gives no particle.");
      return 1;
    }
    const std::uint64_t seed = static_cast<std::uint64_t>(this->RandomSeed);
    std::vector<vtkIdType> ids = Draw(numberOfPoints, count, seed, [](vtkIdType) { return 1.0; });
    if (this->CompensateDrawDensity && count < numberOfPoints && count > 1)
    {
      // Redraw with probability inversely proportional to the input density, counted within
      // half the spacing of the uniform draw (about one particle spacing: some 45 points at 5 %),
      // so that the particles start evenly spread and WLOP, which moves them by a fraction of
      // the spacing per iteration, does not have to carry them across the density gradient.
      std::vector<double> uniform = Gather(points, ids);
      const int k = static_cast<int>(std::min<vtkIdType>(AverageSpacingNeighbors, count - 1));
      const double radius = 0.5 * vtkPointCloudUtilities::ComputeAverageSpacing(uniform, k);
      const std::vector<int> crowding = vtkPointCloudUtilities::CountNeighbors(points, radius);
      ids = Draw(numberOfPoints, count, seed, [&](vtkIdType j) { return crowding[j]; });
    }
    vtkDataArray* frozenArray = input->GetPointData()->GetArray("Frozen");
    hasFrozen = frozenArray != nullptr;
    particles = Gather(points, ids);
    alive.assign(ids.size(), 1);
    frozen.assign(ids.size(), 0);
    for (std::size_t i = 0; i < ids.size(); ++i)
    {
      frozen[i] = frozenArray && frozenArray->GetComponent(ids[i], 0) != 0.0 ? 1 : 0;
    }
  }
  const vtkIdType numberOfParticles = static_cast<vtkIdType>(alive.size());

  // --- The support radius.
  double h = this->SupportRadius;
  if (h == 0.0)
  {
    if (numberOfParticles < 2)
    {
      vtkErrorMacro("The automatic support radius needs at least 2 particles; set SupportRadius.");
      return 1;
    }
    const int k =
      static_cast<int>(std::min<vtkIdType>(AverageSpacingNeighbors, numberOfParticles - 1));
    this->ComputedAverageSpacing = vtkPointCloudUtilities::ComputeAverageSpacing(particles, k);
    h = this->SupportRadiusFactor * this->ComputedAverageSpacing;
    if (!(h > 0.0))
    {
      vtkErrorMacro("All particles coincide: the average spacing, and so the support radius, is "
                    "0.");
      this->ComputedAverageSpacing = 0.0;
      return 1;
    }
  }
  this->ComputedSupportRadius = h;
  const double cutoff = pcc::WLOPCutoff(h);

  // --- The input density v_j, once, in the bucket order of the input points.
  const pcc::BucketedPoints inputGrid = vtkPointCloudUtilities::BucketPoints(points, 0.25 * cutoff);
  std::vector<double> inputDensity;
  if (this->UseInputDensity)
  {
    inputDensity.resize(static_cast<std::size_t>(numberOfPoints));
    // Ranges of sorted indices, each pair within one weighed once (pcc::WLOPDensities): two per
    // thread, so that a thread whose ranges are denser has less left to wait for. The densities
    // do not depend on the ranges. Abort between ranges (a range of the 200k-point scan's input
    // takes a quarter of a second).
    const vtkIdType ranges = std::min<vtkIdType>(
      numberOfPoints, 2 * std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads()));
    vtkPointCloudUtilities::For(0, ranges, 1,
      [&](vtkIdType begin, vtkIdType end)
      {
        const bool designated = vtkPointCloudUtilities::IsDesignatedThread();
        for (vtkIdType r = begin; r < end; ++r)
        {
          if (designated)
          {
            this->CheckAbort();
          }
          if (this->GetAbortOutput())
          {
            return;
          }
          InputDensities(inputGrid, h, r * numberOfPoints / ranges,
            (r + 1) * numberOfPoints / ranges, inputDensity.data());
        }
      });
    if (this->CheckAbort())
    {
      return 1;
    }
  }
  const double* v = this->UseInputDensity ? inputDensity.data() : nullptr;

  // --- The iterations: Jacobi, every move from the previous positions. One step with repulsion
  // weight `mu` moves the particles to `next`, swaps, and returns the largest move.
  std::vector<double> next(particles.size());
  std::vector<double> particleDensity(static_cast<std::size_t>(numberOfParticles));
  const auto step = [&](double mu)
  {
    // The particles are also updated in this bucket order, so consecutive particles walk nearly
    // the same input buckets: 2 % faster than their own order (a random draw from the input).
    const pcc::BucketedPoints particleGrid =
      vtkPointCloudUtilities::BucketPoints(particles, 0.25 * cutoff);
    if (mu > 0.0)
    {
      vtkPointCloudUtilities::For(0, numberOfParticles,
        [&](vtkIdType begin, vtkIdType end)
        { ParticleDensities(particleGrid, h, begin, end, particleDensity.data()); });
    }

    vtkSMPThreadLocal<double> localMaximumMove(0.0);
    vtkPointCloudUtilities::For(0, numberOfParticles,
      [&](vtkIdType begin, vtkIdType end)
      {
        double& maximumMove = localMaximumMove.Local();
        maximumMove = std::max(maximumMove,
          UpdateParticles(particleGrid, inputGrid, v, particleDensity.data(), alive.data(),
            frozen.data(), h, mu, begin, end, particles.data(), next.data()));
      });
    particles.swap(next);
    // The maximum does not depend on the order the threads' values are combined in.
    double maximumMove = 0.0;
    for (double m : localMaximumMove)
    {
      maximumMove = std::max(maximumMove, m);
    }
    return maximumMove;
  };

  const int steps = this->NumberOfIterations + (this->FinalProjection ? 1 : 0);
  this->UpdateProgress(0.0);
  for (int iteration = 0; iteration < this->NumberOfIterations; ++iteration)
  {
    this->FinalMaximumMove = step(this->RepulsionMu);
    this->NumberOfIterationsRun = iteration + 1;
    this->UpdateProgress(static_cast<double>(iteration + 1) / steps);
    if (this->CheckAbort())
    {
      return 1;
    }
    if (this->FinalMaximumMove < this->ConvergenceTolerance * h)
    {
      break;
    }
  }
  if (this->FinalProjection && this->NumberOfIterationsRun > 0)
  {
    step(0.0);
  }

  // --- Output.
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(numberOfParticles);
  std::copy(particles.begin(), particles.end(), coordinates->GetPointer(0));
  vtkNew<vtkPoints> outputPoints;
  outputPoints->SetData(coordinates);
  output->SetPoints(outputPoints);
  vtkNew<vtkUnsignedCharArray> aliveArray;
  aliveArray->SetName("Alive");
  aliveArray->SetNumberOfValues(numberOfParticles);
  std::copy(alive.begin(), alive.end(), aliveArray->GetPointer(0));
  output->GetPointData()->AddArray(aliveArray);
  if (hasFrozen)
  {
    vtkNew<vtkUnsignedCharArray> frozenArray;
    frozenArray->SetName("Frozen");
    frozenArray->SetNumberOfValues(numberOfParticles);
    std::copy(frozen.begin(), frozen.end(), frozenArray->GetPointer(0));
    output->GetPointData()->AddArray(frozenArray);
  }
  vtkPointCloudUtilities::GenerateVertexCells(output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkWLOPFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ParticleFraction: " << this->ParticleFraction << "\n";
  os << indent << "NumberOfParticles: " << this->NumberOfParticles << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "RepulsionMu: " << this->RepulsionMu << "\n";
  os << indent << "SupportRadius: " << this->SupportRadius << "\n";
  os << indent << "SupportRadiusFactor: " << this->SupportRadiusFactor << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "ConvergenceTolerance: " << this->ConvergenceTolerance << "\n";
  os << indent << "UseInputDensity: " << (this->UseInputDensity ? "On" : "Off") << "\n";
  os << indent << "CompensateDrawDensity: " << (this->CompensateDrawDensity ? "On" : "Off") << "\n";
  os << indent << "FinalProjection: " << (this->FinalProjection ? "On" : "Off") << "\n";
  os << indent << "ComputedSupportRadius: " << this->ComputedSupportRadius << "\n";
  os << indent << "ComputedAverageSpacing: " << this->ComputedAverageSpacing << "\n";
  os << indent << "NumberOfIterationsRun: " << this->NumberOfIterationsRun << "\n";
  os << indent << "FinalMaximumMove: " << this->FinalMaximumMove << "\n";
}
