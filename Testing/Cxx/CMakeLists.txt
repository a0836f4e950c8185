vtk_add_test_cxx(FractureCxxTests tests
  TestElasticStress.cxx,NO_VALID
  TestElasticStressBadInput.cxx,NO_VALID
  TestElasticStressBentBar.cxx
  TestFractureCriterionNotchedBar.cxx
  TestFractureSplit.cxx,NO_VALID
  TestFragmentLevelSetPane.cxx
  TestFractureSplitOneNode.cxx
  TestFractureSplitPropertyBowl.cxx,NO_VALID
  TestFractureSplitPropertySphere.cxx,NO_VALID
  TestFractureSplitSlab.cxx
  TestTetGenTetrahedralize.cxx,NO_VALID
  TestTetGenBadInput.cxx,NO_VALID
  TestTetGenRepair.cxx,NO_VALID
  TestTetGenBowl.cxx)
vtk_test_cxx_executable(FractureCxxTests tests RENDERING_FACTORY)
target_compile_definitions(FractureCxxTests PRIVATE "FRACTURE_DATA_DIR=\"${FRACTURE_DATA_DIR}\"")
# Some tests drive the kernels directly (e.g. a static solve that sets up a load case).
target_link_libraries(FractureCxxTests PRIVATE FractureCore)
# The tight image comparison (FractureTestRendering.h) reads the baseline and diffs it itself.
target_link_libraries(FractureCxxTests PRIVATE VTK::ImagingCore VTK::IOImage)
target_include_directories(FractureCxxTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Core")

if (FRACTURE_ENABLE_SANITIZERS)
  set(_cxx_tests)
  foreach (_name IN ITEMS TestElasticStress TestElasticStressBadInput TestFractureSplit
      TestFractureSplitPropertyBowl TestFractureSplitPropertySphere TestTetGenTetrahedralize
      TestTetGenBadInput TestTetGenRepair)
    list(APPEND _cxx_tests "Fracture::FiltersCxx-${_name}")
  endforeach ()
  set_property(TEST ${_cxx_tests} APPEND PROPERTY
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/../lsan.supp")
  # Image tests: Mesa's GL driver leaks from a module it unloads (no stack to suppress);
  # the filters they render are leak-checked by the tests above.
  set_property(TEST Fracture::FiltersCxx-TestTetGenBowl Fracture::FiltersCxx-TestElasticStressBentBar
    Fracture::FiltersCxx-TestFractureCriterionNotchedBar Fracture::FiltersCxx-TestFractureSplitSlab
    Fracture::FiltersCxx-TestFractureSplitOneNode Fracture::FiltersCxx-TestFragmentLevelSetPane
    APPEND PROPERTY
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif ()
