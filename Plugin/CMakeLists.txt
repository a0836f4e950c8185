# One XML proxy per filter; every class they name comes from Fracture::Filters.
paraview_add_plugin(BrittleFracture
  VERSION "${PROJECT_VERSION}"
  MODULES Fracture::Filters
  SERVER_MANAGER_XML
    BrittleFractureSimulation.xml
    ElasticStress.xml
    FractureCriterion.xml
    FractureSplit.xml
    FragmentLevelSet.xml
    OpenVDBWriter.xml
    TetGenTetrahedralize.xml)
