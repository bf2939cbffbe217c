<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="IterativeConsolidation" class="vtkIterativeConsolidation" label="Iterative Consolidation">
      <Documentation short_help="Consolidate a raw scan: denoised, outlier-free, uniform, holes filled, with normals."
        long_help="The whole point-cloud consolidation of Liu, Chan and Wang (2012), iterated until no hole is left to fill.">
        Runs the method of Liu, Chan and Wang (2012) on a raw point cloud, pass after pass: particles
        drawn from the input are relaxed by WLOP, outliers are removed by a mean-shift test (first
        pass), the particles get consistently oriented normals, the particles at the border of a hole
        are pushed into it along the algebraic point set surface (repulsion), new points are
        up-sampled on the surface and those that fall where the scan has no point are merged into it.
        It stops when a pass merges almost nothing or after Maximum Number Of Iterations passes. Then
        the particles the passes carried farther than h/2 from the scan move onto a quadric fitted
        over 4h to the scanned sides around them, which keeps a filled band on the true surface.

        Output "Consolidated" (Output Mode Consolidated): denoised, uniform, outlier-free points with
        Normals (active, for Point Gaussian or Glyph representations), Inserted (0 particle, 1 refined
        point) and Iteration; Output Mode Augmented instead gives the input's inliers untouched plus the
        merged points. Output "Particles": the final particles with Normals, Alive and Frozen. Both
        carry vertex cells and render as points at once. The field data of the first output hold per-pass
        counts and timings (PassMerged, PassInserted, PassSeconds, ...).

        Every length is automatic unless set (0), derived from the data; the values used are reported by
        the read-only properties Computed... after an update. Deterministic: the same input and seed
        give the same output for any number of threads.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" optional="1"/>
        <Documentation>The raw scan: any point set (cells are ignored), at least 50 points.</Documentation>
      </InputProperty>

      <IntVectorProperty name="OutputMode" command="SetOutputMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Consolidated"/>
          <Entry value="1" text="Augmented"/>
        </EnumerationDomain>
        <Documentation>
          Consolidated: the final particles up-sampled to Target Spacing (denoised, uniform). Augmented:
          the input's own inlier points, unmoved and with their point data, plus the points merged into
          the holes (Inserted = 1); use it to keep the measured points as they are.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="TargetSpacing" command="SetTargetSpacing" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Spacing of the Consolidated output in world units; 0 = automatic, the spacing at which the
          particles' surface holds as many points as the cleaned input (the refinement goes in steps
          of sqrt 3, so the output has one to three times as many points as the inliers). Larger
          gives fewer points. Used in Consolidated mode only.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="OutputMode" value="0"/>
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="EnableOutlierRemoval" command="SetEnableOutlierRemoval" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Drop isolated input points, run the mean-shift outlier test on the first pass's particles
          and drop the input points far from the clean ones. Turn off for a scan known to be clean
          (a little faster).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="EnableRepulsion" command="SetEnableRepulsion" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Run the repulsion that moves particles into the holes the scanner left. Off gives WLOP and
          up-sampling alone (the paper's Fig. 2, top row): denoised, but the holes stay.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MaximumNumberOfIterations" command="SetMaximumNumberOfIterations" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>
          Most passes to run. Each pass fills a band about one support radius wide around every hole;
          raise it for large holes, lower it for a quick look.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="FrozenArrayName" command="SetFrozenArrayName" number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array" none_string="">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          A point array of the input whose nonzero entries mark points that must never move (the paper's
          Fig. 12: thin features the repulsion would smear); the particles drawn from them stay put.
          Blank (the default) freezes nothing. Recipe: select the points in the render view, apply
          Extract Selection with Preserve Topology checked, apply Iterative Consolidation to that
          output and choose vtkInsidedness here: Extract Selection marks the selected points with 1
          and the others with 0 in that array.
        </Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>

      <DoubleVectorProperty name="ParticleFraction" command="SetParticleFraction" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Fraction of the input drawn as the first pass's particles; 0 = automatic, 2000 / number of
          points clamped to [0.05, 0.2] (the paper's 5 %, 20 % for small clouds). More particles keep
          finer detail and cost more time.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="RandomSeed" command="SetRandomSeed" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seed of the particle draw; the same seed gives the same output.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SupportRadius" command="SetSupportRadius" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Support radius h in world units, used by every stage of every pass; 0 = automatic, 2.25 x the
          mean distance Lavg of a first-pass particle to its 20 nearest particles. Larger smooths more
          and fills faster; smaller keeps sharper detail.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RepulsionMu" command="SetRepulsionMu" number_of_elements="1" default_values="0.45" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.49"/>
        <Documentation>
          Weight mu of the repulsion term of WLOP and of the repulsion operator, in [0, 0.5); the
          paper's 0.45. Lower lets the particles follow the input more closely but spread less evenly.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="WLOPIterations" command="SetWLOPIterations" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>WLOP iterations of the first pass (the particles of later passes are not relaxed again).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RepulsionIterations" command="SetRepulsionIterations" number_of_elements="1" default_values="40" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>
          Repulsion iterations per pass; 40 moves a hole's border by about 1.5 to 2 particle spacings,
          which the pass's up-sampling can fill. More fills faster per pass at a higher cost.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="EnableRepulsion" value="1"/>
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="StopFraction" command="SetStopFraction" number_of_elements="1" default_values="0.005" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          A pass that merges fewer than this fraction of the number of particles is the last; a pass
          that merges nothing always is. 0 stops only then (or after Maximum Number Of Iterations).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="WakeFactor" command="SetWakeFactor" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>
          In passes after the first, the particles within this multiple of the support radius of a
          point merged in the pass before move again, so the front of each hole keeps advancing.
          0 moves only the particles drawn from merged points. Lower it on thin features (tubes
          thinner than about twice the support radius), where a wide wake carries the front off
          the surface.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ReachFactor" command="SetReachFactor" number_of_elements="1" default_values="1.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>
          How far the hole filling may reach, as a multiple of the support radius: a particle the
          repulsion carries, or a point merged, stays within this distance of a scanned point, so
          holes up to about twice this distance wide fill. Raise it for wider holes on a closed
          surface; 0 sets no bound. An open border (a scanned sheet's edge, a thin part's rim)
          does not grow with it: the surface grows off the data only where the data surround it.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="OnlyClosingFills" command="SetOnlyClosingFills" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Keep only the fills that can close (on by default). After the last pass, every front
          of a fill that is farther than twice Reach Factor x h from the data across its hole
          (the widest gap the reach closes) is taken back to the data: the fill past a rounded
          edge onto a face that no view saw (a mug's base, the underside of a chair seat, boxes
          on a floor), which lands 1-3 % of the diagonal off that face, and the partial fills of
          wider bands, which are mostly right. Off, every front stays where the passes left it.
          With Reach Factor 0 (no bound) it does nothing.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="EnableRepulsion" value="1"/>
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="ComputedParticleFraction" command="GetComputedParticleFraction" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>The particle fraction the last update used.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ComputedSupportRadius" command="GetComputedSupportRadius" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>The support radius h the last update used (world units).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ComputedAverageSpacing" command="GetComputedAverageSpacing" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Lavg of the first pass's particles (world units).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ComputedTargetSpacing" command="GetComputedTargetSpacing" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>The spacing of the Consolidated output the last update used (world units).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfIterationsRun" command="GetNumberOfIterationsRun" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>The number of passes the last update ran.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="NumberOfOutlierPoints" command="GetNumberOfOutlierPoints" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Input points the last update removed as outliers.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="NumberOfMergedPoints" command="GetNumberOfMergedPoints" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Points the last update merged into the holes, over all passes.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="NumberOfProjectedParticles" command="GetNumberOfProjectedParticles" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>
          Particles the last update moved, after its last pass, from where the passes had extrapolated
          them (farther than h/2 from the scan) onto the quadric fitted over 4h to the scanned sides
          around them (with Enable Repulsion), where they were off it by more than twice its misfit
          to those sides and by at most h.
        </Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="NonSurfaceFraction" command="GetNonSurfaceFraction" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>
          Fraction of the first pass's particles that lie on curves (or strands thinner than h) or in
          scattered volumes (vegetation, noise) rather than on a surface. Above 0.2 the filter warns,
          and the particles in the regions on no surface come out as they are, marked NoSurface = 1,
          instead of being made into sheets.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSensors" command="GetNumberOfSensors" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>
          Distinct sensor positions of the input's point array SensorPosition (the position of the
          sensor that measured each point, as Virtual Scanner writes it) that the last update used:
          no surface is grown where a sensor would have seen it (facing it within 60 degrees, with
          nothing scanned between them). 0 when the input has no such array, or more than 64
          distinct positions.
        </Documentation>
      </IntVectorProperty>

      <IdTypeVectorProperty name="NumberOfOpenFrontParticles" command="GetNumberOfOpenFrontParticles" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>
          Particles the last update took back from the fronts of fills that cannot close (with Only
          Closing Fills; 0 without it).
        </Documentation>
      </IdTypeVectorProperty>

      <IdTypeVectorProperty name="NumberOfRimParticles" command="GetNumberOfRimParticles" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>
          Particles the last update moved back to where the data end: those on a free rim (the
          border of a scanned sheet, the rim of a hole left open) that the repulsion had pushed
          past the last scanned points.
        </Documentation>
      </IdTypeVectorProperty>

      <PropertyGroup label="Output">
        <Property name="OutputMode"/>
        <Property name="TargetSpacing"/>
      </PropertyGroup>
      <PropertyGroup label="Stages">
        <Property name="EnableOutlierRemoval"/>
        <Property name="EnableRepulsion"/>
        <Property name="OnlyClosingFills"/>
        <Property name="MaximumNumberOfIterations"/>
      </PropertyGroup>
      <PropertyGroup label="Frozen points">
        <Property name="FrozenArrayName"/>
      </PropertyGroup>
      <PropertyGroup label="Particles and lengths" panel_visibility="advanced">
        <Property name="ParticleFraction"/>
        <Property name="RandomSeed"/>
        <Property name="SupportRadius"/>
        <Property name="RepulsionMu"/>
      </PropertyGroup>
      <PropertyGroup label="Iterations" panel_visibility="advanced">
        <Property name="WLOPIterations"/>
        <Property name="RepulsionIterations"/>
        <Property name="StopFraction"/>
        <Property name="WakeFactor"/>
        <Property name="ReachFactor"/>
      </PropertyGroup>

      <OutputPort name="Consolidated" index="0"/>
      <OutputPort name="Particles" index="1"/>
      <Hints>
        <ShowInMenu category="Point Cloud Consolidation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
