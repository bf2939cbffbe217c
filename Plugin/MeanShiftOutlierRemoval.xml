<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MeanShiftOutlierRemoval" class="vtkMeanShiftOutlierRemoval" label="Mean Shift Outlier Removal">
      <Documentation short_help="Remove outliers by a mean-shift test (Liu, Chan and Wang 2012, IV-B).">
        Moves every point Number Of Shifts times to the mean of its Number Of Neighbors nearest
        neighbours; a point is an outlier when its shift, relative to its neighbours' shifts, exceeds
        Threshold Factor times their median, when it stands more than Threshold Factor robust
        standard deviations off its neighbours' least-squares plane (a stray point hovering above
        the surface), or when its mean neighbour distance exceeds Threshold Factor times the median
        over all points (a far cluster of stray points). Inliers go to the
        first output, outliers to the second when Generate Outliers is on; both keep the input's point
        data and carry vertex cells. The paper's defaults (3 shifts, 20 neighbours, factor 3).
        Deterministic for any number of threads.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>The points to clean (cells are ignored).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="ThresholdFactor" command="SetThresholdFactor" number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0.000001" max="100"/>
        <Documentation>
          The factor s of the test. Lower removes more (also surface points on sharp features);
          higher keeps outliers that sit close to the surface.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfNeighbors" command="SetNumberOfNeighbors" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="256"/>
        <Documentation>
          Nearest neighbours k whose mean a shift moves a point to. Raise it when outliers come in
          clusters larger than k.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfShifts" command="SetNumberOfShifts" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>Mean-shift steps b; more steps separate outliers further but also drift the surface.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateOutliers" command="SetGenerateOutliers" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Put the removed points on the second output (to see what was removed).</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="NumberOfRemovedPoints" command="GetNumberOfRemovedPoints" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Points the last update removed.</Documentation>
      </IdTypeVectorProperty>
      <PropertyGroup label="Mean shift" panel_visibility="advanced">
        <Property name="NumberOfNeighbors"/>
        <Property name="NumberOfShifts"/>
      </PropertyGroup>
      <OutputPort name="Inliers" index="0"/>
      <OutputPort name="Outliers" index="1"/>
      <Hints>
        <ShowInMenu category="Point Cloud Consolidation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
