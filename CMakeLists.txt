cmake_minimum_required(VERSION 3.25)
project(ImpactSPH VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(ISPH_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(ISPH_BUILD_TESTS "Build the test suite" ON)
option(ISPH_BUILD_BENCH "Build the benchmarks" ON)
option(ISPH_NATIVE "Build for this machine's CPU (-march=native: its vector units; the binary may not run elsewhere)" OFF)
option(ISPH_VECTORIZE_REPORT "Print the compiler's vectorisation report of the pair loops (-fopt-info-vec)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# ccache (Debian package) keeps rebuilds in fresh clones and worktrees incremental.
find_program(ISPH_CCACHE ccache)
if(ISPH_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${ISPH_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${ISPH_CCACHE})
endif()

add_compile_options(-Wall -Wextra)
# The math functions need not set errno (nothing here reads it after them): sqrt is then one
# instruction, which the vectoriser can use (the gravity walk's pair loops, 1.25x). And
# floating-point operations do not trap (no run enables FP exceptions; NaNs are caught by
# the guards): the vectoriser may then evaluate both sides of a select, which the pair
# loops' max, min and r > 0 ? . : . need. Neither flag changes what an operation computes;
# the loops it lets vectorise sum in their lanes' order (`omp simd`).
add_compile_options(-fno-math-errno -fno-trapping-math)
if(ISPH_NATIVE)
  add_compile_options(-march=native)
endif()
if(ISPH_VECTORIZE_REPORT)
  add_compile_options(-fopt-info-vec-optimized -fopt-info-vec-missed=${CMAKE_BINARY_DIR}/vectorize-missed.txt)
endif()
if(ISPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()


add_subdirectory(solver)
if(EXISTS ${CMAKE_SOURCE_DIR}/campaign/CMakeLists.txt)
  add_subdirectory(campaign)
endif()
if(ISPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ISPH_BUILD_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
