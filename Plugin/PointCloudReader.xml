<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="PointCloudReader" class="vtkPointCloudReader" label="Point Cloud Reader">
      <Documentation short_help="Read XYZ, PTS, CSV, PCD and other point clouds.">
        Reads a point cloud as points with one vertex cell each, so it renders at once:
        PLY (ascii and binary), XYZ / TXT / PTS / CSV (x y z [nx ny nz]), PCD (ascii and binary),
        VTP and VTU (every data mode and compressor), and the vertices of OFF and OBJ files.
        Normals become the active normals. Points with NaN or Inf coordinates are dropped with a
        warning. File &gt; Open offers it for .xyz, .pts and .pcd, which ParaView cannot read, and
        for .vtp and .vtu: on a Debian 12 with libexpat1 2.5.0-1+deb12u2 or later, ParaView 5.11's
        own XML readers fail on the appended data that ParaView writes ("not well-formed (invalid
        token)"), and this reader does not. For .txt and .csv point lists (which ParaView's own CSV
        reader claims) create it from Sources &gt; Point Cloud Consolidation or in Python:
        PointCloudReader(FileName="scan.txt").
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The file to read.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ReadFaces" command="SetReadFaces" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also read the faces of a mesh file (PLY, OFF, OBJ, VTP, VTU) and output polygons instead of vertex
          cells, e.g. to read a reference surface for Point Cloud Quality. Files without faces give the
          point cloud either way.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Point Cloud Consolidation"/>
        <ReaderFactory extensions="xyz pts pcd vtp vtu" file_description="Point Cloud Files (XYZ, PTS, PCD, VTP, VTU)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
