/**
 * @class   vtkIterativeConsolidation
 * @brief   consolidate a raw scan: denoised, outlier-free, uniform, holes filled, with normals
 *
 * vtkIterativeConsolidation runs the whole method of Liu, Chan and Wang (2012) as an internal
 * pipeline of the module's filters (each with SetContainerAlgorithm(this), so abort passes
 * through), pass after pass (docs/ALGORITHM.md, "The loop"):
 * 1. particles: pass 0 draws ParticleFraction of the points P and relaxes them by WLOP
 *    (vtkWLOPFilter); a later pass keeps the particles it has and adds, Alive, one particle per
 *    point merged in the previous pass (not relaxed again: see docs/ALGORITHM.md; a merged point
 *    that is a particle, carried into a gap by the repulsion, makes that particle Alive instead of
 *    a copy). Of the particles it keeps, those within WakeFactor x h of a point merged in the
 *    previous pass are Alive again (the front of the extrapolation); the others stay and repel;
 * 2. pass 0 only, with EnableOutlierRemoval: before step 1, the isolated points of P (fewer than 3
 *    others within about 5 x the median distance to the 8th nearest point) leave it; then the
 *    mean-shift outlier test on the particles
 *    (vtkMeanShiftOutlierRemoval), then every point of P farther than h from the up-sampled clean
 *    particles leaves P (vtkConsolidationSelection, RemoveFar);
 * 3. oriented normals on the particles (vtkOrientedNormalEstimation, MST, with the quadric fit,
 *    which stays right at the open edge of the scanned patch); in pass 0 the particles are then
 *    classified: on a curve (their 16 nearest spread along one direction; a strand thinner than
 *    h is one), in a scattered volume (a normal of low confidence), or on a surface. When more
 *    than a fifth lie on no surface the filter warns, and the particles in regions on no surface
 *    (half their 17 nearest or more) leave the loop and come out as they are, flagged NoSurface
 *    = 1 (with fewer than a tenth left on a surface, nothing is consolidated); below a fifth
 *    nothing changes (NonSurfaceFraction reports the share);
 * 4. with EnableRepulsion: the repulsion of the Alive particles along the APSS (vtkAPSSRepulsion,
 *    QUADRIC_FIT, two projections a step), which extrapolates the surface into the regions the
 *    scanner missed, no farther than ReachFactor x h from a scanned point, and off the data
 *    (farther than h/4 from a scanned point that faces its way) only where the particles on the
 *    data surround it (within 8h on its tangent plane, no empty arc wider than 160 degrees: a
 *    hole's rims lie all around its fill, a free rim or a sheet's border has the data on one side
 *    only) and its normal follows theirs; a particle carried elsewhere stays where it was; its
 *    fits weigh each particle by its "Confidence",
 *    exp(-(d / (h/5))^2) with d its distance to the scan, so that a front extrapolates from the
 *    scanned surface rather than from the fronts of earlier passes;
 * 5. up-sampling from the Alive particles (vtkInterpolatoryUpsampling, adaptive);
 * 6. merge: every up-sampled point within ReachFactor x h of a scanned point, on the data or
 *    surrounded by it as in step 4 (and, in both steps, where the input has a point array
 *    "SensorPosition", double or float [3], the position of the sensor that measured each point
 *    as vtkVirtualScanner writes it: not where a sensor would have seen it, facing that sensor
 *    within 60 degrees with no scanned point between them; NumberOfSensors reports the distinct
 *    positions used, at most 64), and with no point of
 *    P within h/3 (the paper's L_pnt/2 is always smaller: docs/ALGORITHM.md) joins P
 *    (vtkConsolidationSelection, MergeNew; Inserted = 1, Iteration = the pass).
 * It stops when a pass merges nothing or fewer than StopFraction x |particles| points, or after
 * MaximumNumberOfIterations passes; it warns when the last pass still merged that many (a front
 * still growing: on parts thinner than about 2h it leaves the surface). Then, with
 * EnableRepulsion, each particle farther than h/2 from the scan moves onto the general quadric
 * fitted over 4h to the confidence-weighted particles around it (the scanned sides on both banks
 * of a filled band), where that move is at most h, more than twice the fit's residual, that
 * residual at most h/10 (a looser fit, across an arch and the walls below it, misplaces the
 * fill), and the move stays within the reach: the passes' extrapolation compounds the errors of
 * local fits, one wide fit does not. In Augmented mode the far merged points move likewise; the
 * input's points never.
 * Last (with EnableRepulsion, which pushes them outward), each particle on the data at a free rim
 * (a border where the data end, or the rim of a hole left open: its neighbours within h leave an
 * empty arc wider than 150 degrees) moves back along the middle of that arc to where the data end
 * (the third farthest scanned point within h ahead of it, so that a stray point past the border
 * does not count), repeated until no rim particle lies past its data, at most four times
 * (docs/ALGORITHM.md, "Rims held at the data's edge").
 *
 * Output 0 (OutputMode Consolidated, the default): all final particles up-sampled to
 * TargetSpacing (0: automatic, see there), with Normals, Inserted (0 for particles, 1 for refined
 * points), Iteration (-1 for particles, 0 for refined points) and vertex cells: denoised, uniform,
 * outlier-free. OutputMode Augmented: P at the end, the input's inliers untouched (their point data
 * kept) plus the merged points, with Inserted and Iteration (-1 for input points). Output 1: the
 * final particles with Normals, Alive and Frozen. Where particles on no surface were set aside
 * (above), outputs 0 (Consolidated) and 1 hold them too, and an unsigned char array NoSurface
 * (1 for them, 0 for the rest).
 *
 * Every length is automatic unless set: h = SupportRadius or 2.25 Lavg of pass 0's WLOP, used by
 * every stage of every pass; the computed values and per-pass counts are reported (Get...() and
 * the field data of output 0: PassParticles, PassAlive, PassOutliersRemoved, PassPointsRemoved,
 * PassInserted, PassMerged, PassSeconds, and StageSeconds with one component per stage).
 *
 * FrozenArrayName names an input point array: points where it is nonzero never move and the
 * particles drawn from them stay put (the paper's Fig. 12 fix for thin features). ParaView's
 * Extract Selection with Preserve Topology writes such an array (vtkInsidedness).
 *
 * Bad input (fewer than MinimumNumberOfPoints points, a NaN or infinite coordinate, all points at
 * one place, a FrozenArrayName that names no array) gives an error and empty outputs; an error of
 * an inner stage stops the run with its message.
 *
 * @warning Every stage is threaded with vtkSMPTools and deterministic: the output is the same for
 * any number of threads.
 *
 * @sa vtkWLOPFilter vtkMeanShiftOutlierRemoval vtkOrientedNormalEstimation vtkAPSSRepulsion
 * vtkInterpolatoryUpsampling vtkConsolidationSelection
 */
