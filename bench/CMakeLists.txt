# Benchmarks (not tests): run them by hand, they print their figures beside a reference.
add_executable(FractureBenchFractureSplit bench_fracture_split.cxx)
target_link_libraries(FractureBenchFractureSplit PRIVATE FractureCore VTK::FiltersSources
  VTK::FiltersGeneral VTK::CommonDataModel)

# The long run of Testing/Cxx's split property test.
add_executable(FractureBenchFractureSplitProperty bench_fracture_split_property.cxx)
target_link_libraries(FractureBenchFractureSplitProperty PRIVATE FractureCore Fracture::Filters VTK::IOXML)
target_include_directories(FractureBenchFractureSplitProperty PRIVATE
  "${PROJECT_SOURCE_DIR}/Testing/Cxx" "${PROJECT_SOURCE_DIR}/Testing/Core")
target_compile_definitions(FractureBenchFractureSplitProperty PRIVATE
  "FRACTURE_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")

# The bare step kernel of FractureSimulation (no fracture) against a naive C++ step; no VTK.
find_package(Threads REQUIRED)
add_executable(FractureBenchSimulationStep bench_simulation_step.cxx)
target_link_libraries(FractureBenchSimulationStep PRIVATE FractureCore Threads::Threads)

# The elasticity kernel behind vtkElasticStress, per tet, without VTK.
add_executable(FractureBenchElasticStressKernel bench_elastic_stress_kernel.cxx)
target_link_libraries(FractureBenchElasticStressKernel PRIVATE FractureCore Threads::Threads)
