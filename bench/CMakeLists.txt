# Benchmarks (not tests): run them by hand, they print their figures beside a reference.
add_executable(FractureBenchSplit bench_fracture_split.cxx)
target_link_libraries(FractureBenchSplit PRIVATE FractureCore VTK::FiltersSources
  VTK::FiltersGeneral VTK::CommonDataModel)

# The long run of Testing/Cxx's split property test.
add_executable(FractureBenchSplitProperty bench_split_property.cxx)
target_link_libraries(FractureBenchSplitProperty PRIVATE FractureCore Fracture::Filters VTK::IOXML)
target_include_directories(FractureBenchSplitProperty PRIVATE
  "${PROJECT_SOURCE_DIR}/Testing/Cxx" "${PROJECT_SOURCE_DIR}/Testing/Core")
target_compile_definitions(FractureBenchSplitProperty PRIVATE
  "FRACTURE_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")

# The bare step kernel of FractureSimulation (no fracture) against a naive C++ step; no VTK.
find_package(Threads REQUIRED)
add_executable(FractureBenchSimulationStep bench_simulation_step.cxx)
target_link_libraries(FractureBenchSimulationStep PRIVATE FractureCore Threads::Threads)

# The elasticity kernel behind vtkElasticStress, per tet, without VTK.
add_executable(FractureBenchElasticityKernel bench_elasticity_kernel.cxx)
target_link_libraries(FractureBenchElasticityKernel PRIVATE FractureCore Threads::Threads)
