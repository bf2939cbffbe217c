/**
 * @class   vtkWLOPFilter
 * @brief   relax a set of particles onto a point cloud by weighted locally optimal projection
 *
 * vtkWLOPFilter implements WLOP as the paper's Appendix I writes it (Liu, Chan and Wang 2012,
 * after Huang et al. 2009; the formulas are in Kernels/WLOP.h): each particle x_i moves to the
 * average of the input points p_j near it, weighted by theta(r)/(v_j r) with
 * theta(r) = exp(-16 r^2/h^2) and the input density v_j (so dense parts of the scan do not pull
 * harder), plus RepulsionMu times a repulsion from the other particles weighted by their density
 * w_q. The particles end up denoised, on the surface, and evenly spread.
 *
 * Input port 0: the point set P (any vtkPointSet). Optional input port 1: the initial particles,
 * with an "Alive" array (nonzero = may move; no array = all alive). Without port 1 the filter
 * draws NumberOfParticles points of P (or, when that is 0, round(ParticleFraction x |P|)) at
 * random (pcc::CounterRandom(RandomSeed) keys; with CompensateDrawDensity, with probability
 * inversely proportional to the local density of P), kept in input order.
 * Particles whose "Frozen" array (from port 1, or carried from P for drawn particles) is nonzero
 * never move; neither do the ones not Alive; both still repel the others.
 *
 * The support radius h is SupportRadius, or when that is 0, SupportRadiusFactor x Lavg with Lavg
 * the mean distance of a particle to its 20 nearest particles (on the initial particles). Every
 * sum is truncated at 3h/4 (theta = e^-9 there; Kernels/WLOP.h). v_j is computed once, w_q at
 * every iteration. An iteration moves all particles from the previous positions (Jacobi); the
 * filter stops after NumberOfIterations, or earlier when the largest move is below
 * ConvergenceTolerance x h, and then (FinalProjection, the default) projects them once by the
 * attraction alone.
 *
 * Output: the particles as double points, with "Alive" (unsigned char) and, when the particles
 * had one, "Frozen" (unsigned char), and one vertex cell per particle. Other arrays are not
 * carried: a moved particle no longer has the attributes of the point it was drawn from.
 *
 * Bad input (no points, fewer than 2 points, a NaN, infinite or larger than 1e100 coordinate, all
 * points at one place, no particle to draw, an empty or bad port 1) gives an error and an empty
 * output.
 *
 * @warning Every pass is threaded with vtkSMPTools and writes its results by index; sums run in
 * the bucket order of vtkPointCloudUtilities::BucketPoints, which depends only on the points. The
 * output is the same bit for bit for any number of threads.
 *
 * @sa vtkMeanShiftOutlierRemoval vtkConsolidationSelection vtkPointCloudQuality
 */
#ifndef vtkWLOPFilter_h
#define vtkWLOPFilter_h

