<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="VirtualScanner" class="vtkVirtualScanner" label="Virtual Scanner">
      <Documentation short_help="Scan a mesh like a real 3D scanner.">
        Turns a triangle mesh into a realistic raw scan: perspective views on a ring around the
        up axis (z by default) with real occlusion (each point is the first hit of a ray, so cavities and the gap
        between legs are missed), sparse or missing grazing surfaces, Gaussian depth noise,
        uniform and near-surface outliers. Output arrays: IsOutlier (0 surface, 1 uniform,
        2 near), ViewIndex, SensorPosition (the position of the camera that saw the point; Iterative
        Consolidation grows no surface where a camera would have seen it), and optionally
        TrueNormals. Deterministic for a seed.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The triangle mesh to scan.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfViews" command="SetNumberOfViews" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="360"/>
        <Documentation>Views on a ring around the up axis; 2 = front and back, like a body scanner.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Elevation" command="SetElevation" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="-89" max="89"/>
        <Documentation>Tilt of the ring of views in degrees.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TargetNumberOfPoints" command="SetTargetNumberOfPoints" number_of_elements="1" default_values="100000">
        <IntRangeDomain name="range" min="1" max="10000000"/>
        <Documentation>Surface points over all views (within a few percent).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DepthNoise" command="SetDepthNoise" number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="0.1"/>
        <Documentation>Gaussian noise along the ray, sigma as a fraction of the bounding-box diagonal.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OutlierFraction" command="SetOutlierFraction" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Uniform outliers in the bounding box, as a fraction of the number of surface points.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NearOutlierFraction" command="SetNearOutlierFraction" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Outliers scattered near the surface (the paper's Fig. 10), as a fraction of the number of surface points.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NearOutlierRange" command="SetNearOutlierRange" number_of_elements="1" default_values="0.02">
        <DoubleRangeDomain name="range" min="0" max="0.5"/>
        <Documentation>How far near outliers reach from the surface, as a fraction of the diagonal (they are displaced by 0.25 to 1 times this).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RandomSeed" command="SetRandomSeed" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seed of every random draw; the same seed gives the same scan at any thread count.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UpAxis" command="SetUpAxis" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="X"/>
          <Entry value="1" text="Y"/>
          <Entry value="2" text="Z"/>
        </EnumerationDomain>
        <Documentation>Axis the ring of views turns around.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CameraDistance" command="SetCameraDistance" number_of_elements="1" default_values="1.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.55" max="100"/>
        <Documentation>Distance of each camera from the bounding-box centre, as a fraction of the diagonal.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="IncidenceFalloff" command="SetIncidenceFalloff" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>A hit is kept with probability cos(incidence)^IncidenceFalloff (0 keeps all).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumIncidenceAngle" command="SetMaximumIncidenceAngle" number_of_elements="1" default_values="80" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="90"/>
        <Documentation>Hits seen more obliquely than this (degrees between ray and normal) are dropped.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GenerateTrueNormals" command="SetGenerateTrueNormals" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Add the true surface normal of each hit as the array TrueNormals (not set as active normals: a raw scan has none).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Scanner model" panel_visibility="advanced">
        <Property name="UpAxis"/>
        <Property name="CameraDistance"/>
        <Property name="IncidenceFalloff"/>
        <Property name="MaximumIncidenceAngle"/>
        <Property name="GenerateTrueNormals"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Point Cloud Consolidation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
