# Plain C++ kernels on flat arrays: no VTK here, so they can be unit-tested on their own
# (Testing/Core) and called from the filters, the simulation and anything else.
add_library(FractureCore STATIC
  CrackRemesher.cxx
  Elasticity.cxx
  FractureCriteria.cxx
  FractureSimulation.cxx
  FragmentLevelSet.cxx
  SurfaceTopology.cxx)
target_include_directories(FractureCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(FractureCore PUBLIC Eigen3::Eigen OpenVDB::openvdb)
