<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="FractureCriterion" class="vtkFractureCriterion" label="Fracture Criterion">
      <Documentation
        short_help="Tag where a stress field would crack, and along which plane."
        long_help="Evaluate a fracture criterion on a point or cell tensor and tag the failing nodes with the fracture plane normal.">
        Works on any dataset with a symmetric tensor (6 components XX YY ZZ XY YZ XZ, or 9
        row-major), on points or cells, e.g. the CauchyStress or SeparationTensor of
        Elastic Stress, or a stress array read from another solver's result file. Outputs
        point FractureCandidate (1 where the node fails), FractureNormal (unit normal of
        the fracture plane) and FractureMargin (criterion value minus threshold); for cell
        tensors also cell CellFails, FractureNormal and FractureMargin, the worst cell of
        each node deciding its point values. A cell array Toughness overrides the
        threshold.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any-except-field"
                          number_of_components="6,9" />
        <Documentation>Any dataset with a 6- or 9-component point or cell tensor.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Tensor" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values_delimiter=";" default_values="0;0;0;0;SeparationTensor">
        <ArrayListDomain name="array_list" attribute_type="Tensors"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The tensor to evaluate: SeparationTensor for the paper's criterion, a Cauchy stress
          for the engineering ones. The default, the point SeparationTensor, falls back to
          the cell (else point) CauchyStress when the input has none.
        </Documentation>
        <Hints>
          <NoDefault />
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="Criterion" command="SetCriterion" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Separation Tensor" />
          <Entry value="1" text="Max Principal Stress" />
          <Entry value="2" text="Von Mises" />
          <Entry value="3" text="Tresca" />
          <Entry value="4" text="Mohr-Coulomb" />
        </EnumerationDomain>
        <Documentation>
          Separation Tensor: largest eigenvalue against the toughness, plane normal its
          eigenvector (O'Brien and Hodgins). Max Principal Stress (Rankine): largest
          principal stress against the tensile strength; compression never fails. Von
          Mises and Tresca (s1 - s3) against the strength, on the plane of largest shear.
          Mohr-Coulomb: s1 / St - s3 / Sc reaching 1.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Threshold" command="SetThreshold" number_of_elements="1"
                            default_values="1e6">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          The toughness (Separation Tensor, a force), the tensile strength (Max Principal
          Stress, Mohr-Coulomb) or the strength (Von Mises, Tresca). Positive. A cell array
          Toughness overrides it.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CompressiveStrength" command="SetCompressiveStrength"
                            number_of_elements="1" default_values="1e7">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>The compressive strength Sc of Mohr-Coulomb (positive).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Criterion" value="4" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="TensorLayout" command="SetTensorLayout" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="VTK (XX YY ZZ XY YZ XZ)" />
          <Entry value="1" text="Abaqus (S11 S22 S33 S12 S13 S23)" />
          <Entry value="2" text="Voigt (XX YY ZZ YZ XZ XY)" />
        </EnumerationDomain>
        <Documentation>
          The order of a 6-component tensor whose components are not named. Components named
          as pairs of axes (XX, Sxx, S11, s_xx, ...) are read by their names; otherwise this
          layout is used and a warning says so.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Fracture" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
