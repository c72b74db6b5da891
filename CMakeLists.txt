cmake_minimum_required(VERSION 3.20)
project(modus LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(MODUS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_compile_options(-Wall -Wextra)
# Same plan natively and in WebAssembly: no fused multiply-adds, no SIMD reordering of sums.
add_compile_options(-ffp-contract=off)
add_compile_definitions(EIGEN_DONT_VECTORIZE EIGEN_MPL2_ONLY)

find_package(Eigen3 3.3 REQUIRED NO_MODULE PATHS /usr/share/eigen3/cmake NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)

# Header-only libraries that live in /usr/include are copied into the build tree, because
# /usr/include must never reach em++ (its glibc headers break the wasm sysroot).
set(MODUS_HOST_INCLUDE ${CMAKE_BINARY_DIR}/hostinc)
file(COPY /usr/include/nlohmann DESTINATION ${MODUS_HOST_INCLUDE})
add_library(modus_json INTERFACE)
target_include_directories(modus_json SYSTEM INTERFACE ${MODUS_HOST_INCLUDE})

if(MODUS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(cpp)

if(EMSCRIPTEN)
  add_subdirectory(wasm)
else()
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
