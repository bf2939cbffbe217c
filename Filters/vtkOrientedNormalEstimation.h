/**
 * @class   vtkOrientedNormalEstimation
 * @brief   consistently oriented normals of a point cloud: PCA plus a minimum spanning tree
 *
 * vtkOrientedNormalEstimation estimates a unit normal at every input point and orients them all
 * alike, outward, which is what the paper's repulsion and up-sampling (Sections IV-C, IV-D) need
 * (the paper leaves the method to its refs. [1] and [5]; this is Hoppe et al.'s, with a
 * better edge rule for thin parts).
 *
 * 1. The normal of point i is the PCA normal (Kernels/PCANormal.h) of i and its
 *    NumberOfNeighbors nearest points, or, when Radius > 0, of the points within Radius of it.
 *    Where that neighbourhood spans both sides of a thin part (a plate thinner than the
 *    neighbourhood is wide), the two sides are separated and the normal is refitted to them
 *    (pcc::FitSheet). Each point is also projected along its normal onto its own side, near the
 *    plane of its 7 nearest neighbours, for step 2. With FitOrder QUADRIC_FIT, the normal of a
 *    one-sided neighbourhood is then refined to the gradient at the point of a height quadric
 *    (pcc::QuadricNormal): right at the open edge of a patch, where the PCA normal leans inward.
 * 2. OrientationMode MINIMUM_SPANNING_TREE (the default): a minimum spanning tree of the graph of
 *    the NumberOfNeighbors nearest neighbours (always this graph, also when Radius is set) carries
 *    the sign from point to point along the edges where it is least ambiguous, between the
 *    projected points; each connected component is then turned outward
 *    (Kernels/NormalOrientation.h explains the edge rule, which stays right across a thin plate
 *    where Hoppe's 1 - |n_i . n_j| fails, its weighting by the confidences, and the outward test,
 *    which follows from the divergence theorem). VIEWPOINT: every normal points towards Viewpoint
 *    (a scanner position). UNORIENTED: as computed (largest-magnitude component positive).
 * 3. FlipNormals reverses all of them.
 *
 * A point whose neighbourhood has no normal (fewer than 3 points within Radius, or coincident or
 * collinear neighbours) takes the oriented normal of its nearest neighbour that has one, with
 * confidence 0; (0, 0, 0) when no neighbour has one. Their number is reported.
 *
 * Output: the input (points shared, so double points stay double; cells kept, or one vertex cell
 * per point when the input has none; point data passed) with "Normals" (float[3], unit, the
 * active normals; an input array of that name is replaced) and "NormalConfidence" (float,
 * 1 - 3 lambda_0 / (lambda_0 + lambda_1 + lambda_2) of the PCA, or of the two sides' pooled
 * covariance: 1 on a plane, 0 for an isotropic blob or a point without a normal of its own).
 *
 * Bad input (fewer than 3 points, a NaN, infinite or larger than 1e100 coordinate, all points at
 * one place, no neighbourhood with a normal anywhere, e.g. points on a line, more than 2^32 - 1
 * points) gives an error and an empty output.
 *
 * Cost: O(N k log N) time and O(N k) memory (the neighbour graph in 32-bit ids).
 *
 * @warning The neighbour search and the PCA are threaded with vtkSMPTools, each point computed on
 * its own; the spanning tree is sequential. The output is the same bit for bit for any number of
 * threads.
 *
 * @sa vtkWLOPFilter vtkMeanShiftOutlierRemoval vtkPCANormalEstimation
 */
#ifndef vtkOrientedNormalEstimation_h
#define vtkOrientedNormalEstimation_h

