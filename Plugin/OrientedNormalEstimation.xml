<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="OrientedNormalEstimation" class="vtkOrientedNormalEstimation" label="Oriented Normal Estimation">
      <Documentation short_help="Consistently oriented point normals: PCA plus a minimum spanning tree.">
        Estimates a unit normal at every point by PCA of its neighbourhood (refitted to one side where
        the neighbourhood spans both sides of a thin part) and orients them all alike: along a minimum
        spanning tree of the neighbour graph, each connected part then turned outward (Hoppe et al.,
        with an edge rule that stays right across thin plates), or towards a viewpoint. Output: the
        input with Normals (float[3], the active normals, ready for Point Gaussian or Glyph) and
        NormalConfidence (1 on a plane, 0 for an isotropic blob); vertex cells when the input has no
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
        <Documentation>The points (at least 3, not all on a line).</Documentation>
      </InputProperty>
      <IntVectorProperty name="FitOrder" command="SetFitOrder" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Plane (PCA)"/>
          <Entry value="2" text="Quadric"/>
        </EnumerationDomain>
        <Documentation>
          Plane (PCA): the normal of the best plane through the neighbourhood (the default). Quadric:
          that normal refined to the slope, at the point itself, of a least-squares height quadric
          over the plane; right at the open edge of a scanned patch on a curved surface, where all
          neighbours lie on one side and the PCA normal leans towards them, but noisier elsewhere.
          Iterative Consolidation uses Quadric on its particles.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OrientationMode" command="SetOrientationMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Minimum Spanning Tree"/>
          <Entry value="1" text="Viewpoint"/>
          <Entry value="2" text="Unoriented"/>
        </EnumerationDomain>
        <Documentation>
          Minimum Spanning Tree: consistent and outward on closed and open surfaces (the default).
          Viewpoint: every normal faces Viewpoint (a single scanner position). Unoriented: as PCA
          computes them (largest component positive), for comparison.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Viewpoint" command="SetViewpoint" number_of_elements="3" default_values="0 0 0">
        <DoubleRangeDomain name="range"/>
        <Documentation>The point the normals face in Viewpoint mode (e.g. the scanner's position).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="OrientationMode" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="FlipNormals" command="SetFlipNormals" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Reverse every normal after orienting (inward instead of outward).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfNeighbors" command="SetNumberOfNeighbors" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="2" max="256"/>
        <Documentation>
          Nearest neighbours of the PCA and of the orientation graph. More smooths noisy normals; fewer
          keeps thin or sharp parts apart.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Radius of the PCA neighbourhood in world units; 0 uses the Number Of Neighbors nearest points.
          The orientation graph is the nearest-neighbour graph either way.
        </Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="NumberOfComponents" command="GetNumberOfComponents" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Connected parts of the neighbour graph (Minimum Spanning Tree mode).</Documentation>
      </IdTypeVectorProperty>
      <PropertyGroup label="Fit">
        <Property name="FitOrder"/>
      </PropertyGroup>
      <PropertyGroup label="Orientation">
        <Property name="OrientationMode"/>
        <Property name="Viewpoint"/>
        <Property name="FlipNormals"/>
      </PropertyGroup>
      <PropertyGroup label="Neighbourhood" panel_visibility="advanced">
        <Property name="NumberOfNeighbors"/>
        <Property name="Radius"/>
      </PropertyGroup>
      <OutputPort name="Oriented" index="0"/>
      <Hints>
        <ShowInMenu category="Point Cloud Consolidation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
