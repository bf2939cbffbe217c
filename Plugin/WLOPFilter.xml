<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="WLOPFilter" class="vtkWLOPFilter" label="WLOP">
      <Documentation short_help="Relax particles onto a point cloud by weighted locally optimal projection.">
        WLOP as the paper's Appendix I writes it (Liu, Chan and Wang 2012, after Huang et al. 2009):
        particles drawn from the input (or given on the Particles input) move to a density-weighted
        average of the input points near them plus a repulsion from each other, and end up denoised,
        on the surface and evenly spread. Output: the particles with Alive (and Frozen when they had
        one) and vertex cells; the input's other arrays are not carried. Particles whose Frozen array
        is nonzero, or whose Alive array is 0, stay put and still repel. Deterministic for a seed and
        any number of threads.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>The point cloud P the particles are projected onto.</Documentation>
      </InputProperty>
      <InputProperty name="Particles" command="SetInputConnection" port_index="1" null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional: the initial particles (with Alive and Frozen arrays); empty draws them from the input.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="ParticleFraction" command="SetParticleFraction" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Fraction of the input drawn as particles (the paper's 5 %) when Number Of Particles is 0 and
          no Particles input is given. More particles keep finer detail.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfParticles" command="SetNumberOfParticles" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Number of particles to draw; 0 uses Particle Fraction instead.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfIterations" command="SetNumberOfIterations" number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Most iterations (0 outputs the initial particles).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed" command="SetRandomSeed" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seed of the particle draw.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CompensateDrawDensity" command="SetCompensateDrawDensity" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Draw the particles with probability inversely proportional to the local input density, so
          they start evenly spread on a scan of uneven density. Off by default: outliers are sparse
          too and would be drawn 4 to 8 times as often. Use it on clean scans.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RepulsionMu" command="SetRepulsionMu" number_of_elements="1" default_values="0.45" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.49"/>
        <Documentation>Weight mu of the repulsion term, in [0, 0.5); the paper's 0.45. Lower follows the input more closely, spreads less evenly.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SupportRadius" command="SetSupportRadius" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Support radius h in world units; 0 = automatic, Support Radius Factor x Lavg (mean distance of a particle to its 20 nearest).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SupportRadiusFactor" command="SetSupportRadiusFactor" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>The automatic h in units of Lavg (the paper's 2), used when Support Radius is 0. Larger smooths more.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConvergenceTolerance" command="SetConvergenceTolerance" number_of_elements="1" default_values="0.001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Stop when the largest move of an iteration is below this times h (0 always runs all iterations).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseInputDensity" command="SetUseInputDensity" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Weight the attraction by the input density (WLOP); off gives LOP, where dense parts of the scan pull harder.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FinalProjection" command="SetFinalProjection" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          After the iterations, move the particles once by the attraction alone: removes the offset the
          last repulsion left, halving the distance to the true surface of a noisy scan.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ComputedSupportRadius" command="GetComputedSupportRadius" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>The support radius h the last update used.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ComputedAverageSpacing" command="GetComputedAverageSpacing" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Lavg of the initial particles (0 when h was set).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfIterationsRun" command="GetNumberOfIterationsRun" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Iterations the last update ran.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Particles">
        <Property name="ParticleFraction"/>
        <Property name="NumberOfParticles"/>
        <Property name="RandomSeed"/>
        <Property name="CompensateDrawDensity"/>
      </PropertyGroup>
      <PropertyGroup label="Projection" panel_visibility="advanced">
        <Property name="RepulsionMu"/>
        <Property name="SupportRadius"/>
        <Property name="SupportRadiusFactor"/>
        <Property name="ConvergenceTolerance"/>
        <Property name="UseInputDensity"/>
        <Property name="FinalProjection"/>
      </PropertyGroup>
      <OutputPort name="Particles" index="0"/>
      <Hints>
        <ShowInMenu category="Point Cloud Consolidation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
