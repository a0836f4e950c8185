<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="FragmentLevelSet" class="vtkFragmentLevelSet" label="Fragment Level Set">
      <Documentation
        short_help="Fragments of a split mesh as OpenVDB level sets: smooth surfaces and a table."
        long_help="Voxelise each FragmentId of a split tet mesh as a narrow-band signed-distance level set (OpenVDB) and extract its smooth surface.">
        Input: the split tet mesh with cell FragmentId, deformed by a point Displacement when
        present. Output 0: smooth fragment surfaces with cell FragmentId. Output 1: a table
        of FragmentId, Volume, LevelSetVolume, Mass, Centroid, Bounds and VoxelSize.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <Documentation>A split tet mesh with cell FragmentId.</Documentation>
      </InputProperty>
      <OutputPort name="Surfaces" index="0" />
      <OutputPort name="Fragments" index="1" />
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Voxel size in the mesh's unit; 0 uses Relative Voxel Size.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RelativeVoxelSize" command="SetRelativeVoxelSize"
                            number_of_elements="1" default_values="0.02">
        <DoubleRangeDomain name="range" min="0.001" max="0.5" />
        <Documentation>Voxel size as a fraction of each fragment's bounding diagonal.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HalfBandWidth" command="SetHalfBandWidth" number_of_elements="1"
                            default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="20" />
        <Documentation>Half width of the narrow band, in voxels.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Adaptivity" command="SetAdaptivity" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Surface adaptivity: 0 gives uniform triangles, 1 the fewest.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Density" command="SetDensity" number_of_elements="1"
                            default_values="1000">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Density for the masses where there is no cell Density array.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxVoxels" command="SetMaxVoxels" number_of_elements="1"
                            default_values="2e8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" />
        <Documentation>Refuse voxel sizes needing more narrow-band voxels than this.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Fracture" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
