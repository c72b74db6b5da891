find_package(Catch2 2 REQUIRED)
find_package(Threads REQUIRED)

# Generated problem families (and their runner), for the statistical tests and the benchmarks.
add_library(modus_problems STATIC problems/door_family.cpp problems/door_family_run.cpp)
target_include_directories(modus_problems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/problems)
target_link_libraries(modus_problems PUBLIC modus_all Threads::Threads)
include(Catch)

file(GLOB_RECURSE MODUS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/*.cpp)
add_executable(modus_tests ${MODUS_TEST_SOURCES})
target_link_libraries(modus_tests PRIVATE modus_all modus_problems Catch2::Catch2)
target_include_directories(modus_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cpp)
target_compile_definitions(modus_tests PRIVATE MODUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(modus_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
if(MODUS_SANITIZE)
  # GCC 12 with ASan reports a false "maybe uninitialized" inside libstdc++'s <regex>, which
  # Catch2 includes; it is not in our code.
  target_compile_options(modus_tests PRIVATE -Wno-maybe-uninitialized)
endif()
if(NOT MODUS_SANITIZE)
  # The door family's statistical test (hidden from discovery: about a minute and a half).
  add_test(NAME door_family COMMAND modus_tests "[family]" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
