/**
 * @class   vtkInterpolatoryUpsampling
 * @brief   insert points on the smooth surface through oriented particles (sqrt(3)-style)
 *
 * vtkInterpolatoryUpsampling implements the up-sampling of the paper's Section IV-D, the
 * interpolatory refinement of Guennebaud, Barthe & Paulin (2005) on oriented points: every centre
 * takes a one-ring among its NumberOfNeighbors nearest points, in its tangent plane
 * (Kernels/OneRing.h: angular order; rejected are points farther than the support radius h,
 * near-duplicates (within a tenth of the minimum spacing), points hidden behind nearer ones,
 * points whose normal differs by more than 60 degrees or that rise more than 45 degrees above the
 * tangent plane; gaps wider than 120 degrees span no triangle), and each triangle (centre, a, b)
 * of the ring proposes one new point: the centre of the curved PN triangle (Vlachos et al. 2001,
 * Kernels/PNTriangle.h) of the three points and normals, with the normal of its quadratic normal
 * patch. A proposal closer than the minimum spacing to any point is rejected. The new points are
 * the centres of the next round; the refinement stops when a round inserts nothing, after
 * MaximumNumberOfRounds, or at MaximumNumberOfInsertedPoints.
 *
 * Rounds make the result independent of the thread count: in a round every centre's proposals are
 * computed in parallel from the points of the previous rounds only; then they are accepted one by
 * one in a fixed order, the proposal farthest from the existing points first (ties by centre and
 * triangle), each rejected if it is closer than the minimum spacing to a point already there or
 * accepted before it. Farthest first fills the largest gaps first.
 *
 * Input: oriented particles (any vtkPointSet) with unit "Normals" (the active normals, else an
 * array named "Normals"; 3 components; they are normalised) and optionally "Alive" (nonzero =
 * alive; missing = all alive). CentersMode All starts from every particle, AliveOnly from the
 * Alive ones only (the paper's adaptive strategy: only alive particles and the points refined
 * from them are centres; the others still serve as one-ring neighbours).
 *
 * Lengths: the support radius h is SupportRadius, or when that is 0, 2 Lavg with Lavg the mean
 * distance of a particle to its 20 nearest particles (the definition of vtkWLOPFilter). The
 * minimum spacing is MinimumSpacing, or when that is 0, h/3 (the paper's), or min(h/3,
 * TargetSpacing/2) when a TargetSpacing is set, so that the target can be reached. With a
 * TargetSpacing, a triangle whose mean edge length is at most TargetSpacing is not refined:
 * refined regions end with a spacing in (TargetSpacing/sqrt(3), TargetSpacing] (each round
 * divides a regular spacing by sqrt(3)).
 *
 * What to expect: with h = 2 Lavg, h/3 is about 1.1 particle spacings, above the first round's
 * s/sqrt(3): uniform particles get no new point, and only regions sparser than about twice the
 * typical spacing (a hole the repulsion is filling) are refined, by one round. For a dense output
 * set TargetSpacing, away from the levels s/sqrt(3)^k of the particle spacing s: a target just
 * above a level refines some of that level's triangles and not others and leaves the spacing
 * mixed (nearest-neighbour CV 0.24 at 0.6 s on a Fibonacci sphere, 0.06 at 0.76 s and 0.44 s).
 *
 * Output: the new points (OutputUnion off, the default) or the particles followed by the new
 * points (on), as double points, with "Normals" (float[3], active; the particles' normalised),
 * "Inserted" (unsigned char: 1 new, 0 particle), "Iteration" (int: the caller's Iteration value
 * for new points, the pass number in the iterative consolidation; -1 for particles), and one
 * vertex cell per point. New points appear in the order they were accepted, round by round.
 *
 * Bad input (fewer than 3 particles, a NaN, infinite or larger than 1e100 coordinate, all
 * particles at one place, no normals, a normal with other than 3 components, a zero or non-finite
 * normal) gives an error and an empty output.
 *
 * @warning Proposals and distance checks are threaded with vtkSMPTools and written by index; the
 * acceptance runs in a total order that depends only on the data. The output is the same bit for
 * bit for any number of threads.
 *
 * @sa vtkWLOPFilter vtkAPSSRepulsion vtkOrientedNormalEstimation vtkConsolidationSelection
 */
#ifndef vtkInterpolatoryUpsampling_h
#define vtkInterpolatoryUpsampling_h

