<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ElasticStress" class="vtkElasticStress" label="Elastic Stress">
      <Documentation
        short_help="Strain, stresses, principal stresses and nodal forces of a displaced tet mesh."
        long_help="Deformation gradient, Green strain, 2nd Piola-Kirchhoff and Cauchy stress, principal stresses and directions, von Mises stress, nodal forces and the separation tensor of O'Brien and Hodgins.">
        The input is a tetrahedral mesh whose points are the reference positions X and a
        point vector field u (x = X + u). Cell outputs: DeformationGradient (F = Ds Dm^-1),
        GreenStrain ((F^T F - I)/2), PK2Stress, CauchyStress (F S F^T / det F),
        PrincipalStresses (descending), MaxPrincipalStress, MaxPrincipalDirection,
        VonMisesStress, VolumeRatio (det F). Point outputs: NodalForce (-V0 P Dm^-T summed),
        TensileForce, CompressiveForce (the same from the positive and negative parts of
        the Cauchy stress) and SeparationTensor. Symmetric tensors: XX YY ZZ XY YZ XZ.
        Per-cell YoungsModulus and PoissonRatio arrays override the material; a point
        array named Velocity adds the strain-rate damping stress.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="3" />
        <Documentation>
          A mesh of 3D cells with a point displacement array: linear tetrahedra get every
          output; hexahedra, wedges, pyramids and quadratic cells the cell outputs at their
          centres (nodal forces and the separation tensor are for tets only).
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="Displacement" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values_delimiter=";" default_values="0;0;0;0;Displacement">
        <ArrayListDomain name="array_list" attribute_type="Vectors"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point displacement u = x - X (3 components); the mesh points are X.
        </Documentation>
        <Hints>
          <NoDefault />
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="MaterialLaw" command="SetMaterialLaw" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="St. Venant-Kirchhoff" />
          <Entry value="1" text="Linear (small strain)" />
          <Entry value="2" text="Corotated" />
        </EnumerationDomain>
        <Documentation>
          St. Venant-Kirchhoff: S = lambda tr(E) I + 2 mu E. Linear: small strain, exact for
          small displacements, shows spurious stress under rotation. Corotated:
          P = 2 mu (F - R) + lambda (J - 1) J F^-T, well behaved under large compression and
          inversion.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="YoungsModulus" command="SetYoungsModulus"
                            number_of_elements="1" default_values="1e9">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Young's modulus (Pa, or any consistent unit); a cell array YoungsModulus overrides
          it. Lame: lambda = E nu / ((1 + nu)(1 - 2 nu)), mu = E / (2 (1 + nu)).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PoissonRatio" command="SetPoissonRatio"
                            number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="-0.999" max="0.499" />
        <Documentation>
          Poisson's ratio, in (-1, 0.5); a cell array PoissonRatio overrides it.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DampingPhi" command="SetDampingPhi" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          phi of the damping stress phi tr(nu) I + 2 psi nu (nu the strain rate), used where
          the input has a point array Velocity.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DampingPsi" command="SetDampingPsi" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>psi of the damping stress (see DampingPhi).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PaperStrainConvention" command="SetPaperStrainConvention"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Report GreenStrain in the 1999 paper's convention, F^T F - I (twice the Green
          strain). Stresses and forces do not change: the paper's Table 1 constants act on
          the Green strain as printed (its eq. 27 carries a factor 1/2).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeSeparationTensor" command="SetComputeSeparationTensor"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>The point SeparationTensor (the paper's fracture criterion).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputePointStresses" command="SetComputePointStresses"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Also average GreenStrain, PK2Stress, CauchyStress and VonMisesStress to the points
          (nodal stresses: the mean over each point's cells).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeNodalForces" command="SetComputeNodalForces"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>NodalForce, TensileForce and CompressiveForce.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeDeformationGradient" command="SetComputeDeformationGradient"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>The cell array DeformationGradient (9 components, row-major).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeGreenStrain" command="SetComputeGreenStrain"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>The cell array GreenStrain.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputePK2Stress" command="SetComputePK2Stress"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>The cell array PK2Stress.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeCauchyStress" command="SetComputeCauchyStress"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>The cell array CauchyStress.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputePrincipalStresses" command="SetComputePrincipalStresses"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>PrincipalStresses, MaxPrincipalStress and MaxPrincipalDirection.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeVonMisesStress" command="SetComputeVonMisesStress"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>The cell array VonMisesStress.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeVolumeRatio" command="SetComputeVolumeRatio"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>The cell array VolumeRatio (det F; 0 or less marks inverted tets).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Fracture" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
