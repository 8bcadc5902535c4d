# ROTORSTUDIO_ARCH: the instruction set every target is compiled for (-march=...). RotorStudio is
# built where it runs (./dev builds from source; no binaries are shipped), and with AVX2 and FMA
# (x86-64-v3) the evaluation's dense products, LU factorisations and automatic differentiation
# run about 30 % faster than with the x86-64 baseline (docs/performance.md). x86-64-v3 rather than
# native: the same code on every machine with it, and valgrind (callgrind) runs it, which it
# does not do with AVX-512. The level is used only if this machine runs a program built for it;
# otherwise, or with ROTORSTUDIO_ARCH empty, the compiler's default applies.
set(ROTORSTUDIO_ARCH "x86-64-v3" CACHE STRING "Instruction set for -march (empty: compiler default)")
if(ROTORSTUDIO_ARCH)
  include(CheckCXXSourceRuns)
  string(MAKE_C_IDENTIFIER "ROTORSTUDIO_RUNS_MARCH_${ROTORSTUDIO_ARCH}" arch_check)
  set(CMAKE_REQUIRED_FLAGS "-march=${ROTORSTUDIO_ARCH}")
  check_cxx_source_runs("
    #include <cmath>
    int main(int argc, char**) { volatile double x = argc; return std::fma(x, x, -1.0) == 0.0 ? 0 : 1; }"
    ${arch_check})
  unset(CMAKE_REQUIRED_FLAGS)
  if(${arch_check})
    add_compile_options(-march=${ROTORSTUDIO_ARCH})
  else()
    message(STATUS "-march=${ROTORSTUDIO_ARCH} does not build or run here; the compiler's default applies")
  endif()
endif()
