# A project outside this repository, built against an installed tree:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.16)
project(FractureConsumer LANGUAGES C CXX) # C: ParaView's config looks for MPI's C interface
set(CMAKE_CXX_STANDARD 17)
find_package(Fracture REQUIRED)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE Fracture::Filters)
