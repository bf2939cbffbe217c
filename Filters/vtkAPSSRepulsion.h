/**
 * @class   vtkAPSSRepulsion
 * @brief   move particles tangentially along their algebraic point set surface into holes
 *
 * vtkAPSSRepulsion is the repulsion operator of Liu, Chan and Wang (2012), Section IV-C (the
 * formulas are in Kernels/Repulsion.h and Kernels/APSS.h). Each particle is pushed by the
 * repulsion term of WLOP (RepulsionMu, support radius h), keeps only its tangential part, and
 * turns by that much about the centre of the algebraic sphere fitted at it (Guennebaud & Gross
 * 2007, weights (1 - r^2/h^2)^4), by the angle of the paper's eq. (5), bounded through Lavg and
 * by pi/4; then it is refitted and projected onto the APSS NumberOfProjections times (fewer once a
 * projection moves it by ProjectionTolerance x h or less). Where the fit
 * is a plane it moves along the tangent in the plane. With SurfaceFit QUADRIC_FIT the sphere is
 * replaced, wherever the surface has two clearly different curvatures, by a height quadric fitted
 * to the particles' positions and normals (Kernels/APSS.h, APSSQuadricFit), which keeps both
 * curvatures of a thin tube. Every fit of a particle reads only the particles whose normals face
 * its way (pcc::FacingCandidates): within h of a part thinner than h lies its other sheet, which
 * is not its surface. Particles on the border of a hole
 * have neighbours on one side only, so the repulsion carries them into the hole along the
 * extrapolated surface; interior particles are pushed about equally from all sides and barely move.
 *
 * Input: particles (any vtkPointSet) with unit normals, consistently oriented: the active point
 * normals or else an array named "Normals" (3 components), and optionally "Alive" (nonzero = may
 * move; no array = all alive) and "Frozen" (nonzero = never moves). Particles that are not Alive,
 * or Frozen, keep their coordinates and normals bit for bit, but still repel and still define the
 * surface. An optional "Confidence" array (1 component, values in (0, 1]) multiplies each
 * particle's weight in the surface fits (Kernels/APSS.h, APSSPoints), so that where trusted
 * particles are within h the surface follows them: vtkIterativeConsolidation sets it from the
 * distance to the scan, so the fronts extrapolate from the scanned surface, not from the
 * extrapolated particles of earlier passes.
 *
 * h is SupportRadius, or when that is 0, SupportRadiusFactor x Lavg with Lavg the mean distance
 * of a particle to its 20 nearest particles (as vtkWLOPFilter). Lavg, the bound of eq. (5), is
 * AverageSpacing, or measured when that is 0. An iteration moves every particle from the previous
 * positions and normals (Jacobi), along the APSS of the particles as they came in (fixed for the
 * whole call: fitted to the moving particles the surface itself drifts, like an iterated
 * smoothing; Kernels/Repulsion.h), so a call extends the surface by at most about h. The angle of
 * eq. (5) is read AS_PRINTED by default, varpi = min{|l'|, Lavg} / (2 pi |x - c|), at most pi/4;
 * ARC_LENGTH drops the 2 pi (the particle travels an arc as long as its tangential repulsion). The
 * choice, and the default number of iterations, come from the experiment in docs/ALGORITHM.md:
 * without the 2 pi the holes close about 6 times faster per iteration, but the Jacobi repulsion
 * overshoots (its gain exceeds 1) and the particles near the hole oscillate from one iteration to
 * the next.
 *
 * Output: the particles as double points, in input order, with all the input's point data; the
 * moved particles get the normal of their last fit (turned to agree with the old normal) in
 * "Normals" (float[3], the active normals); one vertex cell per particle.
 *
 * Bad input (fewer than 3 particles, a NaN, infinite or larger than 1e100 coordinate, all
 * particles at one place, no normals, a normal that is zero or not finite, Alive, Frozen or
 * Confidence arrays of the wrong length, a Confidence not in (0, 1]) gives an error and an empty
 * output. A particle whose fit is degenerate
 * (too few neighbours, collinear neighbours) stays where it is; the count is reported.
 *
 * @warning Every pass is threaded with vtkSMPTools and writes its results by index; sums run in
 * the bucket order of vtkPointCloudUtilities::BucketPoints, which depends only on the points. The
 * output is the same bit for bit for any number of threads.
 *
 * @sa vtkWLOPFilter vtkOrientedNormalEstimation
 */
#ifndef vtkAPSSRepulsion_h
#define vtkAPSSRepulsion_h

