set(classes
  vtkBrittleFractureSimulation
  vtkElasticStress
  vtkFractureCriterion
  vtkFractureSplit
  vtkFragmentLevelSet
  vtkOpenVDBWriter
  vtkTetGenTetrahedralize)

# Helpers of the classes above, not installed: TetGen's child-process runner.
set(private_classes
  FractureTetGenRunner)

vtk_module_add_module(Fracture::Filters
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes})
vtk_module_link(Fracture::Filters
  PRIVATE FractureCore TetGen::TetGen)
