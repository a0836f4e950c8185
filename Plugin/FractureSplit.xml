<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="FractureSplit" class="vtkFractureSplit" label="Fracture Split">
      <Documentation
        short_help="Split a tet mesh along the fracture planes of its failing nodes."
        long_help="Duplicate each failing node and cut the tets around it along its fracture plane, keeping the mesh conforming (O'Brien and Hodgins).">
        Reads the point arrays FractureCandidate, FractureNormal and FractureMargin (from
        Fracture Criterion), and optionally ReferencePosition and Displacement (the planes
        live in the deformed configuration X + u). Candidates are split largest margin
        first. The first output is the split mesh with cell FragmentId and point
        ReferencePosition; new points interpolate every point array along their edge,
        duplicated nodes copy theirs, tets copy their parent's cell data. The second output
        is the crack surface, both sides, with cell CrackId and OpeningTime.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <InputArrayDomain name="candidates" attribute_type="point" />
        <Documentation>A tetrahedral mesh with the fracture candidate arrays.</Documentation>
      </InputProperty>
      <OutputPort name="Mesh" index="0" />
      <OutputPort name="Cracks" index="1" />
      <DoubleVectorProperty name="SnapDistance" command="SetSnapDistance"
                            number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="0.5" />
        <Documentation>
          A vertex closer to the plane than this fraction of the mean edge length at the node
          counts as on the plane, and no edge is cut closer than this fraction of its length
          to an end: no slivers.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SnapAngle" command="SetSnapAngle" number_of_elements="1"
                            default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          A vertex whose direction from the node is within this angle (radians) of the plane
          counts as on the plane (the paper used 0.1).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumQuality" command="SetMinimumQuality"
                            number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Quality-aware snapping: a cut that would leave a tet of shape quality under this
          (0 flat, 1 regular) snaps farther or turns its plane instead. 0: not checked.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumSize" command="SetMinimumSize"
                            number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Quality-aware snapping: a cut that would leave a tet smaller than this fraction of
          the median input tet snaps farther or turns its plane instead (small tets set the
          time step). 0: not checked.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumSnapDistance" command="SetMaximumSnapDistance"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="0.5" />
        <Documentation>
          The farthest the quality-aware snapping moves a cut (a fraction of the edge); at
          0.5 every cut may go onto the nearer end of its edge.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RefuseScore" command="SetRefuseScore"
                            number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          A node is not split when every snap still leaves a tet under this fraction of the
          quality or size bound (it may split later). 0: always split.
        </Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="MaxSplits" command="SetMaxSplits" number_of_elements="1"
                            default_values="1000000">
        <Documentation>At most this many splits per update, largest margins first.</Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <ShowInMenu category="Fracture" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
