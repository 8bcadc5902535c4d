# rotorstudio_engine: the physics and the optimizers. C++20 + Eigen, and pagmo2 behind
# rotorstudio_pagmo; no Qt, no SQLite.

# rotorstudio_pagmo: pagmo2's algorithms behind pagmo/pagmo_stepper.hpp, a shared library of its
# own built for the compiler's default instruction set (pagmo's, not ROTORSTUDIO_ARCH) with only
# makePagmoStepper visible. pagmo's CMA-ES holds Eigen matrices, which Eigen allocates with
# 32-byte alignment under -march=x86-64-v3 and 16 in pagmo's own build: engine code that copied
# or freed them crashed ("double free or corruption"). Hidden symbols keep this library's Eigen
# code its own. For the same reason it is not instrumented by the sanitizer build: under
# -fsanitize=address Eigen stops relying on glibc's 16-byte aligned malloc and frees with its own
# offset scheme what pagmo allocated with plain malloc ("attempting free on address which was not
# malloc()-ed" in pagmo::cmaes::evolve).
add_library(rotorstudio_pagmo SHARED ${CMAKE_CURRENT_SOURCE_DIR}/pagmo/pagmo_stepper.cpp)
get_target_property(pagmo_options rotorstudio_pagmo COMPILE_OPTIONS)
if(pagmo_options)
  list(FILTER pagmo_options EXCLUDE REGEX "^-march=|^-fsanitize=|^-fno-sanitize-recover")
  set_target_properties(rotorstudio_pagmo PROPERTIES COMPILE_OPTIONS "${pagmo_options}")
endif()
set_target_properties(rotorstudio_pagmo PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(rotorstudio_pagmo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/pagmo)
target_link_libraries(rotorstudio_pagmo PRIVATE Pagmo::pagmo rotorstudio_warnings)
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/rotorstudio/version.hpp @ONLY)

file(GLOB_RECURSE ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(rotorstudio_engine STATIC ${ENGINE_SOURCES})
target_include_directories(rotorstudio_engine
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/generated
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rotorstudio_engine
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json rotorstudio_pagmo rotorstudio_warnings)
