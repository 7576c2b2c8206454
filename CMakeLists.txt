# ValvePlan: optimization-driven planner for transcatheter mitral valve repair.
# One library target per top-level folder, each with a valveplan:: alias (DESIGN.md §1).
cmake_minimum_required(VERSION 3.22)
project(valveplan VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(VALVEPLAN_WERROR "Treat warnings as errors" OFF)
option(VALVEPLAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VALVEPLAN_NATIVE "Tune for the build machine (-march=native)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(SuiteSparseLibs REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(pugixml REQUIRED CONFIG)
find_package(ZLIB REQUIRED)

# Warnings for project targets only.
add_library(valveplan_warnings INTERFACE)
target_compile_options(valveplan_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wno-deprecated-copy $<$<BOOL:${VALVEPLAN_WERROR}>:-Werror>)
if(VALVEPLAN_NATIVE)
  target_compile_options(valveplan_warnings INTERFACE -march=native)
endif()

add_subdirectory(fem)
add_subdirectory(app)

if(VALVEPLAN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
