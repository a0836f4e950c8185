vtk_add_test_cxx(FractureCxxTests tests
  TestTetGenTetrahedralize.cxx,NO_VALID
  TestTetGenBadInput.cxx,NO_VALID
  TestTetGenBowl.cxx)
vtk_test_cxx_executable(FractureCxxTests tests RENDERING_FACTORY)
target_compile_definitions(FractureCxxTests PRIVATE "FRACTURE_DATA_DIR=\"${FRACTURE_DATA_DIR}\"")