#include "PointCloudConsolidationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class POINTCLOUDCONSOLIDATION_EXPORT vtkAPSSRepulsion : public vtkPolyDataAlgorithm
{
public:
  static vtkAPSSRepulsion* New();
  vtkTypeMacro(vtkAPSSRepulsion, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Largest RepulsionMu accepted (the paper's range is [0, 0.5)).
  static constexpr double MaximumRepulsionMu = 0.5 - 1e-6;

  /// Number of nearest particles that the average spacing Lavg is measured over (the paper's k).
  static constexpr int AverageSpacingNeighbors = 20;

  /// The readings of the angle of eq. (5).
  enum AngleModes
  {
    AS_PRINTED = 0, ///< varpi = min{|l'|, Lavg} / (2 pi |x - c|), at most pi/4
    ARC_LENGTH = 1  ///< varpi = min{|l'|, Lavg} / |x - c|, at most pi/4
  };

  ///@{
  /**
   * Weight mu of the repulsion term. Default 0.45 (the paper's), range [0, 0.5).
   */
  vtkSetClampMacro(RepulsionMu, double, 0.0, MaximumRepulsionMu);
  vtkGetMacro(RepulsionMu, double);
  ///@}

  ///@{
  /**
   * Support radius h in world units, for the repulsion and the APSS fit; 0 = automatic,
   * SupportRadiusFactor x Lavg. Default 0, range [0, VTK_DOUBLE_MAX].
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
   * Lavg of eq. (5) in world units: a particle travels at most Lavg / (2 pi) per iteration
   * (AS_PRINTED) or Lavg (ARC_LENGTH) along its sphere; 0 = measured (mean distance to the 20
   * nearest particles). A caller that already knows it (the
   * consolidation loop, from WLOP) can pass it so that repeated runs use one value. Default 0,
   * range [0, VTK_DOUBLE_MAX].
   */
  vtkSetClampMacro(AverageSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AverageSpacing, double);
  ///@}

  ///@{
  /**
   * Number of repulsion iterations. Default 40, range [0, 10000] (0 outputs the input
   * particles). With the AS_PRINTED angle, 40 iterations move the border of a hole by 1.5-2 Lavg
   * (docs/ALGORITHM.md): a row of particles, which the up-sampling of the same pass can fill in.
   */
  vtkSetClampMacro(NumberOfIterations, int, 0, 10000);
  vtkGetMacro(NumberOfIterations, int);
  ///@}

  ///@{
  /**
   * Refit-and-project steps after each move. Default 3 (the paper's), range [0, 100].
   */
  vtkSetClampMacro(NumberOfProjections, int, 0, 100);
  vtkGetMacro(NumberOfProjections, int);
  ///@}

  ///@{
  /**
   * The projections of a move stop once one moves the particle by this fraction of h or less.
   * Default 0 (always NumberOfProjections), range [0, 1]. vtkIterativeConsolidation uses 1e-3: a
   * move of the AS_PRINTED reading starts within a small fraction of h of the surface, so most
   * first projections already land within it, and the next would refit at nearly the same point
   * (docs/ALGORITHM.md: the repulsion 22 % faster, the same figures over eleven scans).
   */
  vtkSetClampMacro(ProjectionTolerance, double, 0.0, 1.0);
  vtkGetMacro(ProjectionTolerance, double);
  ///@}

  ///@{
  /**
   * The reading of eq. (5): AS_PRINTED (0, the default, with the 2 pi) or ARC_LENGTH (1, without:
   * about 6 times faster per iteration, but the particles near a filling hole oscillate).
   */
  vtkSetClampMacro(AngleMode, int, AS_PRINTED, ARC_LENGTH);
  vtkGetMacro(AngleMode, int);
  void SetAngleModeToArcLength() { this->SetAngleMode(ARC_LENGTH); }
  void SetAngleModeToAsPrinted() { this->SetAngleMode(AS_PRINTED); }
  ///@}

  /// The surfaces a particle can move along.
  enum SurfaceFits
  {
    SPHERE_FIT = 0, ///< the paper's APSS: the algebraic sphere of the particles near it
    QUADRIC_FIT = 1 ///< the height quadric of the oriented particles near it where that has two
                    ///< different curvatures, the sphere elsewhere
  };

  ///@{
  /**
   * The surface a particle moves along and is projected onto: SPHERE_FIT (0, the default, the
   * paper's APSS) or QUADRIC_FIT (1). A sphere has one curvature: on a tube whose radius is close
   * to h it takes about the mean of the tube's two, and a hole extrapolated along it leaves the
   * tube by up to 1 % of the diagonal per call (Kernels/APSS.h, APSSQuadricFit). The quadric keeps
   * both; vtkIterativeConsolidation uses it.
   */
  vtkSetClampMacro(SurfaceFit, int, SPHERE_FIT, QUADRIC_FIT);
  vtkGetMacro(SurfaceFit, int);
  void SetSurfaceFitToSphere() { this->SetSurfaceFit(SPHERE_FIT); }
  void SetSurfaceFitToQuadric() { this->SetSurfaceFit(QUADRIC_FIT); }
  ///@}

  ///@{
  /**
   * Results of the last update: the support radius h and the average spacing Lavg used
   * (Lavg measured unless AverageSpacing was set), the iterations run, the largest particle move
   * of any iteration and of the last one (world units), and the number of free particles that
   * could not move in the last iteration because their fit was degenerate.
   */
  vtkGetMacro(ComputedSupportRadius, double);
  vtkGetMacro(ComputedAverageSpacing, double);
  vtkGetMacro(NumberOfIterationsRun, int);
  vtkGetMacro(LargestMove, double);
  vtkGetMacro(FinalMaximumMove, double);
  vtkGetMacro(NumberOfStuckParticles, vtkIdType);
  ///@}

protected:
  vtkAPSSRepulsion() = default;
  ~vtkAPSSRepulsion() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double RepulsionMu = 0.45;
  double SupportRadius = 0.0;
  double SupportRadiusFactor = 2.0;
  double AverageSpacing = 0.0;
  int NumberOfIterations = 40;
  int NumberOfProjections = 3;
  double ProjectionTolerance = 0.0;
  int AngleMode = AS_PRINTED;
  int SurfaceFit = SPHERE_FIT;

  double ComputedSupportRadius = 0.0;
  double ComputedAverageSpacing = 0.0;
  int NumberOfIterationsRun = 0;
  double LargestMove = 0.0;
  double FinalMaximumMove = 0.0;
  vtkIdType NumberOfStuckParticles = 0;

private:
  vtkAPSSRepulsion(const vtkAPSSRepulsion&) = delete;
  void operator=(const vtkAPSSRepulsion&) = delete;
};

#endif
