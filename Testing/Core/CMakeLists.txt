# Unit tests of the VTK-free kernels: plain executables on flat arrays. A kernel named after
# its stage whose test name Testing/Cxx already uses for the filter's test gets "Kernel"
# (TestFractureSplitKernel, TestTetGenTetrahedralizeKernel).
foreach (_test IN ITEMS TestElasticity TestElasticityBatch TestFractureCriterion
    TestFractureSimulation TestFractureSplitKernel TestFragmentLevelSet TestImplicitDamping
    TestSurfaceContact TestTetGenTetrahedralizeKernel)
  add_executable(${_test} ${_test}.cxx)
  target_link_libraries(${_test} PRIVATE FractureCore)
  add_test(NAME FractureCore-${_test} COMMAND ${_test})
endforeach ()
