<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TetGenTetrahedralize" class="vtkTetGenTetrahedralize"
                 label="TetGen Tetrahedralize">
      <Documentation
        short_help="Fill a closed surface with tetrahedra (TetGen)."
        long_help="Tetrahedralize the volume enclosed by a closed surface with TetGen.">
        The input is a closed surface (polygons are triangulated, coincident points merged)
        or any dataset whose outer surface is closed. Nested shells bound holes, disjoint
        shells separate regions (cell array RegionId). The output holds linear tetrahedra
        only, each of positive volume. Input point data is kept on the input points;
        points TetGen adds get zero. Open, non-manifold or self-intersecting surfaces are
        refused with an error that names the problem.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"
                          optional="1" />
        <Documentation>A closed surface, or a dataset whose outer surface is closed.</Documentation>
      </InputProperty>
      <StringVectorProperty name="MeshSize" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values_delimiter=";" default_values="0;0;0;0;MeshSize">
        <ArrayListDomain name="array_list" attribute_type="Scalars"
                         input_domain_name="input_array" none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          A point array of the surface giving the edge length wanted at each point (positive);
          TetGen grades the mesh inside from it (TetGen m). None: no grading.
        </Documentation>
        <Hints>
          <NoDefault />
        </Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="RadiusEdgeRatio" command="SetRadiusEdgeRatio"
                            number_of_elements="1" default_values="2.0">
        <DoubleRangeDomain name="range" min="0.0" max="10.0" />
        <Documentation>
          Upper bound of circumradius / shortest edge for every tet (TetGen q). Smaller is
          better shaped; values down to about 1.1 usually work. 0 turns quality refinement off.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinDihedralAngle" command="SetMinDihedralAngle"
                            number_of_elements="1" default_values="0.0">
        <DoubleRangeDomain name="range" min="0.0" max="70.0" />
        <Documentation>
          Lower bound of the dihedral angles in degrees (second value of TetGen q); 0 keeps
          TetGen's default. Needs RadiusEdgeRatio above 0.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxVolume" command="SetMaxVolume"
                            number_of_elements="1" default_values="0.0">
        <DoubleRangeDomain name="range" min="0.0" />
        <Documentation>
          Upper bound of every tet's volume in the input's unit cubed (TetGen a); 0 means no
          bound. Takes precedence over RelativeMaxVolume.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RelativeMaxVolume" command="SetRelativeMaxVolume"
                            number_of_elements="1" default_values="0.0">
        <DoubleRangeDomain name="range" min="0.0" max="1.0" />
        <Documentation>
          Upper bound of every tet's volume as a fraction of the enclosed volume, the same in
          any unit (0.001 gives at least about a thousand tets). Used when MaxVolume is 0.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PreserveSurface" command="SetPreserveSurface"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Keep the input triangles as the boundary: no points are added on the surface
          (TetGen Y).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Repair" command="SetRepair" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Repair a real-world surface first: merge points closer than RepairTolerance times
          the bounding box's diagonal (gaps between CAD faces), drop collapsed and duplicate
          triangles, fill holes, orient consistently outward, and replace closed shells that
          cross each other by their union. Field data RepairReport and a warning say what
          changed; a single shell that crosses itself is still refused.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RepairTolerance" command="SetRepairTolerance"
                            number_of_elements="1" default_values="1e-6">
        <DoubleRangeDomain name="range" min="0.0" max="0.1" />
        <Documentation>
          Points closer than this fraction of the bounding box's diagonal are merged by Repair.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Repair"
                                   value="1" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="OptimizationLevel" command="SetOptimizationLevel"
                         number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="9" />
        <Documentation>
          TetGen's mesh optimisation (TetGen O): 0 none, up to 9 for the most flip,
          smoothing and insertion passes. A simulation's time step is set by its worst tet;
          higher levels remove flat tets.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxDihedralAngle" command="SetMaxDihedralAngle"
                            number_of_elements="1" default_values="0.0">
        <DoubleRangeDomain name="range" min="0.0" max="179.0" />
        <Documentation>
          The largest dihedral angle (degrees) the optimisation aims below (TetGen o/);
          0 keeps TetGen's default (165 with quality refinement).
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Switches" command="SetSwitches" number_of_elements="1"
                            default_values="" panel_visibility="advanced">
        <Documentation>
          Raw TetGen switches for experts, e.g. pq1.414a0.0001. When not empty they replace
          the parameters above; z and Q are always added, A when there are several regions.
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Fracture" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
