# Benchmarks (not tests): run them by hand, they print their figures beside a reference.
add_executable(FractureBenchSplit bench_fracture_split.cxx)
target_link_libraries(FractureBenchSplit PRIVATE FractureCore VTK::FiltersSources
  VTK::FiltersGeneral VTK::CommonDataModel)
