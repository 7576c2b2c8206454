# GoogleTest suite; tests/ mirrors the source tree. Every `*_test.cpp` is one executable;
# files named `*_slow_test.cpp` carry the `slow` label (valve-level / long runs).
# ctest runs tests in parallel (-j nproc), so each test runs single-threaded
# (OMP_NUM_THREADS=1): oversubscribed OpenMP/BLAS threads spin and slow everything down.
file(GLOB_RECURSE VALVEPLAN_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
# test_main.cpp is each executable's main(), with the programs' process settings.
list(FILTER VALVEPLAN_TEST_SUPPORT_SOURCES EXCLUDE REGEX ".*/test_main\\.cpp$")
add_library(valveplan_test_main OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/support/test_main.cpp)
target_link_libraries(valveplan_test_main PRIVATE valveplan::app GTest::gtest valveplan_warnings)
add_library(valveplan_test_support STATIC ${VALVEPLAN_TEST_SUPPORT_SOURCES})
target_include_directories(valveplan_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valveplan_test_support PUBLIC valveplan::fem GTest::gtest
                      PRIVATE valveplan_warnings)
target_compile_definitions(valveplan_test_support PUBLIC
  VALVEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VALVEPLAN_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  VALVEPLAN_BINARY="$<TARGET_FILE:valveplan>")

file(GLOB_RECURSE VALVEPLAN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${VALVEPLAN_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE valveplan_test_main valveplan_test_support valveplan::app
                        valveplan_warnings)
  add_dependencies(${name} valveplan)
  if(name MATCHES "_slow_test$")
    gtest_discover_tests(${name} PROPERTIES LABELS slow TIMEOUT 1500 ENVIRONMENT OMP_NUM_THREADS=1
                         DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS fast TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1
                         DISCOVERY_TIMEOUT 60)
  endif()
endforeach()
