# rotorstudio_report: report figures (bar and line charts) rendered offscreen to PNG with Qwt.
# Its header takes plain data and names no Qt type, so Qt and Qwt stay private to it.
add_library(rotorstudio_report STATIC
  src/bar_chart.cpp src/line_chart.cpp src/offscreen_session.cpp src/plot_style.cpp)
target_include_directories(rotorstudio_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rotorstudio_report PRIVATE Qt6::Widgets Qwt::Qwt rotorstudio_warnings)
