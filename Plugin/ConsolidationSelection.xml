<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ConsolidationSelection" class="vtkConsolidationSelection" label="Consolidation Selection">
      <Documentation short_help="Drop points far from samples, or merge samples where points are missing.">
        The two selection rules of Liu, Chan and Wang (2012) between points P (Input) and samples Q
        (Samples). Remove Far (Section IV-B): P without every point farther than Radius from all
        samples, e.g. the scan without what lies far from cleaned particles. Merge New (Section IV-D):
        P followed by every sample with no point of P within max(Factor x L_pnt,
        Minimum Merge Distance), L_pnt being the mean nearest-neighbour distance of P; merged points
        get Inserted = 1 and Iteration. The output has vertex cells. Deterministic for any number of
        threads.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>The points P.</Documentation>
      </InputProperty>
      <InputProperty name="Samples" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>The samples Q (e.g. cleaned particles, or up-sampled points).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Remove Far"/>
          <Entry value="1" text="Merge New"/>
        </EnumerationDomain>
        <Documentation>Remove Far: keep the points near the samples. Merge New: add the samples where P has no point.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e100"/>
        <Documentation>Remove Far: the largest distance from a kept point to its nearest sample (world units); 0 = automatic, twice the mean distance of a sample to its nearest other sample.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Factor" command="SetFactor" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Merge New: a sample is merged when no point lies within Factor x L_pnt (the paper's L_pnt / 2).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumMergeDistance" command="SetMinimumMergeDistance" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1e100"/>
        <Documentation>
          Merge New: a sample is never merged within this distance of a point (world units). On a noisy
          scan set it about the noise level, or nearly every denoised sample is merged. 0 = the paper's
          rule alone.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="Iteration" command="SetIteration" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Merge New: the value of the Iteration array on the merged points.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="1"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="ComputedRadius" command="GetComputedRadius" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>The radius Remove Far used.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ComputedSpacing" command="GetComputedSpacing" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>The L_pnt Merge New measured.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Merge New">
        <Property name="Factor"/>
        <Property name="MinimumMergeDistance"/>
        <Property name="Iteration"/>
      </PropertyGroup>
      <OutputPort name="Selected" index="0"/>
      <Hints>
        <ShowInMenu category="Point Cloud Consolidation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
