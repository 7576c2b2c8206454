# valveplan::fem: the forward model (mesh, energy terms, solver, contact, metrics, file
# formats). Links no optimizer (DESIGN.md §1).
file(GLOB_RECURSE VALVEPLAN_FEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(valveplan_fem STATIC ${VALVEPLAN_FEM_SOURCES})
add_library(valveplan::fem ALIAS valveplan_fem)
target_include_directories(valveplan_fem PUBLIC ${PROJECT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
# Provenance: the git commit of the source tree at configure time ("unknown" outside git).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE VALVEPLAN_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0 OR VALVEPLAN_GIT_HASH STREQUAL "")
  set(VALVEPLAN_GIT_HASH "unknown")
endif()
target_compile_definitions(valveplan_fem PUBLIC ${HDF5_DEFINITIONS}
  VALVEPLAN_VERSION="${PROJECT_VERSION}" VALVEPLAN_GIT_HASH="${VALVEPLAN_GIT_HASH}")
target_link_libraries(valveplan_fem
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX SuiteSparse::CHOLMOD SuiteSparse::UMFPACK
         tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES}
  PRIVATE pugixml::pugixml ZLIB::ZLIB valveplan_warnings)
