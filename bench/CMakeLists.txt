# Google Benchmark programs: build/bin/bench_*; run them with ./dev bench. Figures go to
# docs/performance.md with the machine they were measured on.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/support/benchmark_main.cpp)
  target_link_libraries(${name} PRIVATE rotorstudio_engine rotorstudio_database rotorstudio_resources
    benchmark::benchmark rotorstudio_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

# figures_table: docs/performance.md's figures from the benchmarks' JSON output (./dev bench).
add_executable(figures_table ${CMAKE_CURRENT_SOURCE_DIR}/support/figures_table.cpp)
target_link_libraries(figures_table PRIVATE nlohmann_json::nlohmann_json rotorstudio_warnings)

# bench_mpi: an MPI program that starts itself under mpirun (2 ranks) when started plainly.
if(ROTORSTUDIO_HAS_MPI)
  add_executable(bench_mpi ${CMAKE_CURRENT_SOURCE_DIR}/mpi/bench_mpi.cpp)
  target_link_libraries(bench_mpi PRIVATE rotorstudio_distributed rotorstudio_resources
    benchmark::benchmark rotorstudio_warnings)
  target_compile_definitions(bench_mpi PRIVATE ROTORSTUDIO_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
