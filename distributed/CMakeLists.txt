# rotorstudio_distributed: a study's candidates evaluated over the ranks of an MPI job (Open MPI,
# FindMPI). Built when ROTORSTUDIO_MPI is ON and MPI is found; without it, everything else works
# and the command line runs in one process.
file(GLOB_RECURSE DISTRIBUTED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(rotorstudio_distributed STATIC ${DISTRIBUTED_SOURCES})
target_include_directories(rotorstudio_distributed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rotorstudio_distributed
  PUBLIC rotorstudio_engine MPI::MPI_CXX
  PRIVATE rotorstudio_warnings)
