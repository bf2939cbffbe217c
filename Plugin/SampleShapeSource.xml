<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SampleShapeSource" class="vtkSampleShapeSource" label="Sample Shape">
      <Documentation short_help="A built-in closed mesh with a known answer.">
        Closed, outward-oriented triangle meshes for trying the consolidation filters: a unit
        sphere, a torus, a trefoil-knot tube (smooth and self-occluding), a two-legged body
        (the paper's crotch case), and shapes with thin parts and unseen undersides: a head with
        two thin ears, a thin curved fin with a free rim, a hand with fingers, the two-legged
        body standing on feet whose soles no view sees, a mug with a handle and a chair with thin
        legs; an open height-field tile (a true border) and five separate pieces. Feed one to Virtual Scanner for a scan whose true surface is known.
      </Documentation>
      <IntVectorProperty name="Shape" command="SetShape" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Sphere"/>
          <Entry value="1" text="Torus"/>
          <Entry value="2" text="Trefoil knot"/>
          <Entry value="3" text="Two legs"/>
          <Entry value="4" text="Eared head"/>
          <Entry value="5" text="Fin"/>
          <Entry value="6" text="Hand"/>
          <Entry value="7" text="Feet"/>
          <Entry value="8" text="Mug"/>
          <Entry value="9" text="Chair"/>
          <Entry value="10" text="Terrain"/>
          <Entry value="11" text="Pieces"/>
        </EnumerationDomain>
        <Documentation>Which shape to generate.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1"
        default_values="256" panel_visibility="advanced">
        <IntRangeDomain name="range" min="16" max="1024"/>
        <Documentation>Tessellation density; the default keeps the faceting error far below typical scanner noise.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Point Cloud Consolidation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