#ifndef vtkIterativeConsolidation_h
#define vtkIterativeConsolidation_h

#include "PointCloudConsolidationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class POINTCLOUDCONSOLIDATION_EXPORT vtkIterativeConsolidation : public vtkPolyDataAlgorithm
{
public:
  static vtkIterativeConsolidation* New();
  vtkTypeMacro(vtkIterativeConsolidation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Fewest input points accepted (the normals and the outlier test use 20 neighbours).
  static constexpr vtkIdType MinimumNumberOfPoints = 50;

  enum OutputModes
  {
    CONSOLIDATED = 0,
    AUGMENTED = 1
  };

  ///@{
  /**
   * What output 0 holds (see the class description). Default CONSOLIDATED.
   */
  vtkSetClampMacro(OutputMode, int, CONSOLIDATED, AUGMENTED);
  vtkGetMacro(OutputMode, int);
  void SetOutputModeToConsolidated() { this->SetOutputMode(CONSOLIDATED); }
  void SetOutputModeToAugmented() { this->SetOutputMode(AUGMENTED); }
  ///@}

  ///@{
  /**
   * Fraction of the input drawn as initial particles; 0 = automatic: 2000 / |P| clamped to
   * [0.05, 0.2] (the paper's 5 %, 20 % for small clouds). Default 0, range [0, 1].
   */
  vtkSetClampMacro(ParticleFraction, double, 0.0, 1.0);
  vtkGetMacro(ParticleFraction, double);
  ///@}

  ///@{
  /**
   * Repulsion weight mu of WLOP and of the repulsion operator. Default 0.45, range [0, 0.5).
   */
  vtkSetClampMacro(RepulsionMu, double, 0.0, 0.5 - 1e-6);
  vtkGetMacro(RepulsionMu, double);
  ///@}

  ///@{
  /**
   * Support radius h (world units); 0 = automatic, 2.25 Lavg of the pass-0 particles. Default 0.
   */
  vtkSetClampMacro(SupportRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SupportRadius, double);
  ///@}

  ///@{
  /**
   * WLOP iterations (pass 0; default 20, range [1, 1000]) and repulsion iterations per pass
   * (default 40, range [0, 10000]; docs/ALGORITHM.md for why 40).
   */
  vtkSetClampMacro(WLOPIterations, int, 1, 1000);
  vtkGetMacro(WLOPIterations, int);
  vtkSetClampMacro(RepulsionIterations, int, 0, 10000);
  vtkGetMacro(RepulsionIterations, int);
  ///@}

  ///@{
  /**
   * Run the isolated-point removal, the mean-shift outlier test and the selection that removes
   * outliers from P in pass 0. Default on.
   */
  vtkSetMacro(EnableOutlierRemoval, vtkTypeBool);
  vtkGetMacro(EnableOutlierRemoval, vtkTypeBool);
  vtkBooleanMacro(EnableOutlierRemoval, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Run the repulsion that fills holes (off: the paper's Fig. 2 top row, WLOP and up-sampling
   * alone). Default on.
   */
  vtkSetMacro(EnableRepulsion, vtkTypeBool);
  vtkGetMacro(EnableRepulsion, vtkTypeBool);
  vtkBooleanMacro(EnableRepulsion, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Pass k >= 1: the particles of earlier passes within WakeFactor x h of a point merged in pass
   * k - 1 are Alive again (0: only the particles drawn from the merged points are). Default 2,
   * range [0, 10].
   */
  vtkSetClampMacro(WakeFactor, double, 0.0, 10.0);
  vtkGetMacro(WakeFactor, double);
  ///@}

  ///@{
  /**
   * Reach of the extrapolation: a particle the repulsion carries, or a point the loop merges,
   * must lie within ReachFactor x h of a scanned point (an input inlier); a particle carried
   * farther stays where it was before that pass's repulsion. It bounds the widest hole the loop
   * can fill to about 2 x ReachFactor x h (docs/ALGORITHM.md, "The loop", for the measurements
   * behind the default); an open border does not grow with it, since the data lie on one side of
   * it only (docs/ALGORITHM.md, "Growth only where data bound it"). 0: no bound.
   * Default 1.5, range [0, 100].
   */
  vtkSetClampMacro(ReachFactor, double, 0.0, 100.0);
  vtkGetMacro(ReachFactor, double);
  ///@}

  ///@{
  /**
   * Keep only the fills that can close: after the last pass, every front of a fill that is
   * farther than 2 x ReachFactor x h from the data across its hole (the widest gap the reach
   * closes) is taken back to the data, row by row (docs/ALGORITHM.md, "Fronts that cannot
   * close"). On (the default), the fill past a rounded edge onto a face that no view saw (a mug's
   * base, the underside of a chair seat, boxes on a floor), which lands 1-3 % of the diagonal off
   * that face, goes, and so do the partial fills of bands wider than that gap, which are mostly
   * right: the choice of no surface that the data do not bound over completeness. Off, every
   * front stays where the passes left it. In Augmented mode the inserted points whose nearest
   * particle was taken back go too. It does nothing where nothing is filled (EnableRepulsion off
   * or RepulsionIterations 0) or where the reach is unbounded (ReachFactor 0).
   */
  vtkSetMacro(OnlyClosingFills, vtkTypeBool);
  vtkGetMacro(OnlyClosingFills, vtkTypeBool);
  vtkBooleanMacro(OnlyClosingFills, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Spacing of the consolidated output (world units); 0 = automatic: the particles' mean
   * nearest-neighbour spacing x sqrt(particles / cleaned input points), the spacing at which the
   * particles' surface holds as many points as the cleaned input (the refinement goes in steps of
   * sqrt 3, so the output ends with one to three times as many). Default 0.
   */
  vtkSetClampMacro(TargetSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TargetSpacing, double);
  ///@}

  ///@{
  /**
   * Maximum number of passes (default 10, range [1, 100]) and the stop rule: a pass that merges
   * fewer than StopFraction x |particles| points, or none, is the last (default 0.005, range
   * [0, 1]).
   */
  vtkSetClampMacro(MaximumNumberOfIterations, int, 1, 100);
  vtkGetMacro(MaximumNumberOfIterations, int);
  vtkSetClampMacro(StopFraction, double, 0.0, 1.0);
  vtkGetMacro(StopFraction, double);
  ///@}

  ///@{
  /**
   * Name of an input point array whose nonzero entries mark points that never move (see the
   * class description). Default none.
   */
  vtkSetStringMacro(FrozenArrayName);
  vtkGetStringMacro(FrozenArrayName);
  ///@}

  ///@{
  /**
   * Seed of the particle draw. Default 1.
   */
  vtkSetClampMacro(RandomSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /**
   * Results of the last update: the particle fraction, h and Lavg, the target spacing used, the
   * passes run, the particles and input points removed as outliers, the points merged (less, in
   * Augmented mode, those that went with the fronts taken back), the
   * far particles moved onto the wide quadric after the last pass, and the fraction of the
   * first pass's particles that lie on curves or in scattered volumes rather than on a surface
   * (past 0.2 the run warns: the input looks like no surface there), and the number of
   * distinct sensor positions that kept the fills off what the sensors saw (0: the input has no
   * usable SensorPosition array), the particles taken back from fronts that cannot close
   * (OnlyClosingFills; 0 when it is off), and the rim particles moved back to the data's edge.
   */
  vtkGetMacro(ComputedParticleFraction, double);
  vtkGetMacro(ComputedSupportRadius, double);
  vtkGetMacro(ComputedAverageSpacing, double);
  vtkGetMacro(ComputedTargetSpacing, double);
  vtkGetMacro(NumberOfIterationsRun, int);
  vtkGetMacro(NumberOfOutlierParticles, vtkIdType);
  vtkGetMacro(NumberOfOutlierPoints, vtkIdType);
  vtkGetMacro(NumberOfMergedPoints, vtkIdType);
  vtkGetMacro(NumberOfProjectedParticles, vtkIdType);
  vtkGetMacro(NonSurfaceFraction, double);
  vtkGetMacro(NumberOfSensors, int);
  vtkGetMacro(NumberOfOpenFrontParticles, vtkIdType);
  vtkGetMacro(NumberOfRimParticles, vtkIdType);
  ///@}

protected:
  vtkIterativeConsolidation();
  ~vtkIterativeConsolidation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int OutputMode = CONSOLIDATED;
  double ParticleFraction = 0.0;
  double RepulsionMu = 0.45;
  double SupportRadius = 0.0;
  int WLOPIterations = 20;
  int RepulsionIterations = 40;
  vtkTypeBool EnableOutlierRemoval = true;
  vtkTypeBool EnableRepulsion = true;
  double WakeFactor = 2.0;
  double ReachFactor = 1.5;
  vtkTypeBool OnlyClosingFills = true;
  double TargetSpacing = 0.0;
  int MaximumNumberOfIterations = 10;
  double StopFraction = 0.005;
  char* FrozenArrayName = nullptr;
  int RandomSeed = 1;

  double ComputedParticleFraction = 0.0;
  double ComputedSupportRadius = 0.0;
  double ComputedAverageSpacing = 0.0;
  double ComputedTargetSpacing = 0.0;
  int NumberOfIterationsRun = 0;
  vtkIdType NumberOfOutlierParticles = 0;
  vtkIdType NumberOfOutlierPoints = 0;
  vtkIdType NumberOfMergedPoints = 0;
  vtkIdType NumberOfProjectedParticles = 0;
  double NonSurfaceFraction = 0.0;
  int NumberOfSensors = 0;
  vtkIdType NumberOfOpenFrontParticles = 0;
  vtkIdType NumberOfRimParticles = 0;

private:
  vtkIterativeConsolidation(const vtkIterativeConsolidation&) = delete;
  void operator=(const vtkIterativeConsolidation&) = delete;
};

#endif
