<!--
  Server-manager XML of vtkErrorBoundedRemesh (Filters/vtkErrorBoundedRemesh.h).
  Every default and every range below mirrors the C++ header exactly (default values and
  vtkSetClampMacro ranges); Plugin/Testing/TestPropertiesMatchHeader.py checks that.
  Ranges whose upper end is VTK_DOUBLE_MAX / VTK_INT_MAX / VTK_ID_MAX are given with a min only:
  an open upper end is what those clamps mean, and a max of 1e308 would make the GUI show a useless slider.
-->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ErrorBoundedRemesh"
                 class="vtkErrorBoundedRemesh"
                 label="Error-Bounded Remesh">
      <Documentation
        short_help="Remesh a triangle surface so that every angle is at least a minimum while the Hausdorff distance to the input stays below a bound."
        long_help="Error-bounded surface remeshing with minimal angle elimination (Hu, Yan, Benes et al., TVCG 2017).">
        Small angles are put in a priority queue, smallest first, and removed by local operators
        (edge collapse, vertex relocation, edge flip, split of the local longest edge). An operator is
        applied only when it keeps the topology, flips no face, does not make the local minimum angle
        worse, and keeps the two-sided Hausdorff distance to the input within the bound; the bound is
        certified, not sampled. The minimum angle is a goal, the error bound is a guarantee.
        The input must be a 2-manifold polygonal surface (vtkPolyData); polygons and strips are
        triangulated, vertices and lines are dropped, points with identical coordinates are welded
        (a triangle soup works), triangles that repeat a point or another triangle are dropped, and
        points no cell uses are ignored; non-manifold input and NaN coordinates are errors that name
        an example. With Minimum Angle above 0, a mesh whose every angle is already at least Minimum
        Angle is returned as the cleaning above leaves it (no simplification, no relocation).
        The output has two cell arrays, MinimumAngle (degrees, smallest angle of the cell) and
        ApproximationError (certified upper bound of the distance from the cell to the input, world
        units), and field data summarising the run. Input point data is interpolated at the closest
        point on the input, cell data copied from the closest input cell, field data copied (Pass
        Input Arrays). Aborting leaves the valid mesh reached so far (without the input's point and
        cell arrays).
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          The triangle surface to remesh (vtkPolyData, 2-manifold).
        </Documentation>
      </InputProperty>

      <DoubleVectorProperty name="MinimumAngle"
                            label="Minimum Angle"
                            command="SetMinimumAngle"
                            number_of_elements="1"
                            default_values="30.0">
        <DoubleRangeDomain name="range" min="0.0" max="59.0"/>
        <Documentation>
          Minimal angle theta, in degrees: every angle of the output should be at least this.
          Default 30, range [0, 59]. Values of 30 to 40 are reachable on most surfaces. This is a goal:
          where it cannot be reached within the error bound, the filter stops cleanly and warns.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumHausdorffDistance"
                            label="Maximum Hausdorff Distance"
                            command="SetMaximumHausdorffDistance"
                            number_of_elements="1"
                            default_values="0.002">
        <DoubleRangeDomain name="range" min="0.0"/>
        <Documentation>
          Error bound delta on the two-sided Hausdorff distance between output and input, read
          according to Hausdorff Distance Mode: by default a fraction of the bounding-box diagonal
          of the surface's points (isolated points ignored) (default 0.002, i.e. 0.2%), else an
          absolute distance in world units.
          Must be greater than 0; range [0, VTK_DOUBLE_MAX].
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="HausdorffDistanceMode"
                         label="Hausdorff Distance Mode"
                         command="SetHausdorffDistanceMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Relative to bounding-box diagonal"/>
          <Entry value="1" text="Absolute distance"/>
        </EnumerationDomain>
        <Documentation>
          How Maximum Hausdorff Distance is read: relative to the bounding-box diagonal of the
          surface's points, isolated points ignored (0, default), or as an absolute distance in
          world units (1).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="InitialSimplification"
                         label="Initial Simplification"
                         command="SetInitialSimplification"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Run a fidelity-only simplification before the angle pass: shortest edges are collapsed while
          the bound holds, which removes vertices the bound does not need (fewer output vertices, and
          the whole surface changes). Off: no coarsening either, and the final relocation keeps to the
          faces the angle pass changed, so the surface changes only around bad triangles. Default on.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SimplificationAngleGuard"
                            label="Simplification Angle Guard"
                            command="SetSimplificationAngleGuard"
                            number_of_elements="1"
                            default_values="10.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="59.0"/>
        <Documentation>
          Expert: smallest angle, in degrees, that a simplification collapse may create (unless the
          region already had a smaller one); the coarsening keeps every angle above it too where
          Minimum Angle is smaller. Default 10, range [0, 59].
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="WeldDuplicatePoints"
                         label="Weld Duplicate Points"
                         command="SetWeldDuplicatePoints"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Weld points with identical coordinates before remeshing, so that a triangle soup (every
          triangle with its own copies of its points, as an STL file read without merging) is one
          surface. Only exact duplicates are merged. Turn off to keep coincident points apart (a crack
          whose two sides share coordinates then stays open). Default on.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RefuseNonManifoldInput"
                         label="Refuse Non-Manifold Input"
                         command="SetRefuseNonManifoldInput"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Refuse non-manifold input (edges of more than two triangles, points whose triangles form
          more than one fan) with an error. Off (the default): the surface is cut there into
          manifold sheets, the cuts stay fixed, and the output is glued back with exactly the input's
          non-manifold edges and points.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="PassInputArrays"
                         label="Pass Input Arrays"
                         command="SetPassInputArrays"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Carry the input's arrays to the output: point data interpolated at each output vertex's
          closest point on the input, cell data copied from the input cell closest to each output
          cell's centroid, field data copied. Arrays that cannot be carried (non-numeric point arrays,
          arrays of the wrong length, ghost arrays, global ids) are named in a warning; where an input
          array has the name of one of the filter's own, the filter's own wins. Off: the output has
          only the filter's own arrays. Default on.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="AllowFlips"
                         label="Allow Flips"
                         command="SetAllowFlips"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Allow edge flips in the angle pass and around new vertices. Default on.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Coarsening"
                         label="Coarsening"
                         command="SetCoarsening"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Coarsen after the angle pass: collapse every edge, shortest first, whose collapse keeps each
          angle of the new patch above max(Minimum Angle, Simplification Angle Guard) within the
          bound. With Final Relocation on, a relocation pass follows and the coarsening runs a second
          time. On the benchmark meshes: about 12% fewer output vertices at 30 degrees, 11% at 35 and
          4% at 40. It changes the whole surface, like the simplification, and runs
          only when Initial Simplification is on. Default on.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FinalRelocation"
                         label="Final Relocation"
                         command="SetFinalRelocation"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Relocate every vertex once more at the end when that raises its angles; with Coarsening,
          between the two coarsenings, and after the second one where it changed the mesh. Without
          Initial Simplification, only the vertices of faces the angle pass changed. Default on.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MaximumNumberOfVertices"
                         label="Maximum Number Of Vertices"
                         command="SetMaximumNumberOfVertices"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Expert: cap on the number of output vertices that splits may reach; 0 (default) means
          4 x (input vertices) + 1000. Range [0, VTK_INT_MAX].
        </Documentation>
      </IntVectorProperty>

      <IdTypeVectorProperty name="MaximumNumberOfIterations"
                            label="Maximum Number Of Iterations"
                            command="SetMaximumNumberOfIterations"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <Documentation>
          Expert: cap on the iterations of the angle pass; 0 (default) means
          50 x (input triangles) + 10000. Range [0, VTK_ID_MAX]; negative values are clamped to 0.
        </Documentation>
      </IdTypeVectorProperty>

      <IntVectorProperty name="CertificationDepth"
                         label="Certification Depth"
                         command="SetCertificationDepth"
                         number_of_elements="1"
                         default_values="24"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="40"/>
        <Documentation>
          Expert: deepest longest-edge bisection used to certify one triangle against the bound (at
          most 2048 bisections per triangle whatever the depth). Deeper accepts more operators near
          the bound but costs more. Default 24, range [0, 40].
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfThreads"
                         label="Number Of Threads"
                         command="SetNumberOfThreads"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="16"/>
        <Documentation>
          Expert: threads that certify each operator's bounds together (its new triangles, the
          input triangles it touches, the self-intersection test) and that decide batches of the
          next edges of the simplification and coarsening queues, of the next faces of the angle
          pass and of the next vertices of the final relocation (the batches are the same on any
          number of threads); 0 (default) means what VTK's SMP tools are set to, or the processors
          the process may run on (VTK_SMP_MAX_THREADS where set) under the sequential backend VTK
          has by default here; a larger number is capped at those processors (the hardware
          threads, or fewer where the process is bound to some, as an MPI rank is). The output and its arrays do not
          depend on it (the field data Threads says how many ran). The locator is queried by one
          thread at a time; progress is reported from the calling thread. Range [0, 16].
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="FeatureAngle"
                            label="Feature Angle"
                            command="SetFeatureAngle"
                            number_of_elements="1"
                            default_values="0.0">
        <DoubleRangeDomain name="range" min="0.0" max="180.0"/>
        <Documentation>
          Feature-preserving mode: edges whose two triangles meet at a dihedral angle of at least
          this many degrees are creases, and so is the boundary. Crease points never move off their
          place and corners are never removed; a crease changes only by removing a point inside it
          or splitting one of its edges, where the new crease segments stay within Maximum Hausdorff
          Distance of the input's crease (certified). The second output port holds the crease lines.
          0 turns the mode off. Default 0 (off: a scan has no creases, only noise that any angle would
          freeze); for CAD tessellations set 30 to 60. Range [0, 180].
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="CreasesFromInputLines"
                         label="Creases From Input Lines"
                         command="SetCreasesFromInputLines"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Creases marked by the user: the input's line and polyline cells are not dropped but mark
          creases. Each segment of a line that is an edge of the surface is kept as a crease of the
          feature-preserving mode, with its guarantees, whether Feature Angle is 0 (only the marked
          edges) or not (both). With Weld Duplicate Points on, the output of Feature Edges or a
          selection appended to the surface (Append Geometry) works as it is. Segments that are no
          edge of the surface are ignored, with a warning. Default off: line cells are dropped.
        </Documentation>
      </IntVectorProperty>

      <!-- Results of the last run (read-only). The same values are in the output's field data. -->
      <DoubleVectorProperty name="AchievedMinimumAngle"
                            command="GetAchievedMinimumAngle"
                            information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>
          Result: the smallest angle of the output, in degrees.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AchievedMaximumError"
                            command="GetAchievedMaximumError"
                            information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>
          Result: the certified two-sided Hausdorff bound of the output, world units: the larger of
          the certified bounds from the output to the input and from the input to the output.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AbsoluteErrorBound"
                            command="GetAbsoluteErrorBound"
                            information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>
          Result: the error bound of the last run in world units (Maximum Hausdorff Distance, scaled
          by the bounding-box diagonal of the surface's points in relative mode).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ReachedMinimumAngle"
                         command="GetReachedMinimumAngle"
                         information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>
          Result: 1 when every output angle is at least Minimum Angle, 0 when the filter stopped short.
        </Documentation>
      </IntVectorProperty>

      <OutputPort name="Remeshed Surface" index="0"/>
      <OutputPort name="Creases" index="1"/>
      <Hints>
        <ShowInMenu category="Mesh Processing"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
