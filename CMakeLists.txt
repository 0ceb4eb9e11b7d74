cmake_minimum_required(VERSION 3.20)
project(Helmwave VERSION 0.1.0 LANGUAGES C CXX)

# ---------------------------------------------------------------------------------------------------
# Build settings: C++17, Release by default, warnings on, binaries in build/bin.
# ---------------------------------------------------------------------------------------------------
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(HELMWAVE_BUILD_GUI "Build the Qt desktop application" ON)
option(HELMWAVE_BUILD_RENDER "Build the VTK scene library and headless renderer" ON)
option(HELMWAVE_BUILD_TESTS "Build the tests" ON)
option(HELMWAVE_BUILD_BENCH "Build the benchmarks" ON)
option(HELMWAVE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

# Warnings apply to our own targets only (never to third-party headers, which are SYSTEM includes).
add_library(helmwave_warnings INTERFACE)
target_compile_options(helmwave_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                                   -Wold-style-cast -Woverloaded-virtual -Wnull-dereference)
if(HELMWAVE_WARNINGS_AS_ERRORS)
  target_compile_options(helmwave_warnings INTERFACE -Werror)
endif()
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3)
endif()

# ---------------------------------------------------------------------------------------------------
# Dependencies (Debian 12 packages; scripts/install-deps installs them).
# ---------------------------------------------------------------------------------------------------
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
# CGAL 5.5 (header-only): edge-collapse coarsening of mesh files, used by core/io/mesh_coarsening.cpp only.
find_package(CGAL 5.5 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
pkg_check_modules(OPENBLAS REQUIRED IMPORTED_TARGET openblas)

if(HELMWAVE_BUILD_RENDER)
  # VTK 9.1 (Debian): its VTK::mpi module names MPI::MPI_C in its link interface even though none of the
  # modules used here need MPI; without that target generation fails (docs/rendering.md). Use the real MPI
  # when it is installed, otherwise an empty imported stand-in.
  find_package(MPI QUIET COMPONENTS C)
  if(NOT TARGET MPI::MPI_C)
    add_library(MPI::MPI_C INTERFACE IMPORTED)
  endif()
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor RenderingCore RenderingOpenGL2 InteractionStyle RenderingFreeType
    RenderingAnnotation IOImage ImagingCore ChartsCore ViewsContext2D RenderingContext2D
    RenderingContextOpenGL2 FiltersCore FiltersGeneral FiltersSources
    OPTIONAL_COMPONENTS GUISupportQt)
endif()

set(HELMWAVE_RESOURCE_DIR "${CMAKE_SOURCE_DIR}/resources")
set(HELMWAVE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared")

add_subdirectory(core)
if(HELMWAVE_BUILD_RENDER)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(HELMWAVE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(HELMWAVE_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is skipped")
  endif()
endif()
