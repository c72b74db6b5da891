add_library(modus_bench_support STATIC bench_support.cpp)
target_link_libraries(modus_bench_support PUBLIC modus_all)

add_executable(modus_bench_doors door_family_main.cpp)
target_link_libraries(modus_bench_doors PRIVATE modus_bench_support modus_problems)
set_target_properties(modus_bench_doors PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(modus_bench bench_main.cpp)
target_link_libraries(modus_bench PRIVATE modus_bench_support)
set_target_properties(modus_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Our RRT against OMPL's RRTConnect (bench/arm_rrt_main.cpp): only when OMPL is installed
# (Debian's libompl-dev; `make bench` installs it), and not in the sanitizer build. Nothing
# else needs OMPL.
option(MODUS_BENCH_OMPL "Build modus_bench_rrt (our RRT against OMPL's RRTConnect) when OMPL is found" ON)
if(MODUS_BENCH_OMPL AND NOT MODUS_SANITIZE)
  find_package(ompl QUIET)
endif()
if(MODUS_BENCH_OMPL AND NOT MODUS_SANITIZE AND OMPL_FOUND)
  # Debian's omplConfig.cmake also lists libboost_*.so development links that libompl-dev does
  # not install; libompl.so alone is enough (it names its own dependencies).
  find_library(MODUS_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} NO_DEFAULT_PATH)
  add_executable(modus_bench_rrt arm_rrt_main.cpp reach_problem_set.cpp rrt_run.cpp modus_rrt_run.cpp
                                 ompl_rrt_connect.cpp ompl_direction_probe.cpp rrt_summary.cpp)
  target_include_directories(modus_bench_rrt SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
  target_link_libraries(modus_bench_rrt PRIVATE modus_bench_support ${MODUS_OMPL_LIBRARY})
  target_compile_definitions(modus_bench_rrt PRIVATE MODUS_OMPL_VERSION="${OMPL_VERSION}")
  set_target_properties(modus_bench_rrt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  message(STATUS "modus: OMPL ${OMPL_VERSION} found, building modus_bench_rrt")
else()
  message(STATUS "modus: OMPL not used, modus_bench_rrt not built")
endif()