#include "PointCloudConsolidationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class POINTCLOUDCONSOLIDATION_EXPORT vtkWLOPFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkWLOPFilter* New();
  vtkTypeMacro(vtkWLOPFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Largest RepulsionMu accepted (the paper's range is [0, 0.5)).
  static constexpr double MaximumRepulsionMu = 0.5 - 1e-6;

  /// Number of nearest particles that the average spacing Lavg is measured over (the paper's k).
  static constexpr int AverageSpacingNeighbors = 20;

  ///@{
  /**
   * Connect or set the initial particles (input port 1, optional).
   */
  void SetParticlesConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetParticlesData(vtkDataObject* data) { this->SetInputData(1, data); }
  ///@}

  ///@{
  /**
   * Fraction of the input points drawn as particles when port 1 is empty and NumberOfParticles
   * is 0. Default 0.05 (the paper's 5 %), range [0, 1]; a fraction that rounds to no particle is
   * an error.
   */
  vtkSetClampMacro(ParticleFraction, double, 0.0, 1.0);
  vtkGetMacro(ParticleFraction, double);
  ///@}

  ///@{
  /**
   * Number of particles drawn when port 1 is empty; 0 uses ParticleFraction instead, and a count
   * above the number of input points draws them all. Default 0, range [0, VTK_ID_MAX].
   */
  vtkSetClampMacro(NumberOfParticles, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(NumberOfParticles, vtkIdType);
  ///@}

  ///@{
  /**
   * Seed of the particle draw. Default 1, range [0, VTK_INT_MAX].
   */
  vtkSetClampMacro(RandomSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /**
   * Weight mu of the repulsion term. Default 0.45 (the paper's), range [0, 0.5).
   */
  vtkSetClampMacro(RepulsionMu, double, 0.0, MaximumRepulsionMu);
  vtkGetMacro(RepulsionMu, double);
  ///@}

  ///@{
  /**
   * Support radius h in world units; 0 = automatic, SupportRadiusFactor x Lavg. Default 0, range
   * [0, VTK_DOUBLE_MAX].
   */
  vtkSetClampMacro(SupportRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SupportRadius, double);
  ///@}

  ///@{
  /**
   * Automatic support radius h = SupportRadiusFactor x Lavg. Default 2 (the paper's), range
   * [0.01, 100].
   */
  vtkSetClampMacro(SupportRadiusFactor, double, 0.01, 100.0);
  vtkGetMacro(SupportRadiusFactor, double);
  ///@}

  ///@{
  /**
   * Maximum number of iterations. Default 20, range [0, 10000] (0 outputs the initial
   * particles).
   */
  vtkSetClampMacro(NumberOfIterations, int, 0, 10000);
  vtkGetMacro(NumberOfIterations, int);
  ///@}

  ///@{
  /**
   * Stop when the largest move of an iteration is below ConvergenceTolerance x h. Default 1e-3,
   * range [0, 1] (0 always runs NumberOfIterations).
   */
  vtkSetClampMacro(ConvergenceTolerance, double, 0.0, 1.0);
  vtkGetMacro(ConvergenceTolerance, double);
  ///@}

  ///@{
  /**
   * Weight the attraction by the input density 1/v_j (WLOP; off: every v_j = 1, i.e. LOP's
   * attraction, which lets dense parts of the scan pull harder). Default on.
   */
  vtkSetMacro(UseInputDensity, vtkTypeBool);
  vtkGetMacro(UseInputDensity, vtkTypeBool);
  vtkBooleanMacro(UseInputDensity, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Draw the particles (when port 1 is empty) with probability inversely proportional to the
   * local input density, so they start evenly spread even where the scan is not: on a plane with
   * a 10:1 density gradient a uniform draw still has a 4:1 gradient after 20 iterations (WLOP
   * moves a particle by a fraction of the spacing per iteration), the compensated draw none.
   * Off by default, as the paper: outliers are sparse too, and the compensated draw picks them
   * 4 to 8 times as often (42 % of the particles of a scan with 20 % near outliers, 56 % with
   * 5 % box outliers). Use it on clean scans of uneven density.
   */
  vtkSetMacro(CompensateDrawDensity, vtkTypeBool);
  vtkGetMacro(CompensateDrawDensity, vtkTypeBool);
  vtkBooleanMacro(CompensateDrawDensity, vtkTypeBool);
  ///@}

  ///@{
  /**
   * After the iterations, move the particles once more by the attraction alone (mu = 0): the
   * projection onto the input. The repulsion of the last iteration displaces each particle by up
   * to mu x its spacing, also off the surface (by mu x the particle's height over its
   * neighbours); the projection removes that and halves the distance to the true surface of a
   * noisy sphere while the spread stays even (docs/ALGORITHM.md). Default on.
   */
  vtkSetMacro(FinalProjection, vtkTypeBool);
  vtkGetMacro(FinalProjection, vtkTypeBool);
  vtkBooleanMacro(FinalProjection, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Results of the last update: the support radius h used, the average spacing Lavg of the
   * initial particles (0 when h was set and so not measured), the iterations run, and the
   * largest particle move of the last iteration (world units).
   */
  vtkGetMacro(ComputedSupportRadius, double);
  vtkGetMacro(ComputedAverageSpacing, double);
  vtkGetMacro(NumberOfIterationsRun, int);
  vtkGetMacro(FinalMaximumMove, double);
  ///@}

protected:
  vtkWLOPFilter();
  ~vtkWLOPFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double ParticleFraction = 0.05;
  vtkIdType NumberOfParticles = 0;
  int RandomSeed = 1;
  double RepulsionMu = 0.45;
  double SupportRadius = 0.0;
  double SupportRadiusFactor = 2.0;
  int NumberOfIterations = 20;
  double ConvergenceTolerance = 1e-3;
  vtkTypeBool UseInputDensity = true;
  vtkTypeBool CompensateDrawDensity = false;
  vtkTypeBool FinalProjection = true;

  double ComputedSupportRadius = 0.0;
  double ComputedAverageSpacing = 0.0;
  int NumberOfIterationsRun = 0;
  double FinalMaximumMove = 0.0;

private:
  vtkWLOPFilter(const vtkWLOPFilter&) = delete;
  void operator=(const vtkWLOPFilter&) = delete;
};

#endif
