# The two executables: thin wiring over the layers below.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(rotorstudio-cli ${CLI_SOURCES})
target_link_libraries(rotorstudio-cli PRIVATE rotorstudio_engine rotorstudio_database rotorstudio_resources
  CLI11::CLI11 nlohmann_json::nlohmann_json rotorstudio_warnings)
if(ROTORSTUDIO_HAS_MPI)
  target_link_libraries(rotorstudio-cli PRIVATE rotorstudio_distributed)
  target_compile_definitions(rotorstudio-cli PRIVATE ROTORSTUDIO_HAS_MPI=1)
else()
  target_compile_definitions(rotorstudio-cli PRIVATE ROTORSTUDIO_HAS_MPI=0)
endif()
# With Qt, `reproduce` renders its figures as PNG (report/); without, it writes their data only.
if(ROTORSTUDIO_GUI)
  target_link_libraries(rotorstudio-cli PRIVATE rotorstudio_report)
  target_compile_definitions(rotorstudio-cli PRIVATE ROTORSTUDIO_HAS_PLOTS=1)
else()
  # The chart data header (report/include/rotorstudio/report/charts.hpp) needs no Qt.
  target_include_directories(rotorstudio-cli PRIVATE ${PROJECT_SOURCE_DIR}/report/include)
  target_compile_definitions(rotorstudio-cli PRIVATE ROTORSTUDIO_HAS_PLOTS=0)
endif()

if(ROTORSTUDIO_GUI)
  file(GLOB GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
  add_executable(rotorstudio ${GUI_SOURCES})
  target_link_libraries(rotorstudio PRIVATE rotorstudio_ui rotorstudio_warnings)
endif()
