/**
 * @class   vtkMeanShiftOutlierRemoval
 * @brief   remove outliers by the mean-shift test of Liu, Chan and Wang (2012), Section IV-B
 *
 * Every point is moved NumberOfShifts times (b, all points together) to the mean of its
 * NumberOfNeighbors (k) nearest neighbours; the neighbours are found once, on the input points,
 * and the shifted positions of those same neighbours are averaged at each step. With Delta the
 * total shift of a point, d = |Delta - the mean Delta of its neighbours| (its shift relative to
 * its neighbourhood: on a curved patch or near an open boundary all points drift alike, and an
 * outlier near the surface moves no farther than that drift) and dbar = the median d of its
 * neighbours, a point is an outlier when d > ThresholdFactor (s) x dbar, or when its mean
 * distance to its neighbours exceeds s times the median of that over all points (a far cluster
 * of stray points shifts as a whole, but it is sparse), or when its distance from its
 * neighbours' least-squares plane exceeds s robust standard deviations of their own distances
 * (1.4826 x their median, at least a twentieth of the spacing): a WLOP particle drawn from an
 * outlier can stay a fraction of the spacing above the surface, where its shift is no larger
 * than the surface's own drift. Kernels/MeanShift.h has the formulas,
 * docs/ALGORITHM.md why this reading. Defaults b = 3, k = 20, s = 3 (the paper's). With fewer
 * than k + 1 points every point uses all the others; a single point, or points that all
 * coincide, are no outliers (every figure is 0).
 *
 * The outliers go to the second output when GenerateOutliers is on. Both outputs carry one
 * vertex cell per point and the input's point data. Bad input (a NaN, infinite or larger than
 * 1e100 coordinate) gives an error and empty outputs.
 *
 * @warning The neighbour search and every shift step run in parallel with vtkSMPTools; each
 * point's result is a function of the input alone, so the output is the same for any number of
 * threads. Many exactly coincident points (unless all of them coincide) make the neighbour
 * search slow: they share one locator bucket.
 *
 * @sa vtkStatisticalOutlierRemoval vtkRadiusOutlierRemoval vtkConsolidationSelection
 * vtkWLOPFilter
 */
#ifndef vtkMeanShiftOutlierRemoval_h
#define vtkMeanShiftOutlierRemoval_h

#include "PointCloudConsolidationModule.h" // For export macro
#include "vtkPointCloudFilter.h"

class POINTCLOUDCONSOLIDATION_EXPORT vtkMeanShiftOutlierRemoval : public vtkPointCloudFilter
{
public:
  static vtkMeanShiftOutlierRemoval* New();
  vtkTypeMacro(vtkMeanShiftOutlierRemoval, vtkPointCloudFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of nearest neighbours k whose mean each shift moves a point to (the point itself is
   * not one of them). Default 20, range [1, 256].
   */
  vtkSetClampMacro(NumberOfNeighbors, int, 1, 256);
  vtkGetMacro(NumberOfNeighbors, int);
  ///@}

  ///@{
  /**
   * Number of mean-shift steps b. Default 3, range [1, 100].
   */
  vtkSetClampMacro(NumberOfShifts, int, 1, 100);
  vtkGetMacro(NumberOfShifts, int);
  ///@}

  ///@{
  /**
   * Threshold factor s: a point is an outlier when its relative shift exceeds s times the
   * median of its neighbours', or its mean neighbour distance s times the median of all points'.
   * Default 3, range (0, 100] (a value at or below 0 is raised to 1e-6).
   */
  vtkSetClampMacro(ThresholdFactor, double, 1e-6, 100.0);
  vtkGetMacro(ThresholdFactor, double);
  ///@}

  /**
   * Number of points the last execution removed.
   */
  vtkGetMacro(NumberOfRemovedPoints, vtkIdType);

protected:
  vtkMeanShiftOutlierRemoval() = default;
  ~vtkMeanShiftOutlierRemoval() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int FilterPoints(vtkPointSet* input) override;

  int NumberOfNeighbors = 20;
  int NumberOfShifts = 3;
  double ThresholdFactor = 3.0;
  vtkIdType NumberOfRemovedPoints = 0;

private:
  vtkMeanShiftOutlierRemoval(const vtkMeanShiftOutlierRemoval&) = delete;
  void operator=(const vtkMeanShiftOutlierRemoval&) = delete;
};

#endif
