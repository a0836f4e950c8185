# Plain C++ kernels on flat arrays: no VTK here, so they can be unit-tested on their own
# (Testing/Core) and called from the filters, the simulation and anything else.
add_library(FractureCore STATIC
  FractureSplit.cxx
  Elasticity.cxx
  ElasticityBatch.cxx
  FractureCriterion.cxx
  FractureSimulation.cxx
  SurfaceContact.cxx
  FragmentLevelSet.cxx
  TetGenTetrahedralize.cxx)
target_include_directories(FractureCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(FractureCore PUBLIC Eigen3::Eigen OpenVDB::openvdb)
# The batch kernel's lane loops vectorise (with libmvec's acos and cos) only with OpenMP's
# simd pragmas, without errno from math functions and without trapping floating-point
# exceptions (comparisons may then be evaluated on every lane); none changes results.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(ElasticityBatch.cxx PROPERTIES COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno;-fno-trapping-math")
endif()
