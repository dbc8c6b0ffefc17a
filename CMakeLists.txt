cmake_minimum_required(VERSION 3.16)
project(restricted_lod CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Exact predicates rely on IEEE rounding of each operation: no fused multiply-add contraction.
add_compile_options(-ffp-contract=off -Wall -Wextra)

# Sanitizer builds (scripts/sanitize.mjs, scripts/fuzz.mjs), each in a build directory of its own:
# -DRLOD_SANITIZE=address,undefined instruments the core and the tests; -DRLOD_FUZZ=ON (clang) also
# adds libFuzzer's coverage instrumentation and the fuzz targets in tests/fuzz.
set(RLOD_SANITIZE "" CACHE STRING "sanitizers to build with, e.g. address,undefined (empty: none)")
option(RLOD_FUZZ "build the libFuzzer targets in tests/fuzz (clang)" OFF)
if(RLOD_SANITIZE AND NOT EMSCRIPTEN)
  add_compile_options(-fsanitize=${RLOD_SANITIZE} -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${RLOD_SANITIZE} -fno-sanitize-recover=undefined)
endif()
if(RLOD_FUZZ AND NOT EMSCRIPTEN)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The wasm builds optimise across files at link time: the same output, a little faster. Wasm SIMD
# (-msimd128) measured no faster and is left off.
if(EMSCRIPTEN)
  add_compile_options(-flto)
  add_link_options(-flto)
endif()

# src/ in folders by layer (docs/DESIGN.md "Where each part lives"); includes are src-relative.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
add_library(rlod_core STATIC ${CORE_SOURCES})
target_include_directories(rlod_core PUBLIC ${CMAKE_SOURCE_DIR}/src)

if(EMSCRIPTEN)
  # Two builds of the same bindings: a CommonJS one for Node (given the .wasm bytes by wasm/node.js)
  # and an ES module for browsers, workers and bundlers (it has no Node branch).
  # Memory grows by at least 10% at a time (Emscripten's default is 20%): the wrapper reserves a
  # build's measured need up front, so growth past it is small and should not overshoot by much.
  set(RLOD_LINK_FLAGS
    --bind -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=4GB -sINITIAL_MEMORY=32MB -sMEMORY_GROWTH_GEOMETRIC_STEP=0.1
    -sMODULARIZE=1 -sEXPORT_NAME=createRestrictedLod -sFILESYSTEM=0
    -sEXPORTED_FUNCTIONS=_malloc,_free -sEXPORTED_RUNTIME_METHODS=HEAPU8 -sABORTING_MALLOC=0)
  foreach(flavour node web)
    add_executable(rlod_${flavour} ${CMAKE_SOURCE_DIR}/wasm/bindings.cpp ${CMAKE_SOURCE_DIR}/wasm/region_bindings.cpp)
    target_link_libraries(rlod_${flavour} rlod_core)
    set_target_properties(rlod_${flavour} PROPERTIES OUTPUT_NAME restricted-lod.${flavour})
  endforeach()
  target_link_options(rlod_node PRIVATE ${RLOD_LINK_FLAGS} -sENVIRONMENT=node)
  set_target_properties(rlod_node PROPERTIES SUFFIX .cjs)
  target_link_options(rlod_web PRIVATE ${RLOD_LINK_FLAGS} -sENVIRONMENT=web,worker -sEXPORT_ES6=1)
  set_target_properties(rlod_web PROPERTIES SUFFIX .js)
else()
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(Threads REQUIRED)
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/native/*_test.cpp)
  foreach(test_source ${TEST_SOURCES})
    get_filename_component(test_name ${test_source} NAME_WE)
    add_executable(${test_name} ${test_source})
    target_link_libraries(${test_name} rlod_core GTest::gtest_main Threads::Threads)
    add_test(NAME ${test_name} COMMAND ${test_name})
  endforeach()
  # Each fuzz target replays its corpus (seeds and findings) as a test, without libFuzzer.
  if(NOT RLOD_FUZZ)
    file(GLOB REPLAY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/fuzz/*_fuzz.cpp)
    foreach(fuzz_source ${REPLAY_SOURCES})
      get_filename_component(fuzz_name ${fuzz_source} NAME_WE)
      string(REGEX REPLACE "_fuzz$" "" target_name ${fuzz_name})
      add_executable(${target_name}_replay ${fuzz_source} ${CMAKE_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
      target_include_directories(${target_name}_replay PRIVATE ${CMAKE_SOURCE_DIR}/tests/native ${CMAKE_SOURCE_DIR}/tests/fuzz)
      target_link_libraries(${target_name}_replay rlod_core)
      add_test(NAME ${target_name}_replay COMMAND ${target_name}_replay ${CMAKE_SOURCE_DIR}/tests/fuzz/corpus/${target_name})
    endforeach()
  endif()
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/native/*_bench.cpp)
    foreach(bench_source ${BENCH_SOURCES})
      get_filename_component(bench_name ${bench_source} NAME_WE)
      add_executable(${bench_name} ${bench_source})
      target_link_libraries(${bench_name} rlod_core benchmark::benchmark_main)
    endforeach()
  endif()
endif()

# libFuzzer targets (scripts/fuzz.mjs): tests/fuzz/NAME_fuzz.cpp becomes NAME_fuzz, against the core.
if(RLOD_FUZZ AND NOT EMSCRIPTEN)
  file(GLOB FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/fuzz/*_fuzz.cpp)
  foreach(fuzz_source ${FUZZ_SOURCES})
    get_filename_component(fuzz_name ${fuzz_source} NAME_WE)
    add_executable(${fuzz_name} ${fuzz_source})
    target_include_directories(${fuzz_name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/native ${CMAKE_SOURCE_DIR}/tests/fuzz)
    target_link_libraries(${fuzz_name} rlod_core)
    target_link_options(${fuzz_name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