#include "PointCloudConsolidationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class POINTCLOUDCONSOLIDATION_EXPORT vtkOrientedNormalEstimation : public vtkPolyDataAlgorithm
{
public:
  static vtkOrientedNormalEstimation* New();
  vtkTypeMacro(vtkOrientedNormalEstimation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OrientationModes
  {
    MINIMUM_SPANNING_TREE = 0,
    VIEWPOINT = 1,
    UNORIENTED = 2
  };

  enum FitOrders
  {
    PLANE_FIT = 1,
    QUADRIC_FIT = 2
  };

  ///@{
  /**
   * Number of nearest neighbours (besides the point itself) of the PCA and of the orientation
   * graph; fewer when the input has fewer points. Default 20, range [2, 256].
   */
  vtkSetClampMacro(NumberOfNeighbors, int, 2, 256);
  vtkGetMacro(NumberOfNeighbors, int);
  ///@}

  ///@{
  /**
   * Radius of the PCA neighbourhood in world units; 0 uses the NumberOfNeighbors nearest points
   * instead. The orientation graph is the nearest-neighbour graph either way. Default 0, range
   * [0, VTK_DOUBLE_MAX].
   */
  vtkSetClampMacro(Radius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /**
   * The surface fitted to a one-sided neighbourhood. PLANE_FIT: the PCA normal, the normal of the
   * best plane through the neighbourhood's centroid. QUADRIC_FIT: that normal refined to the
   * gradient, at the point itself, of a least-squares height quadric over the PCA plane
   * (pcc::QuadricNormal), which stays right at the open edge of a patch on a curved surface, where
   * all neighbours lie on one side and the PCA normal leans towards them; it needs at least 10
   * points and a neighbourhood that is not two-sided, and is noisier elsewhere (six coefficients
   * from the same points). Default PLANE_FIT; vtkIterativeConsolidation uses QUADRIC_FIT on its
   * particles.
   */
  vtkSetClampMacro(FitOrder, int, PLANE_FIT, QUADRIC_FIT);
  vtkGetMacro(FitOrder, int);
  void SetFitOrderToPlane() { this->SetFitOrder(PLANE_FIT); }
  void SetFitOrderToQuadric() { this->SetFitOrder(QUADRIC_FIT); }
  ///@}

  /**
   * Short name of a fit order: "plane", "quadric"; nullptr for any other value.
   */
  static const char* GetFitOrderName(int order);

  /**
   * Select the fit order by its short name (as GetFitOrderName() spells it, case-sensitive).
   * Returns false, leaving it unchanged, for an unknown or null name.
   */
  bool SetFitOrderByName(const char* name);

  ///@{
  /**
   * How the normals are oriented. Default MINIMUM_SPANNING_TREE; one of OrientationModes.
   */
  vtkSetClampMacro(OrientationMode, int, MINIMUM_SPANNING_TREE, UNORIENTED);
  vtkGetMacro(OrientationMode, int);
  void SetOrientationModeToMinimumSpanningTree()
  {
    this->SetOrientationMode(MINIMUM_SPANNING_TREE);
  }
  void SetOrientationModeToViewpoint() { this->SetOrientationMode(VIEWPOINT); }
  void SetOrientationModeToUnoriented() { this->SetOrientationMode(UNORIENTED); }
  ///@}

  /**
   * Short name of a mode: "mst", "viewpoint", "none"; nullptr for any other value.
   */
  static const char* GetOrientationModeName(int mode);

  /**
   * Select the mode by its short name (as GetOrientationModeName() spells it, case-sensitive).
   * Returns false, leaving the mode unchanged, for an unknown or null name.
   */
  bool SetOrientationModeByName(const char* name);

  ///@{
  /**
   * The point the normals face in VIEWPOINT mode (a normal at p is turned so that
   * n . (Viewpoint - p) >= 0). Default (0, 0, 0).
   */
  vtkSetVector3Macro(Viewpoint, double);
  vtkGetVector3Macro(Viewpoint, double);
  ///@}

  ///@{
  /**
   * Reverse every normal after orienting (inward instead of outward). Default off.
   */
  vtkSetMacro(FlipNormals, vtkTypeBool);
  vtkGetMacro(FlipNormals, vtkTypeBool);
  vtkBooleanMacro(FlipNormals, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Results of the last update: the number of neighbours used (NumberOfNeighbors, or fewer for a
   * small input), the points whose own neighbourhood gave no normal, the points projected onto one
   * side of a two-sided neighbourhood (a thin part), and, in MINIMUM_SPANNING_TREE mode, the
   * connected components of the graph and how many of them were open and flat (oriented along the
   * dominant axis of their normals rather than outward).
   */
  vtkGetMacro(ComputedNumberOfNeighbors, int);
  vtkGetMacro(NumberOfDegeneratePoints, vtkIdType);
  vtkGetMacro(NumberOfTwoSidedPoints, vtkIdType);
  vtkGetMacro(NumberOfComponents, vtkIdType);
  vtkGetMacro(NumberOfOpenComponents, vtkIdType);
  ///@}

protected:
  vtkOrientedNormalEstimation() = default;
  ~vtkOrientedNormalEstimation() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int NumberOfNeighbors = 20;
  double Radius = 0.0;
  int FitOrder = PLANE_FIT;
  int OrientationMode = MINIMUM_SPANNING_TREE;
  double Viewpoint[3] = { 0.0, 0.0, 0.0 };
  vtkTypeBool FlipNormals = false;

  int ComputedNumberOfNeighbors = 0;
  vtkIdType NumberOfDegeneratePoints = 0;
  vtkIdType NumberOfTwoSidedPoints = 0;
  vtkIdType NumberOfComponents = 0;
  vtkIdType NumberOfOpenComponents = 0;

private:
  vtkOrientedNormalEstimation(const vtkOrientedNormalEstimation&) = delete;
  void operator=(const vtkOrientedNormalEstimation&) = delete;
};

#endif
