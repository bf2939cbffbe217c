<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="APSSRepulsion" class="vtkAPSSRepulsion" label="APSS Repulsion">
      <Documentation short_help="Push oriented particles along their algebraic point set surface into holes (IV-C).">
        The repulsion operator of Liu, Chan and Wang (2012), Section IV-C: every particle is pushed
        by the repulsion term of WLOP, keeps its tangential part and turns by it about the centre of
        the algebraic sphere fitted at it, then is projected back onto the algebraic point set surface
        (APSS) of the incoming particles, fitted to the particles whose normals face its way (the
        other sheet of a part thinner than h is not its surface). Particles on the border of a hole have neighbours on one side
        only and move into the hole along the extrapolated surface; interior ones barely move.
        Input: particles with consistently oriented unit normals (e.g. from Oriented Normal
        Estimation), optionally Alive (0 = keep), Frozen (nonzero = keep) and Confidence (in (0, 1]:
        the particle's weight in the surface fits) arrays. Output: the
        particles, moved, with new Normals and vertex cells. One call extends the surface by at most
        about h; Iterative Consolidation alternates it with up-sampling.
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
      <IntVectorProperty name="NumberOfIterations" command="SetNumberOfIterations" number_of_elements="1" default_values="40">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Repulsion iterations; 40 moves a hole's border by about 1.5 to 2 particle spacings.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AngleMode" command="SetAngleMode" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="As Printed"/>
          <Entry value="1" text="Arc Length"/>
        </EnumerationDomain>
        <Documentation>
          The reading of the paper's eq. (5): As Printed (with the 2 pi: slow and stable) or Arc Length
          (without: about 6 times faster per iteration, but the particles near a filling hole
          oscillate).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SurfaceFit" command="SetSurfaceFit" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Sphere"/>
          <Entry value="1" text="Quadric"/>
        </EnumerationDomain>
        <Documentation>
          The surface the particles move along: Sphere (the paper's algebraic sphere) or Quadric (a
          height quadric fitted to the particles' positions and normals, where it has two clearly
          different curvatures; the sphere elsewhere). A sphere has one curvature:
          on a tube whose radius is close to the support radius it takes about the mean of the two,
          and a hole filled along it leaves the tube. Iterative Consolidation uses Quadric.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RepulsionMu" command="SetRepulsionMu" number_of_elements="1" default_values="0.45" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.49"/>
        <Documentation>Weight mu of the repulsion term, in [0, 0.5); the paper's 0.45.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SupportRadius" command="SetSupportRadius" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Support radius h of the repulsion and the APSS fit in world units; 0 = automatic, Support Radius Factor x Lavg.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SupportRadiusFactor" command="SetSupportRadiusFactor" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>The automatic h in units of Lavg (the paper's 2), used when Support Radius is 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AverageSpacing" command="SetAverageSpacing" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Lavg of eq. (5) in world units, which bounds the move per iteration; 0 = measured (mean
          distance of a particle to its 20 nearest).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfProjections" command="SetNumberOfProjections" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Refit-and-project steps after each move (the paper's 3).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ProjectionTolerance" command="SetProjectionTolerance" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          The projections of a move stop once one moves the particle by this fraction of the
          support radius or less (0 = always Number Of Projections).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ComputedSupportRadius" command="GetComputedSupportRadius" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>The support radius h the last update used.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ComputedAverageSpacing" command="GetComputedAverageSpacing" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>The Lavg the last update used.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Repulsion" panel_visibility="advanced">
        <Property name="AngleMode"/>
        <Property name="RepulsionMu"/>
        <Property name="SupportRadius"/>
        <Property name="SupportRadiusFactor"/>
        <Property name="AverageSpacing"/>
        <Property name="NumberOfProjections"/>
        <Property name="ProjectionTolerance"/>
      </PropertyGroup>
      <OutputPort name="Particles" index="0"/>
      <Hints>
        <ShowInMenu category="Point Cloud Consolidation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
