/**
 * @class   vtkConsolidationSelection
 * @brief   the two selection rules of Liu, Chan and Wang (2012): drop far points, merge new ones
 *
 * Input port 0 takes the points P, input port 1 the samples Q (both any vtkPointSet; cells are
 * ignored). Two modes:
 *
 * - RemoveFar (the paper's "simple selection" after the particles are cleaned, Section IV-B):
 *   the output is P without every p farther than the radius from all q (a p at exactly the
 *   radius stays), in P's order, with P's point data. The radius is Radius when set, else 2 x
 *   the mean distance of a q to its nearest other q (GetComputedRadius() reports the one used).
 * - MergeNew (the merge of Section IV-D): the output is P followed by every q that has no p
 *   within max(Factor x L_pnt, MinimumMergeDistance) (a q at exactly that distance is not
 *   merged), in Q's order; L_pnt is the mean nearest-neighbour distance of P
 *   (GetComputedSpacing()). Q is compared with P only,
 *   not with the other q. P's point data are copied; the merged points get zeros in them,
 *   except "Inserted" (unsigned char) = 1, "Iteration" (int) = Iteration, and Q's normals when
 *   both P and Q have active normals. P's points keep their own "Inserted" and "Iteration"
 *   values when P has those arrays, else get 0 and -1.
 *
 * The output has one vertex cell per point and double coordinates when P or Q has them (float
 * otherwise). Bad input (no P, an empty P, no Q, a NaN, infinite or larger than 1e100
 * coordinate, an automatic radius from fewer than 2 samples, an L_pnt from fewer than 2 points,
 * an "Inserted" or "Iteration" array with more than one component) gives an error and an empty
 * output. An empty Q is valid: RemoveFar with a set Radius then removes every point, MergeNew
 * merges nothing.
 *
 * @warning Every nearest-point query runs in parallel with vtkSMPTools and writes its result by
 * index; the sums run in point order, so the output is the same for any number of threads.
 *
 * @sa vtkMeanShiftOutlierRemoval vtkWLOPFilter
 */
#ifndef vtkConsolidationSelection_h
#define vtkConsolidationSelection_h

#include "PointCloudConsolidationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class POINTCLOUDCONSOLIDATION_EXPORT vtkConsolidationSelection : public vtkPolyDataAlgorithm
{
public:
  static vtkConsolidationSelection* New();
  vtkTypeMacro(vtkConsolidationSelection, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    REMOVE_FAR = 0,
    MERGE_NEW = 1
  };

  ///@{
  /**
   * What the filter does: REMOVE_FAR (0, the default) or MERGE_NEW (1).
   */
  vtkSetClampMacro(Mode, int, REMOVE_FAR, MERGE_NEW);
  vtkGetMacro(Mode, int);
  void SetModeToRemoveFar() { this->SetMode(REMOVE_FAR); }
  void SetModeToMergeNew() { this->SetMode(MERGE_NEW); }
  ///@}

  ///@{
  /**
   * RemoveFar: the largest distance from a kept p to its nearest q, in world units; 0 (the
   * default) = automatic, 2 x the mean distance of a q to its nearest other q. Range
   * [0, 1e100].
   */
  vtkSetClampMacro(Radius, double, 0.0, 1e100);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /**
   * MergeNew: a q is merged when no p lies within Factor x L_pnt of it. Default 0.5 (the
   * paper's L_pnt / 2), range [0, 100]. 0: MinimumMergeDistance alone, and L_pnt is not
   * measured (GetComputedSpacing() reports 0).
   */
  vtkSetClampMacro(Factor, double, 0.0, 100.0);
  vtkGetMacro(Factor, double);
  ///@}

  ///@{
  /**
   * MergeNew: a q is never merged within this distance of a p (world units), whatever
   * Factor x L_pnt is. On a noisy scan a denoised sample lies about the noise away from the
   * nearest noisy input point, which is more than L_pnt / 2: with the paper's rule alone nearly
   * every up-sampled point is merged, also where the scan has no hole (vtkIterativeConsolidation
   * sets h/3, the up-sampling spacing). Default 0 (the paper's rule), range [0, 1e100].
   */
  vtkSetClampMacro(MinimumMergeDistance, double, 0.0, 1e100);
  vtkGetMacro(MinimumMergeDistance, double);
  ///@}

  ///@{
  /**
   * MergeNew: the value of the "Iteration" array on the merged points. Default 0, range
   * [0, VTK_INT_MAX].
   */
  vtkSetClampMacro(Iteration, int, 0, VTK_INT_MAX);
  vtkGetMacro(Iteration, int);
  ///@}

  ///@{
  /**
   * Results of the last execution: the radius RemoveFar used, the L_pnt MergeNew measured (0
   * in the other mode and with Factor 0), the number of points of P removed and of Q merged.
   */
  vtkGetMacro(ComputedRadius, double);
  vtkGetMacro(ComputedSpacing, double);
  vtkGetMacro(NumberOfRemovedPoints, vtkIdType);
  vtkGetMacro(NumberOfMergedPoints, vtkIdType);
  ///@}

protected:
  vtkConsolidationSelection();
  ~vtkConsolidationSelection() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = REMOVE_FAR;
  double Radius = 0.0;
  double Factor = 0.5;
  double MinimumMergeDistance = 0.0;
  int Iteration = 0;
  double ComputedRadius = 0.0;
  double ComputedSpacing = 0.0;
  vtkIdType NumberOfRemovedPoints = 0;
  vtkIdType NumberOfMergedPoints = 0;

private:
  vtkConsolidationSelection(const vtkConsolidationSelection&) = delete;
  void operator=(const vtkConsolidationSelection&) = delete;

  int RemoveFar(vtkPointSet* p, vtkPointSet* q, vtkPolyData* output);
  int MergeNew(vtkPointSet* p, vtkPointSet* q, vtkPolyData* output);
};

#endif
