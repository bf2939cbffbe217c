<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="InterpolatoryUpsampling" class="vtkInterpolatoryUpsampling" label="Interpolatory Upsampling">
      <Documentation short_help="Insert points on the smooth surface through oriented particles (IV-D).">
        The up-sampling of Liu, Chan and Wang (2012), Section IV-D, after Guennebaud, Barthe and Paulin
        (2005): every centre takes a one-ring of neighbours in its tangent plane, each triangle of the
        ring proposes the centre of its curved PN triangle, and proposals farther than Minimum Spacing
        from every point are inserted, round after round, farthest first (the largest gaps fill
        first). Input: particles with unit Normals, optionally Alive. Output: the new points (or the
        particles followed by them with Output Union) with Normals, Inserted, Iteration and vertex
        cells. Deterministic for any number of threads.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_normals" attribute_type="point" number_of_components="3"/>
        <Documentation>Oriented particles: active point normals or an array named Normals.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="TargetSpacing" command="SetTargetSpacing" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Triangles whose mean edge is at most this are not refined (world units); 0 = no target, refine
          until nothing more fits at Minimum Spacing. Set it for a dense output of a known spacing.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OutputUnion" command="SetOutputUnion" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Output the particles followed by the new points; off outputs the new points only.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CentersMode" command="SetCentersMode" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="All"/>
          <Entry value="1" text="Alive Only"/>
        </EnumerationDomain>
        <Documentation>
          Which particles start the refinement: all, or only those whose Alive value is nonzero (the
          paper's adaptive strategy; the others still serve as one-ring neighbours).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SupportRadius" command="SetSupportRadius" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>One-ring neighbours farther than h are ignored (world units); 0 = automatic, 2 Lavg.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumSpacing" command="SetMinimumSpacing" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>No point is inserted closer than this to another (world units); 0 = automatic, h/3, or min(h/3, Target Spacing/2).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfNeighbors" command="SetNumberOfNeighbors" number_of_elements="1" default_values="12" panel_visibility="advanced">
        <IntRangeDomain name="range" min="3" max="64"/>
        <Documentation>Nearest points a one-ring is chosen from.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumNumberOfRounds" command="SetMaximumNumberOfRounds" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Most refinement rounds (0 inserts nothing); each divides a regular spacing by sqrt(3).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumNumberOfInsertedPoints" command="SetMaximumNumberOfInsertedPoints" number_of_elements="1" default_values="10000000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Stop (with a warning) after inserting this many points: a guard against a tiny Minimum Spacing.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Iteration" command="SetIteration" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Value written to the Iteration array of the new points.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ComputedSupportRadius" command="GetComputedSupportRadius" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>The support radius h the last update used.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ComputedMinimumSpacing" command="GetComputedMinimumSpacing" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>The minimum spacing the last update used.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="NumberOfInsertedPoints" command="GetNumberOfInsertedPoints" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Points the last update inserted.</Documentation>
      </IdTypeVectorProperty>
      <PropertyGroup label="Refinement" panel_visibility="advanced">
        <Property name="CentersMode"/>
        <Property name="SupportRadius"/>
        <Property name="MinimumSpacing"/>
        <Property name="NumberOfNeighbors"/>
        <Property name="MaximumNumberOfRounds"/>
        <Property name="MaximumNumberOfInsertedPoints"/>
        <Property name="Iteration"/>
      </PropertyGroup>
      <OutputPort name="Upsampled" index="0"/>
      <Hints>
        <ShowInMenu category="Point Cloud Consolidation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
