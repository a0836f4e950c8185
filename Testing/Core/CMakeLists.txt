# Unit tests of the VTK-free kernels: plain executables on flat arrays.
foreach (_test IN ITEMS TestCrackRemesher TestElasticity TestElasticityBatch TestFractureCriteria TestFractureSimulation TestImplicitDamping TestSurfaceContact
    TestFragmentLevelSet
    TestSurfaceTopology)
  add_executable(${_test} ${_test}.cxx)
  target_link_libraries(${_test} PRIVATE FractureCore)
  add_test(NAME FractureCore-${_test} COMMAND ${_test})
endforeach ()