#include "PointCloudConsolidationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class POINTCLOUDCONSOLIDATION_EXPORT vtkInterpolatoryUpsampling : public vtkPolyDataAlgorithm
{
public:
  static vtkInterpolatoryUpsampling* New();
  vtkTypeMacro(vtkInterpolatoryUpsampling, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Number of nearest particles that the average spacing Lavg is measured over (the paper's k).
  static constexpr int AverageSpacingNeighbors = 20;

  /// Largest angle (radians) between consecutive one-ring neighbours that spans a triangle.
  static constexpr double MaximumGapAngle = 2.0 * 3.14159265358979323846 / 3.0;

  enum CentersModes
  {
    ALL = 0,
    ALIVE_ONLY = 1
  };

  ///@{
  /**
   * Which particles start the refinement: ALL, or ALIVE_ONLY (the particles whose "Alive" value
   * is nonzero, and then the points refined from them). Default ALL.
   */
  vtkSetClampMacro(CentersMode, int, ALL, ALIVE_ONLY);
  vtkGetMacro(CentersMode, int);
  void SetCentersModeToAll() { this->SetCentersMode(ALL); }
  void SetCentersModeToAliveOnly() { this->SetCentersMode(ALIVE_ONLY); }
  ///@}

  ///@{
  /**
   * Support radius h in world units: one-ring neighbours farther than h are ignored, and the
   * automatic minimum spacing is h/3. 0 = automatic, 2 Lavg. Default 0, range [0, VTK_DOUBLE_MAX].
   */
  vtkSetClampMacro(SupportRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SupportRadius, double);
  ///@}

  ///@{
  /**
   * No new point is inserted closer than this to any point (world units). 0 = automatic: h/3,
   * or min(h/3, TargetSpacing/2) when TargetSpacing is set. Default 0, range [0, VTK_DOUBLE_MAX].
   */
  vtkSetClampMacro(MinimumSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumSpacing, double);
  ///@}

  ///@{
  /**
   * Triangles whose mean edge length is at most this are not refined (world units). 0 = no
   * target: refine until nothing more fits. Default 0, range [0, VTK_DOUBLE_MAX].
   */
  vtkSetClampMacro(TargetSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TargetSpacing, double);
  ///@}

  ///@{
  /**
   * Number of nearest points a one-ring is chosen from. Default 12, range [3, 64].
   */
  vtkSetClampMacro(NumberOfNeighbors, int, 3, 64);
  vtkGetMacro(NumberOfNeighbors, int);
  ///@}

  ///@{
  /**
   * Maximum number of refinement rounds. Default 20, range [0, 1000] (0 inserts nothing).
   */
  vtkSetClampMacro(MaximumNumberOfRounds, int, 0, 1000);
  vtkGetMacro(MaximumNumberOfRounds, int);
  ///@}

  ///@{
  /**
   * Stop (with a warning) once this many points are inserted: a guard against a minimum spacing
   * set far below the particle spacing, where every round triples the points. Default 10000000,
   * range [0, VTK_ID_MAX].
   */
  vtkSetClampMacro(MaximumNumberOfInsertedPoints, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfInsertedPoints, vtkIdType);
  ///@}

  ///@{
  /**
   * Output the particles followed by the new points (on) or only the new points (off). Default
   * off.
   */
  vtkSetMacro(OutputUnion, vtkTypeBool);
  vtkGetMacro(OutputUnion, vtkTypeBool);
  vtkBooleanMacro(OutputUnion, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Value written to the "Iteration" array of the new points (the pass number of the iterative
   * consolidation). Default 0, range [0, VTK_INT_MAX].
   */
  vtkSetClampMacro(Iteration, int, 0, VTK_INT_MAX);
  vtkGetMacro(Iteration, int);
  ///@}

  ///@{
  /**
   * Results of the last update: the support radius h and the minimum spacing used, the rounds
   * that inserted points, and the number of points inserted.
   */
  vtkGetMacro(ComputedSupportRadius, double);
  vtkGetMacro(ComputedMinimumSpacing, double);
  vtkGetMacro(NumberOfRoundsRun, int);
  vtkGetMacro(NumberOfInsertedPoints, vtkIdType);
  ///@}

protected:
  vtkInterpolatoryUpsampling() = default;
  ~vtkInterpolatoryUpsampling() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int CentersMode = ALL;
  double SupportRadius = 0.0;
  double MinimumSpacing = 0.0;
  double TargetSpacing = 0.0;
  int NumberOfNeighbors = 12;
  int MaximumNumberOfRounds = 20;
  vtkIdType MaximumNumberOfInsertedPoints = 10000000;
  vtkTypeBool OutputUnion = false;
  int Iteration = 0;

  double ComputedSupportRadius = 0.0;
  double ComputedMinimumSpacing = 0.0;
  int NumberOfRoundsRun = 0;
  vtkIdType NumberOfInsertedPoints = 0;

private:
  vtkInterpolatoryUpsampling(const vtkInterpolatoryUpsampling&) = delete;
  void operator=(const vtkInterpolatoryUpsampling&) = delete;
};

#endif
