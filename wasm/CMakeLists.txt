# The core compiled to an ES module + .wasm for the page's worker (web,worker), and a
# CommonJS build of the same bindings for tests and benchmarks under node.
set(MODUS_WASM_LINK --bind -fexceptions -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=33554432 -sMODULARIZE=1
    -sEXPORT_NAME=createModus -sFILESYSTEM=0)

add_executable(modus_web bindings.cpp)
target_link_libraries(modus_web PRIVATE modus_all)
target_link_options(modus_web PRIVATE ${MODUS_WASM_LINK} -sEXPORT_ES6=1 -sENVIRONMENT=web,worker)
set_target_properties(modus_web PROPERTIES OUTPUT_NAME modus SUFFIX ".mjs"
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_SOURCE_DIR}/web/generated)

add_executable(modus_node bindings.cpp)
target_link_libraries(modus_node PRIVATE modus_all)
target_link_options(modus_node PRIVATE ${MODUS_WASM_LINK} -sENVIRONMENT=node)
set_target_properties(modus_node PROPERTIES OUTPUT_NAME modus_node SUFFIX ".cjs"
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
