# Tests mirror the source tree. Each folder is one executable with one CTest label; every test
# has a timeout. Speed is never asserted here: benchmarks live in bench/.
include(GoogleTest)
find_package(GTest REQUIRED)

# rotorstudio_gtest(NAME LABEL TIMEOUT_S LIBS...): a GoogleTest executable from tests/NAME/*.cpp.
function(rotorstudio_gtest name label timeout)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main rotorstudio_warnings)
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${name} PRIVATE
    ROTORSTUDIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${label} TIMEOUT ${timeout})
endfunction()

rotorstudio_gtest(engine engine 120 rotorstudio_engine nlohmann_json::nlohmann_json)
# 600 s: the FET-against-time-marching test takes about 15 s here and 15 times that under
# AddressSanitizer (the CI's second pass).
rotorstudio_gtest(validation validation 600 rotorstudio_engine nlohmann_json::nlohmann_json)
# Many full evaluations (minutes): run by ./dev test, left out of the sanitizer pass.
rotorstudio_gtest(slow slow 600 rotorstudio_engine rotorstudio_database SQLite::SQLite3
  nlohmann_json::nlohmann_json)
rotorstudio_gtest(database database 120 rotorstudio_database SQLite::SQLite3)
rotorstudio_gtest(cli cli 120 rotorstudio_engine nlohmann_json::nlohmann_json)
# `reproduce --quick` end to end (minutes): run by ./dev test, left out of the sanitizer pass.
# The report's tests compile its sources (app/cli/) in: they need no run.
rotorstudio_gtest(reproduce reproduce 1200 rotorstudio_engine nlohmann_json::nlohmann_json)
target_sources(test_reproduce PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cpp
  ${PROJECT_SOURCE_DIR}/app/cli/results_report.cpp ${PROJECT_SOURCE_DIR}/app/cli/evaluation_json.cpp
  ${PROJECT_SOURCE_DIR}/app/cli/reproduction_lookup.cpp)
target_include_directories(test_reproduce PRIVATE ${PROJECT_SOURCE_DIR}/report/include)
target_compile_definitions(test_reproduce PRIVATE
  ROTORSTUDIO_EXPECT_PNG=$<IF:$<BOOL:${ROTORSTUDIO_GUI}>,1,0>)
# `mpirun -n 1-4 rotorstudio-cli` (seconds): where MPI is built in (tests/mpi/mpi_jobs.cpp gives
# mpirun the environment it needs to run as root and oversubscribed).
if(ROTORSTUDIO_HAS_MPI)
  rotorstudio_gtest(mpi mpi 600 rotorstudio_database SQLite::SQLite3 nlohmann_json::nlohmann_json)
  target_compile_definitions(test_mpi PRIVATE ROTORSTUDIO_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  # Several runs at once over the ranks (seconds): a program that mpirun starts itself, as three
  # ranks (oversubscribed), with the environment a root test machine needs.
  add_executable(test_mpi_runs ${CMAKE_CURRENT_SOURCE_DIR}/mpi_runs/test_concurrent_runs_over_ranks.cpp)
  target_link_libraries(test_mpi_runs PRIVATE rotorstudio_distributed nlohmann_json::nlohmann_json
    GTest::gtest rotorstudio_warnings)
  target_include_directories(test_mpi_runs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_mpi_runs PRIVATE ROTORSTUDIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME mpi.ConcurrentRunsOverRanks COMMAND ${MPIEXEC_EXECUTABLE} -n 3 --bind-to none
    $<TARGET_FILE:test_mpi_runs>)
  set_tests_properties(mpi.ConcurrentRunsOverRanks PROPERTIES LABELS mpi TIMEOUT 300
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endif()

foreach(cli_user IN ITEMS test_cli test_slow test_reproduce test_mpi)
  if(TARGET ${cli_user})
    add_dependencies(${cli_user} rotorstudio-cli)
    target_compile_definitions(${cli_user} PRIVATE ROTORSTUDIO_CLI="$<TARGET_FILE:rotorstudio-cli>")
  endif()
endforeach()

if(ROTORSTUDIO_GUI)
  set(CMAKE_AUTOMOC ON)
  file(GLOB ui_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/test_*.cpp)
  foreach(source IN LISTS ui_tests)
    get_filename_component(name ${source} NAME_WE)
    add_executable(ui_${name} ${source})
    target_link_libraries(ui_${name} PRIVATE rotorstudio_ui Qt6::Test rotorstudio_warnings)
    add_test(NAME ui.${name} COMMAND ui_${name})
    # A home of its own per test program: the app's settings (recent files) live there, and two
    # programs that run at once (ctest -j) must not edit one settings file.
    set(home ${CMAKE_CURRENT_BINARY_DIR}/ui_home/${name})
    file(MAKE_DIRECTORY ${home})
    set_tests_properties(ui.${name} PROPERTIES LABELS ui TIMEOUT 120
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen;HOME=${home};XDG_CONFIG_HOME=${home}/.config")
  endforeach()
  # The app's own command line: this test runs the built binary.
  add_dependencies(ui_test_gui_command_line rotorstudio)
  target_compile_definitions(ui_test_gui_command_line PRIVATE
    ROTORSTUDIO_GUI_BINARY="$<TARGET_FILE:rotorstudio>")
  # The Sweep tab's points against `rotorstudio-cli sweep`'s: this test runs the built CLI.
  add_dependencies(ui_test_sweep_panel rotorstudio-cli)
  target_compile_definitions(ui_test_sweep_panel PRIVATE
    ROTORSTUDIO_CLI="$<TARGET_FILE:rotorstudio-cli>")
endif()

# Report figures (rotorstudio_report): PNG charts rendered offscreen.
if(ROTORSTUDIO_GUI)
  add_executable(test_report ${CMAKE_CURRENT_SOURCE_DIR}/report/test_report_plots.cpp)
  target_link_libraries(test_report PRIVATE rotorstudio_report Qt6::Widgets
    GTest::gtest GTest::gtest_main rotorstudio_warnings)
  gtest_discover_tests(test_report TEST_PREFIX "report." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS report TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()
