set(classes
  vtkBrittleFractureSimulation
  vtkElasticStress
  vtkFractureCriterion
  vtkFractureSplit
  vtkFragmentLevelSet
  vtkOpenVDBWriter
  vtkTetGenTetrahedralize)

vtk_module_add_module(Fracture::Filters
  CLASSES ${classes})
vtk_module_link(Fracture::Filters
  PRIVATE FractureCore TetGen::TetGen)
