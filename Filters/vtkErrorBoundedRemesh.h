// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkErrorBoundedRemesh
 * @brief   remesh a triangle surface so that every angle is at least a minimum while the two-sided
 *          Hausdorff distance to the input stays below a bound
 *
 * vtkErrorBoundedRemesh implements "Error-bounded surface remeshing with minimal angle elimination"
 * (K. Hu, D.-M. Yan, B. Benes et al., SIGGRAPH 2016 poster; TVCG 2017). Small angles are put in a
 * dynamic priority queue, smallest first, and removed by local operators (edge collapse, vertex
 * relocation, edge flip, and a split of the local longest edge found by the longest-side propagation
 * path). An operator is applied only when it keeps the topology, flips no face, does not make the local
 * minimum angle worse and keeps the error within the bound. Regions with bad triangles are changed;
 * besides, an optional fidelity-only simplification before, and a coarsening after the angle pass,
 * remove vertices that the bound and the angle do not need, and an optional relocation pass at the end
 * raises angles (see InitialSimplification, Coarsening, FinalRelocation).
 *
 * The bound is certified, not sampled: the distance to a triangle is convex, so over a triangle its
 * maximum is reached at a corner; both directions of the Hausdorff distance are bounded that way with
 * longest-edge refinement where needed, against a vtkStaticCellLocator built once on the input. An
 * operator whose result cannot be certified within the bound (0.999 of it, a margin for rounding) is
 * not applied, nor one that would make the surface cross or touch itself. (PLY and STL files store
 * 32-bit floats; their rounding can make two sheets closer than 6e-8 of the coordinates cross in the
 * written file. VTK's XML and legacy formats keep doubles.)
 *
 * Input: vtkPolyData, whatever a scanner, a CAD exporter or a simulation produced. What happens to
 * each kind of bad input (docs/ROBUSTNESS.md lists the test of each):
 *  - Triangles are used as they are; quads, polygons and triangle strips are triangulated; vertex
 *    and line cells are dropped with a warning (they are not surface; with CreasesFromInputLines
 *    line cells mark creases instead), and so are polygon and strip cells with fewer than three
 *    points; the point ids of dropped cells are not read (a bad id there is no error).
 *  - Points with identical coordinates are welded into one (WeldDuplicatePoints, on by default), so
 *    a triangle soup (an STL read without merging, every triangle with its own points) is remeshed
 *    as the surface it describes. Only exact duplicates are merged; the count is the field value
 *    `WeldedPoints`.
 *  - Triangles that repeat a point (also after welding) have no area and are dropped with a warning;
 *    a triangle with the same three points as an earlier one (either orientation) is dropped with a
 *    warning. Zero-area triangles with three distinct points (collinear, or coincident points kept
 *    apart by WeldDuplicatePoints off) are kept: they are bad triangles the angle pass removes.
 *  - Non-manifold surfaces (an edge shared by more than two triangles, or the triangles around a
 *    point forming more than one fan) are remeshed: the surface is cut there into manifold sheets,
 *    the cut edges and their points stay as they are, the sheets are remeshed around them and glued
 *    back, so the output has exactly the input's non-manifold edges and points (field data
 *    `NonManifoldEdges`, `NonManifoldPoints`) and a warning gives their numbers. Triangles with all
 *    their corners on cuts cannot change: where one is below MinimumAngle it stays so (its
 *    `MinimumAngle` cell value shows it). RefuseNonManifoldInput on makes such input an error naming
 *    how many edges or points are at fault and one example (an edge by its two point ids, or a
 *    point id; and, if points were welded, how to keep them apart).
 *  - Cell arrays whose offsets do not rise from 0 to their connectivity's size (a corrupt file
 *    read by a reader that did not notice) are an error.
 *  - More than VTK_INT_MAX points, or polygons and strips making more than VTK_INT_MAX triangles,
 *    are an error (the core indexes with int).
 *  - Points used by the surface must have finite coordinates: NaN or infinite ones are an error that
 *    names how many and one example. Points no cell uses (isolated vertices) are ignored, NaN or
 *    not, and are not in the output; they do not count in the bounding box.
 *  - Inconsistently oriented faces are re-oriented, with a warning, to the orientation most faces
 *    of their component have; a non-orientable surface (a Klein bottle) is cut along a seam that
 *    stays fixed.
 *  - An empty input (or one without surface cells) gives an empty output without error; a surface
 *    whose points all coincide is an error (with welding on it is dropped as repeating a point).
 *  - Far-off or tiny surfaces: the core works in coordinates relative to the centre of the
 *    surface's bounding box (added back on output), on each axis where the surface's coordinates
 *    are within a factor two of each other (there the subtraction is exact, so points the core does
 *    not move come back bit for bit; on the other axes no shift is needed), and has no absolute
 *    tolerances, so a translated
 *    or uniformly scaled input gives the correspondingly transformed output: bit for bit when the
 *    scale is a power of two and the translation zero; otherwise the guarantees hold on the
 *    transformed run and its output is close to the transformed output (docs/ROBUSTNESS.md says
 *    what is tested: within twice the bound, vertex count within 5%).
 *  - A MinimumAngle or MaximumHausdorffDistance that is NaN, or an error bound that is not a
 *    positive finite distance (0, or relative and overflowing), is an error; the setters clamp to
 *    the documented ranges. A bound larger than the surface is accepted.
 *  - With MinimumAngle > 0, a mesh whose every angle is already at least MinimumAngle is returned
 *    as it is, since nothing needs to change: no simplification, no relocation; the points' coordinates
 *    bit for bit and the same triangles, as the cleaning above leaves them (exact duplicates welded,
 *    triangles repeating a point or another triangle dropped, faces re-oriented, points no triangle
 *    uses left out, so point ids may be renumbered). MinimumAngle 0, which every mesh meets, is no
 *    such shortcut: the simplification, the coarsening and the final relocation run as set.
 * The input data object is never modified.
 *
 * Output: the remeshed triangles (double precision points) with two cell arrays,
 * `MinimumAngle` (degrees, the smallest angle of the cell) and `ApproximationError` (a certified
 * upper bound of the distance from the cell to the input, world units), and field data summarising
 * the run: `MinimumAngleTarget`, `HausdorffDistanceBound` (world units), `AchievedMinimumAngle`,
 * `AchievedMaximumError` (certified, both directions), `InputMinimumAngle`, `InputVertices`,
 * `OutputVertices`, `WeldedPoints`, the operator counts `SimplificationCollapses`, `Collapses`,
 * `Relocations`, `Splits`, `Flips`, `CoarseningCollapses`, and `FacesBelowMinimumAngle`,
 * `ElapsedSeconds`, `Threads` (how many ran), `NonManifoldEdges` and `NonManifoldPoints` (of the
 * input, kept in the output), `FeatureEdges` and `OutputFeatureEdges` (the creases of the
 * feature-preserving mode, in the input and in the output).
 *
 * Second output (port 1): the crease lines of the feature-preserving mode (FeatureAngle), empty
 * with the mode off.
 *
 * With PassInputArrays (default on), the input's arrays are carried over: point data is interpolated
 * at each output vertex's closest point on the input (linear on the input triangle there), cell data
 * is copied from the input cell closest to each output cell's centroid (a polygon or strip is one
 * cell, even though it was triangulated), field data is copied. Point arrays that cannot be
 * interpolated (strings and other non-numeric arrays), arrays whose length does not match the points
 * or cells, ghost arrays, attributes VTK does not interpolate or copy (global ids), and, of several
 * arrays with one name, all but the first that can be carried are not carried and are named in one warning (an unnamed
 * array by its index; unnamed arrays are carried otherwise). Where an input array has the name of one of the filter's own
 * output arrays (cell or field data), the filter's own wins, with a warning.
 *
 * Aborting (SetAbortExecute from a progress observer, or ParaView's abort button) stops the run at
 * the next check (milliseconds), and the output is the valid mesh reached so far: every operator
 * applied so far was certified, so it is 2-manifold, of the input's topology and within the bound;
 * its ApproximationError values are the certificates as they stood (not refined), the filter's
 * own arrays and summary are written and the input's field data copied, but the input's point and
 * cell data are not carried (that is a closest-point query per output point and cell), and
 * warnings say so. The flag is not cleared by the filter (nor, from
 * ParaView 5.11's VTK on, by the pipeline): clear it before the next run. With VTK 9.3 or later
 * the filter asks CheckAbort(), and VTK's executive then replaces the output of an aborted filter
 * by an empty one flagged ABORTED. A run that
 * hits MaximumNumberOfVertices or MaximumNumberOfIterations warns, naming the property, and returns
 * the valid mesh reached. Separate filter instances may run in parallel threads (on their own
 * inputs or on one shared input); they give the results of sequential runs bit for bit.
 *
 * @warning The minimum angle is a goal, the error bound is a guarantee. Where the angle cannot be
 * reached within the bound and the caps, the filter stops cleanly, warns, and the `MinimumAngle` array
 * shows the cells that fall short; GetReachedMinimumAngle() tells. It never ends below the smallest
 * angle the angle pass started from: where its splits would leave a smaller one (a tiny bound, with
 * which nothing else can be certified), the output is the mesh the pass started from (after the
 * simplification), with a warning.
 *
 * Parallel (MPI) pipelines, as in ParaView's pvserver or `mpiexec pvbatch`: where the controller
 * (SetController; by default the global one) has several processes, each holding a piece of the
 * surface, the pieces are gathered on process 0, welded there by identical coordinates (the copies
 * of the points on the seams between pieces; this happens whatever WeldDuplicatePoints says),
 * their ghost cells left out, and remeshed as the one surface they make. So the output is
 * watertight across the seams, has the whole input's topology, and its bound is relative to the
 * whole input's bounding box. Process 0's output is the whole remeshed surface; the other
 * processes' outputs are empty; the results of the run (the getters) are the same on every process.
 * The remeshing itself runs on process 0 only (on its NumberOfThreads): more processes do not make
 * it faster, and process 0 needs the memory of a serial run of the whole surface. Its piece request
 * is handled (CAN_HANDLE_PIECE_REQUEST): a pipeline may hand it any partition, overlapping pieces
 * included (triangles that come twice are dropped as repeated).
 *
 * @warning Interpolated point data is that of the input at the closest point: normals carried this
 * way describe the input, not the remeshed triangles, and are not renormalised.
 *
 * @sa vtkQuadricDecimation vtkStaticCellLocator vtkMeshQuality
 */
#ifndef vtkErrorBoundedRemesh_h
#define vtkErrorBoundedRemesh_h

#include "vtkErrorBoundedRemeshFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkMultiProcessController;

class VTKERRORBOUNDEDREMESHFILTERS_EXPORT vtkErrorBoundedRemesh : public vtkPolyDataAlgorithm
{
public:
  static vtkErrorBoundedRemesh* New();
  vtkTypeMacro(vtkErrorBoundedRemesh, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How MaximumHausdorffDistance is read.
  enum HausdorffDistanceModes
  {
    RELATIVE_TO_DIAGONAL = 0, ///< a fraction of the bounding-box diagonal of the surface's points (default)
    ABSOLUTE_DISTANCE = 1     ///< a distance in world units
  };

  ///@{
  /**
   * Minimal angle theta, in degrees: every angle of the output should be at least this. Default 30,
   * range [0, 59]. Values of 30 to 40 are reachable on most surfaces.
   */
  vtkSetClampMacro(MinimumAngle, double, 0.0, 59.0);
  vtkGetMacro(MinimumAngle, double);
  ///@}

  ///@{
  /**
   * Error bound delta on the two-sided Hausdorff distance between output and input, read according to
   * HausdorffDistanceMode: by default a fraction of the bounding-box diagonal of the surface's points
   * (those the triangles kept after cleaning use; isolated points ignored) (default 0.002, i.e.
   * 0.2%), else an absolute distance. Must be > 0; range [0, VTK_DOUBLE_MAX].
   */
  vtkSetClampMacro(MaximumHausdorffDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumHausdorffDistance, double);
  ///@}

  ///@{
  /**
   * RELATIVE_TO_DIAGONAL (0, default) or ABSOLUTE_DISTANCE (1): how MaximumHausdorffDistance is read.
   */
  vtkSetClampMacro(HausdorffDistanceMode, int, RELATIVE_TO_DIAGONAL, ABSOLUTE_DISTANCE);
  vtkGetMacro(HausdorffDistanceMode, int);
  void SetHausdorffDistanceModeToRelative() { this->SetHausdorffDistanceMode(RELATIVE_TO_DIAGONAL); }
  void SetHausdorffDistanceModeToAbsolute() { this->SetHausdorffDistanceMode(ABSOLUTE_DISTANCE); }
  ///@}

  ///@{
  /**
   * Run a fidelity-only simplification before the angle pass: shortest edges are collapsed while the
   * bound holds, which removes vertices the bound does not need (fewer output vertices, and the whole
   * surface changes). Off: no coarsening either (see Coarsening), and the final relocation
   * (FinalRelocation) keeps to the faces the angle pass changed, so the surface changes only around
   * bad triangles (on the benchmark's fandisk, every moved vertex is within two rings of a face
   * below the angle). Default on.
   */
  vtkSetMacro(InitialSimplification, bool);
  vtkGetMacro(InitialSimplification, bool);
  vtkBooleanMacro(InitialSimplification, bool);
  ///@}

  ///@{
  /**
   * Expert: smallest angle, in degrees, that a simplification collapse may create (unless the region
   * already had a smaller one); the coarsening keeps every angle above it too where MinimumAngle is
   * smaller. Default 10, range [0, 59].
   */
  vtkSetClampMacro(SimplificationAngleGuard, double, 0.0, 59.0);
  vtkGetMacro(SimplificationAngleGuard, double);
  ///@}

  ///@{
  /**
   * Weld points with identical coordinates before remeshing, so that a triangle soup (every
   * triangle with its own copies of its points, as an STL file read without merging) is one
   * surface. Only exact duplicates are merged. Turn off to keep coincident points apart (a crack
   * whose two sides share coordinates then stays open). Default on.
   */
  vtkSetMacro(WeldDuplicatePoints, bool);
  vtkGetMacro(WeldDuplicatePoints, bool);
  vtkBooleanMacro(WeldDuplicatePoints, bool);
  ///@}

  ///@{
  /**
   * Refuse non-manifold input (edges of more than two triangles, points whose triangles form more
   * than one fan) with an error, instead of remeshing it with the non-manifold edges and points
   * kept in place. Default off: such surfaces come from scanners, CAD exporters and marching cubes,
   * and are remeshed.
   */
  vtkSetMacro(RefuseNonManifoldInput, bool);
  vtkGetMacro(RefuseNonManifoldInput, bool);
  vtkBooleanMacro(RefuseNonManifoldInput, bool);
  ///@}

  ///@{
  /**
   * Carry the input's arrays to the output: point data interpolated at each output vertex's
   * closest point on the input, cell data copied from the input cell closest to each output cell's
   * centroid, field data copied. Arrays that cannot be carried are named in a warning. Off: the
   * output has only the filter's own arrays. Default on.
   */
  vtkSetMacro(PassInputArrays, bool);
  vtkGetMacro(PassInputArrays, bool);
  vtkBooleanMacro(PassInputArrays, bool);
  ///@}

  ///@{
  /** Allow edge flips in the angle pass and around new vertices. Default on. */
  vtkSetMacro(AllowFlips, bool);
  vtkGetMacro(AllowFlips, bool);
  vtkBooleanMacro(AllowFlips, bool);
  ///@}

  ///@{
  /**
   * Coarsen after the angle pass: collapse every edge, shortest first, whose collapse keeps each
   * angle of the new patch above max(MinimumAngle, SimplificationAngleGuard) within the bound. With
   * FinalRelocation on, a relocation pass follows and the coarsening runs a second time. It removes
   * vertices that the angle pass's splits and the simplification left and that neither the bound nor
   * the angle needs (on the benchmark meshes about 12% fewer output vertices at 30 degrees, 11% at 35 and
   * 4% at 40: docs/BENCHMARKS.md). Like the simplification it changes the whole
   * surface: it runs only when InitialSimplification is on. Default on.
   */
  vtkSetMacro(Coarsening, bool);
  vtkGetMacro(Coarsening, bool);
  vtkBooleanMacro(Coarsening, bool);
  ///@}

  ///@{
  /**
   * Relocate every vertex once more at the end when that raises its angles; with Coarsening, between
   * the two coarsenings, and after the second one where it changed the mesh. Without
   * InitialSimplification, only the vertices of the faces the angle pass changed. Default on.
   */
  vtkSetMacro(FinalRelocation, bool);
  vtkGetMacro(FinalRelocation, bool);
  vtkBooleanMacro(FinalRelocation, bool);
  ///@}

  ///@{
  /**
   * Expert: cap on the number of output vertices that splits may reach; 0 (default) means
   * 4 x (input vertices) + 1000. Range [0, VTK_INT_MAX].
   */
  vtkSetClampMacro(MaximumNumberOfVertices, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumNumberOfVertices, int);
  ///@}

  ///@{
  /**
   * Expert: cap on the iterations of the angle pass; 0 (default) means 50 x (input triangles) + 10000.
   * Range [0, VTK_ID_MAX].
   */
  vtkSetClampMacro(MaximumNumberOfIterations, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfIterations, vtkIdType);
  ///@}

  ///@{
  /**
   * Expert: deepest longest-edge bisection used to certify one triangle against the bound (at most
   * 2048 bisections per triangle whatever the depth). Deeper accepts more operators near the bound
   * but costs more. Default 24, range [0, 40].
   */
  vtkSetClampMacro(CertificationDepth, int, 0, 40);
  vtkGetMacro(CertificationDepth, int);
  ///@}

  ///@{
  /**
   * Expert: threads that certify each operator's bounds together (its new triangles, the input
   * triangles it touches, the self-intersection test) and that decide batches of the next edges
   * of the simplification and coarsening queues, of the next faces of the angle pass and of the
   * next vertices of the final relocation (the batches are the same on any number of threads); 0
   * (default) means what VTK's SMP tools are set to (vtkSMPTools::GetEstimatedNumberOfThreads(),
   * which follows VTK_SMP_MAX_THREADS and vtkSMPTools::Initialize()), and the processors the
   * process may run on (or VTK_SMP_MAX_THREADS) where the backend is the sequential one by default, as in Debian's
   * and ParaView 5.11's VTK; one thread where VTK_SMP_BACKEND_IN_USE=Sequential chooses it. A
   * larger number is capped at the processors the process may run on (the hardware threads, or
   * fewer where the process is bound to some: an MPI rank bound to one core runs one) and at 16 (more would only spin
   * against each other). The output and its arrays do not depend on it (the field data Threads
   * says how many ran). The locator is queried by one thread at a time; progress is reported from
   * the calling thread. Range [0, 16].
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 16);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Feature-preserving mode: edges of the input whose dihedral angle (the angle between the normals
   * of their two triangles, as vtkFeatureEdges' and vtkPolyDataNormals' FeatureAngle) is at least
   * this many degrees are creases, and so is the boundary. Crease points never move off their
   * place; corners (where three or more creases meet, where one ends or turns by more than
   * FeatureAngle) are never removed. A point inside a crease line may be removed by collapsing it
   * along the line, and a crease edge may be split at its midpoint, both only where the new crease
   * segments stay within MaximumHausdorffDistance of the input's crease line they stand for: the
   * two-sided Hausdorff distance between the input's and the output's crease lines is certified
   * like the surface's (with the same 0.999 margin). Crease edges are never flipped, so no crease is
   * lost. The rest of the surface is remeshed around them with the usual guarantees. The second
   * output port holds the crease lines (one line cell per crease edge, on the surface output's
   * points), and the field data `FeatureEdges` and `OutputFeatureEdges` count the input's and the
   * output's crease edges. Where two creases meet at an angle below MinimumAngle that angle stays,
   * and faces squeezed between creases closer than their length may stay below it (docs/BENCHMARKS.md
   * has the figures). 0 turns the mode off.
   *
   * Default 0 (off). The surface bound alone keeps creases within MaximumHausdorffDistance of their
   * place but lets them zigzag or round off inside that band, which a CAD user does not want; a
   * scan, though, has no creases, only noise, and any angle would freeze some of it, with more
   * faces and worse angles where nothing needs keeping. As the filter cannot tell which kind of
   * surface it is given, the mode stays off until asked for; for a CAD tessellation set 30 to 60
   * (45 is where vtkFeatureEdges' and the benchmark's creases are counted). Range [0, 180].
   */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * Creases marked by the user: when on, the input's line and polyline cells are not dropped but
   * say which edges are creases. Each segment of a line (two consecutive points) that is an edge of
   * the surface becomes a crease edge of the feature-preserving mode, with its guarantees (see
   * FeatureAngle), whether FeatureAngle is 0 (only the marked edges are creases) or not (both).
   * Corners are where three or more creases meet, where one ends, or where it turns by more than
   * FeatureAngle (45 degrees when FeatureAngle is 0). The lines name the surface's points by id;
   * with WeldDuplicatePoints on, a copy of a point with the same coordinates names it too, so the
   * output of vtkFeatureEdges or a hand-drawn selection appended to the surface
   * (vtkAppendPolyData) works as it is. A segment that is no edge of the surface is ignored, with a
   * warning that counts them; ids outside the input's points are an error. Default off: line cells
   * are dropped, with a warning.
   */
  vtkSetMacro(CreasesFromInputLines, bool);
  vtkGetMacro(CreasesFromInputLines, bool);
  vtkBooleanMacro(CreasesFromInputLines, bool);
  ///@}

  ///@{
  /** Results of the last run. */
  vtkGetMacro(AchievedMinimumAngle, double);
  vtkGetMacro(AchievedMaximumError, double);
  vtkGetMacro(AbsoluteErrorBound, double);
  vtkGetMacro(ReachedMinimumAngle, bool);
  ///@}

  ///@{
  /**
   * The processes whose pieces make the surface (see the class description). Default: the global
   * controller (vtkMultiProcessController::GetGlobalController()), none in a serial program;
   * nullptr or a single process: the input is remeshed as it is.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /// Names of the output arrays.
  static const char* MinimumAngleArrayName() { return "MinimumAngle"; }
  static const char* ApproximationErrorArrayName() { return "ApproximationError"; }

protected:
  vtkErrorBoundedRemesh();
  ~vtkErrorBoundedRemesh() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The serial run: remesh `input` (one whole surface) into `output`, set the results.
  int RemeshSurface(vtkPolyData* input, vtkPolyData* output, vtkPolyData* creases);
  /// The parallel run (vtkErrorBoundedRemeshPieces.cxx): gather `piece` of every process on
  /// process 0, remesh the whole there, share the results. Collective.
  int RemeshPieces(vtkPolyData* piece, vtkPolyData* output, vtkPolyData* creases);

  double MinimumAngle = 30.0;
  double MaximumHausdorffDistance = 0.002;
  int HausdorffDistanceMode = RELATIVE_TO_DIAGONAL;
  bool InitialSimplification = true;
  bool WeldDuplicatePoints = true;
  bool RefuseNonManifoldInput = false;
  bool PassInputArrays = true;
  double SimplificationAngleGuard = 10.0;
  bool AllowFlips = true;
  bool Coarsening = true;
  bool FinalRelocation = true;
  int MaximumNumberOfVertices = 0;
  vtkIdType MaximumNumberOfIterations = 0;
  int CertificationDepth = 24;
  int NumberOfThreads = 0;
  double FeatureAngle = 0.0;
  bool CreasesFromInputLines = false;

  double AchievedMinimumAngle = 0.0;
  double AchievedMaximumError = 0.0;
  double AbsoluteErrorBound = 0.0;
  bool ReachedMinimumAngle = false;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkErrorBoundedRemesh(const vtkErrorBoundedRemesh&) = delete;
  void operator=(const vtkErrorBoundedRemesh&) = delete;
};

#endif
