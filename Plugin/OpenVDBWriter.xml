<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="OpenVDBWriter" class="vtkOpenVDBWriter" label="OpenVDB level sets">
      <Documentation short_help="Write fragments as OpenVDB level-set grids.">
        One level-set grid per FragmentId (fragment_id), with volume, level_set_volume, mass
        and centroid metadata; images become a fog volume.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
          <DataType value="vtkPolyData" />
          <DataType value="vtkImageData" />
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .vdb file.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Voxel size; 0 uses Relative Voxel Size.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RelativeVoxelSize" command="SetRelativeVoxelSize"
                            number_of_elements="1" default_values="0.02">
        <DoubleRangeDomain name="range" min="0.001" max="0.5" />
        <Documentation>Voxel size as a fraction of each fragment's bounding diagonal.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <WriterFactory extensions="vdb" file_description="OpenVDB level sets" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
