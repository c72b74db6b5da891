add_executable(modus_bench bench_main.cpp)
target_link_libraries(modus_bench PRIVATE modus_core)
set_target_properties(modus_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
