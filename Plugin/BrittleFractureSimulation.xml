<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="BrittleFractureSimulation" class="vtkBrittleFractureSimulation"
                 label="Brittle Fracture Simulation">
      <Documentation
        short_help="Explicit dynamic simulation of brittle fracture on a tet mesh, as frames in time."
        long_help="Simulate a tetrahedral body under gravity, ground and obstacle contact, cracking it where the separation tensor exceeds the toughness (O'Brien and Hodgins, SIGGRAPH 1999).">
        The input is a mesh of linear tetrahedra at rest in its material configuration, with
        optional point arrays Velocity (the initial velocity) and Fixed (non-zero: the node
        keeps its initial velocity, unaffected by forces). Every step: elastic and damping
        forces per tet, lumped masses, gravity, penalty contact with the ground (Coulomb
        friction) and a rigid sphere obstacle, symplectic Euler; then the separation-tensor
        fracture test, and failing nodes are split along their fracture planes. Frames are
        FrameInterval apart from 0 to EndTime and are the output's time steps: a request for a
        time runs the simulation up to the frame at or before it, keeping every frame in
        memory; changing a parameter or the input starts over. Output 0: the body at its
        world positions, with point ReferencePosition, Displacement, Velocity, cell
        FragmentId and the Elastic Stress arrays. Output 1: the crack surfaces with cell
        CrackId and OpeningTime. Output 2: the obstacle sphere (empty without an obstacle).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <Documentation>
          A mesh of linear tetrahedra at rest (e.g. TetGen Tetrahedralize's output), with
          optional point arrays Velocity and Fixed.
        </Documentation>
      </InputProperty>
      <OutputPort name="Body" index="0" />
      <OutputPort name="Cracks" index="1" />
      <OutputPort name="Obstacle" index="2" />

      <DoubleVectorProperty information_only="1" name="TimestepValues" repeatable="1">
        <TimeStepsInformationHelper />
        <Documentation>The frame times, FrameInterval apart from 0 to EndTime.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty information_only="1" name="TimeRange">
        <TimeRangeInformationHelper />
        <Documentation>From 0 to EndTime.</Documentation>
      </DoubleVectorProperty>

      <!-- Material -->
      <DoubleVectorProperty name="YoungsModulus" command="SetYoungsModulus"
                            number_of_elements="1" default_values="1e9">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Young's modulus (Pa), uniform over the body.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PoissonRatio" command="SetPoissonRatio"
                            number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="-0.999" max="0.499" />
        <Documentation>Poisson's ratio, in (-1, 0.5).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaterialLaw" command="SetMaterialLaw" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="St. Venant-Kirchhoff" />
          <Entry value="1" text="Linear (small strain)" />
          <Entry value="2" text="Corotated" />
        </EnumerationDomain>
        <Documentation>The elastic law, as in Elastic Stress.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DampingPhi" command="SetDampingPhi" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          phi of the damping stress phi tr(nu) I + 2 psi nu (nu the strain rate, Pa s).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DampingPsi" command="SetDampingPsi" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>psi of the damping stress (see DampingPhi), Pa s.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Density" command="SetDensity" number_of_elements="1"
                            default_values="1000">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Density (kg/m^3); the masses are lumped, rho V0 / 4 per node of each tet.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Toughness" command="SetToughness" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Toughness (N, a force like the separation tensor): a node splits where the tensor's
          largest eigenvalue exceeds it. 0 turns fracture off.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PaperStrainConvention" command="SetPaperStrainConvention"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Report the frames' strains in the 1999 paper's convention, F^T F - I (twice the
          Green strain). Forces and stresses do not change: the paper's Table 1 constants
          act on the Green strain and its rate as printed (its eq. 27 carries a factor 1/2).
        </Documentation>
      </IntVectorProperty>

      <!-- Time -->
      <DoubleVectorProperty name="EndTime" command="SetEndTime" number_of_elements="1"
                            default_values="0.1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Simulated end time (s), the last frame; positive.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FrameInterval" command="SetFrameInterval"
                            number_of_elements="1" default_values="0.005">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Spacing of the output frames (s); positive.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeStep" command="SetTimeStep" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          The integration time step (s); 0 chooses it automatically from Courant Number.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CourantNumber" command="SetCourantNumber"
                            number_of_elements="1" default_values="0.8"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1" />
        <Documentation>
          Fraction of the stable limit that the automatic time step uses: the larger of a
          per-tet and a per-node bound, re-evaluated every step for stretched tets (the
          damping counts only when it is explicit).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ImplicitDamping" command="SetImplicitDamping"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Integrate the damping (phi, psi) implicitly: every step solves (M + dt C) dv = dt f
          by preconditioned conjugate gradients, so the time step is bounded by elasticity
          alone, and small tets held by their damping do not set it (up to the median tet's
          elastic limit). Off: the damping is an explicit force and also bounds the step (a
          hundred to 450 times smaller on the paper's damped scenes).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ImplicitStiffTets" command="SetImplicitStiffTets"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state"
                                   property="ImplicitDamping" value="1" />
        </Hints>
        <Documentation>
          With the damping implicit, also integrate stiff tets implicitly: a tet that could not
          keep the step the other tets allow (small or stretched tets left by splits) has its
          elastic force linearised in the damping solve, so that it no longer sets the time
          step of the whole mesh. Off: the smallest tet sets the step.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StiffStepFraction" command="SetStiffStepFraction"
                            number_of_elements="1" default_values="0.5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          A tet is integrated implicitly (see ImplicitStiffTets) when its own stable step is
          below this fraction of the median tet's. Larger: more tets implicit, a larger step,
          and more of their fastest waves damped.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DampingTolerance" command="SetDampingTolerance"
                            number_of_elements="1" default_values="1e-4"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-15" max="0.5" />
        <Documentation>
          Relative residual at which the implicit damping solve stops.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumStepFraction" command="SetMinimumStepFraction"
                            number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Tets whose stable step is under this fraction of the median tet's (bad input tets,
          slivers left by splits) are softened so that they do not set the step of the whole
          mesh; mass and volume stay exact. A last resort for bad input meshes (softened tets
          carry almost no force); 0, the default, turns it off.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gravity" command="SetGravity" number_of_elements="3"
                            default_values="0 0 -9.81">
        <Documentation>Gravity (m/s^2).</Documentation>
      </DoubleVectorProperty>

      <!-- Contact -->
      <IntVectorProperty name="Ground" command="SetGround" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Penalty contact with the ground plane z = Ground Height.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="GroundHeight" command="SetGroundHeight"
                            number_of_elements="1" default_values="0">
        <Documentation>Height z of the ground plane.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Ground" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Friction" command="SetFriction" number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Coulomb friction coefficient of the ground.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Ground" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="FragmentContact" command="SetFragmentContact"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Contact between fragments and across cracks: penalty springs with Coulomb friction
          between the surface vertices of one piece and the surface triangles of another.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ContactSeparationSpeed" command="SetContactSeparationSpeed"
                            number_of_elements="1" default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          The fastest (m/s) that contact pushes two pieces apart; 0: no limit. The penalty spring
          is as stiff as the time step allows, so a vertex found deep inside another piece at
          once, after a split, would otherwise fly out far faster than anything hit it.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumStretch" command="SetMaximumStretch"
                            number_of_elements="1" default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          With fracture on, a tet stretched past this (its largest principal stretch) is
          removed, its mass kept on its nodes: the bridges a crack left between pieces, which
          no brittle solid survives. 0 keeps them.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FixNodesBelow" command="SetFixNodesBelow"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Fix every node at or below Fixed Height (e.g. a wall standing on the ground), as
          the point array Fixed does.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FixedHeight" command="SetFixedHeight" number_of_elements="1"
                            default_values="0">
        <Documentation>Nodes at or below this z are fixed when Fix Nodes Below is on.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="FixNodesBelow" value="1" />
        </Hints>
      </DoubleVectorProperty>

      <!-- Obstacle -->
      <IntVectorProperty name="Obstacle" command="SetObstacle" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          A rigid sphere obstacle: it falls under gravity and is pushed back by the body.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ObstacleCenter" command="SetObstacleCenter"
                            number_of_elements="3" default_values="0 0 0">
        <Documentation>Initial centre of the obstacle.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Obstacle" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ObstacleVelocity" command="SetObstacleVelocity"
                            number_of_elements="3" default_values="0 0 0">
        <Documentation>Initial velocity of the obstacle (m/s).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Obstacle" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ObstacleRadius" command="SetObstacleRadius"
                            number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Radius of the obstacle.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Obstacle" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ObstacleMass" command="SetObstacleMass"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Mass of the obstacle (kg).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Obstacle" value="1" />
        </Hints>
      </DoubleVectorProperty>

      <!-- Splitting -->
      <DoubleVectorProperty name="SnapDistance" command="SetSnapDistance"
                            number_of_elements="1" default_values="0.05"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.5" />
        <Documentation>
          Snapping as in Fracture Split: a vertex closer to the fracture plane than this
          fraction of the local edge length counts as on the plane.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SnapAngle" command="SetSnapAngle" number_of_elements="1"
                            default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1.5" />
        <Documentation>
          A vertex whose direction from the node is within this angle (radians) of the
          fracture plane counts as on the plane.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumQuality" command="SetMinimumQuality"
                            number_of_elements="1" default_values="0.2"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Quality-aware snapping: a cut that would leave a tet of shape quality under this
          (0 flat, 1 regular) snaps farther or turns its plane instead. 0: not checked.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumSize" command="SetMinimumSize"
                            number_of_elements="1" default_values="0.5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Quality-aware snapping: a cut that would leave a tet smaller than this fraction of
          the median input tet snaps farther or turns its plane instead (small tets set the
          time step). 0: not checked.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumSnapDistance" command="SetMaximumSnapDistance"
                            number_of_elements="1" default_values="0.5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.5" />
        <Documentation>
          The farthest the quality-aware snapping moves a cut (a fraction of the edge); at
          0.5 every cut may go onto the nearer end of its edge.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RefuseScore" command="SetRefuseScore"
                            number_of_elements="1" default_values="0.5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          A node is not split when every snap still leaves a tet under this fraction of the
          quality or size bound (it may split later). 0: always split.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxSplitsPerStep" command="SetMaxSplitsPerStep"
                         number_of_elements="1" default_values="32"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>At most this many node splits in one time step, largest margin first.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumCrackSpeed" command="SetMaximumCrackSpeed"
                            number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          The fastest a crack runs (m/s): after a split, the nodes around it may split only once
          a crack at this speed could have reached them. 0 is the material's Rayleigh wave
          speed, the limit of brittle cracks; a huge value removes the limit.
        </Documentation>
      </DoubleVectorProperty>

      <!-- Output -->
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            default_values="" animateable="0">
        <FileListDomain name="files" />
        <Documentation>
          When set, the .pvd file every frame is written to as it is computed: stem/stem_k.vtu
          and stem/stem_cracks_k.vtp beside it, the index rewritten after each frame so a run
          stopped midway keeps its frames. Empty: nothing is written.
        </Documentation>
        <Hints>
          <FileChooser extensions="pvd" file_description="ParaView Data" />
          <AcceptAnyFile />
        </Hints>
      </StringVectorProperty>

      <PropertyGroup label="Material">
        <Property name="YoungsModulus" />
        <Property name="PoissonRatio" />
        <Property name="MaterialLaw" />
        <Property name="DampingPhi" />
        <Property name="DampingPsi" />
        <Property name="Density" />
        <Property name="Toughness" />
        <Property name="PaperStrainConvention" />
      </PropertyGroup>
      <PropertyGroup label="Time">
        <Property name="EndTime" />
        <Property name="FrameInterval" />
        <Property name="TimeStep" />
        <Property name="CourantNumber" />
        <Property name="ImplicitDamping" />
        <Property name="ImplicitStiffTets" />
        <Property name="StiffStepFraction" />
        <Property name="DampingTolerance" />
        <Property name="MinimumStepFraction" />
        <Property name="Gravity" />
      </PropertyGroup>
      <PropertyGroup label="Contact">
        <Property name="Ground" />
        <Property name="GroundHeight" />
        <Property name="Friction" />
        <Property name="FragmentContact" />
        <Property name="ContactSeparationSpeed" />
        <Property name="MaximumStretch" />
        <Property name="FixNodesBelow" />
        <Property name="FixedHeight" />
      </PropertyGroup>
      <PropertyGroup label="Obstacle">
        <Property name="Obstacle" />
        <Property name="ObstacleCenter" />
        <Property name="ObstacleVelocity" />
        <Property name="ObstacleRadius" />
        <Property name="ObstacleMass" />
      </PropertyGroup>
      <PropertyGroup label="Splitting">
        <Property name="SnapDistance" />
        <Property name="SnapAngle" />
        <Property name="MinimumQuality" />
        <Property name="MinimumSize" />
        <Property name="MaximumSnapDistance" />
        <Property name="RefuseScore" />
        <Property name="MaxSplitsPerStep" />
        <Property name="MaximumCrackSpeed" />
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="FileName" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Fracture" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
