cmake_minimum_required(VERSION 3.20)
project(knudsen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# No -march=native, no FMA contraction, no fast-math: the same seed gives the same bits on any
# x86-64. -O3 over -O2: 27% more collisions per second in the engine benchmark.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -ffp-contract=off)
option(KNUDSEN_NATIVE "Compile for this machine's processor (-march=native; make NATIVE=1)" OFF)
if(KNUDSEN_NATIVE)
  add_compile_options(-march=native)
endif()
# GCC 12 at -O3 warns falsely about std::string appends in libstdc++ (GCC bug 105329); with the
# precompiled headers below the same inlining also gives bogus -Wstringop-overflow, -overread and
# -Warray-bounds inside char_traits.h (GCC bug 105651). Real out-of-bounds accesses are the
# sanitizers' job (make sanitize).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict -Wno-stringop-overflow -Wno-stringop-overread -Wno-array-bounds)
endif()

option(KNUDSEN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (clang; make sanitize)" OFF)
if(KNUDSEN_SANITIZE)
  # -O1 with line tables: the tree builds in about 2.5 min on 2 cores, so CI can afford it on
  # every run, and reports still give file and line.
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -gline-tables-only")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# The version string: the project version and the git commit, refreshed at every build.
set(KNUDSEN_GENERATED ${CMAKE_BINARY_DIR}/generated)
add_custom_target(knudsen_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${KNUDSEN_GENERATED}/common/version.h
          -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/tools/version.cmake
  BYPRODUCTS ${KNUDSEN_GENERATED}/common/version.h)

file(GLOB_RECURSE KNUDSEN_CORE_SOURCES CONFIGURE_DEPENDS
     src/common/*.cpp src/engine/*.cpp src/observers/*.cpp src/models/*.cpp src/runs/*.cpp src/analysis/*.cpp src/report/*.cpp)
add_library(knudsen_core STATIC ${KNUDSEN_CORE_SOURCES})
# Precompiled headers: nlohmann/json alone takes 5 s of every translation unit that includes it,
# and most do; the tests add Catch2 (3 s). About a third of a fresh build.
set(KNUDSEN_PCH <nlohmann/json.hpp> <algorithm> <cmath> <cstdint> <limits> <string> <vector>)
target_precompile_headers(knudsen_core PRIVATE ${KNUDSEN_PCH})
add_dependencies(knudsen_core knudsen_version)
target_include_directories(knudsen_core PUBLIC src ${KNUDSEN_GENERATED})
target_link_libraries(knudsen_core PUBLIC Eigen3::Eigen GSL::gsl nlohmann_json::nlohmann_json Threads::Threads)

# Commands register themselves by static objects, so they live in the executable, not the library.
file(GLOB KNUDSEN_COMMAND_SOURCES CONFIGURE_DEPENDS src/commands/*.cpp)
add_executable(knudsen src/main.cpp ${KNUDSEN_COMMAND_SOURCES})
target_link_libraries(knudsen PRIVATE knudsen_core)
target_precompile_headers(knudsen REUSE_FROM knudsen_core)

# One benchmark executable per bench/NAME.cpp: build/knudsen-bench-NAME, run by `make bench`.
file(GLOB KNUDSEN_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
foreach(src ${KNUDSEN_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(knudsen-bench-${name} ${src})
  target_link_libraries(knudsen-bench-${name} PRIVATE knudsen_core)
  target_precompile_headers(knudsen-bench-${name} REUSE_FROM knudsen_core)
endforeach()

enable_testing()
find_package(Catch2 2 REQUIRED)
include(Catch)
file(GLOB_RECURSE KNUDSEN_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
list(FILTER KNUDSEN_TEST_SOURCES EXCLUDE REGEX "/tests/fuzz/")
add_executable(knudsen-tests ${KNUDSEN_TEST_SOURCES})
target_link_libraries(knudsen-tests PRIVATE knudsen_core Catch2::Catch2)
target_precompile_headers(knudsen-tests PRIVATE ${KNUDSEN_PCH} <catch2/catch.hpp>)
# Catch2's runner (CATCH_CONFIG_MAIN), the largest translation unit of the tree, at -O0: it only
# calls the tests, and compiles in 0.4 of the time (both compilers).
set_source_files_properties(tests/main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON COMPILE_OPTIONS -O0)
target_include_directories(knudsen-tests PRIVATE tests)
target_compile_definitions(knudsen-tests PRIVATE KNUDSEN_BINARY="$<TARGET_FILE:knudsen>"
                                                 KNUDSEN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(knudsen-tests knudsen)
catch_discover_tests(knudsen-tests)

# The libFuzzer targets, one per tests/fuzz/NAME_fuzz.cpp: knudsen-fuzz-NAME (clang only; built in
# the sanitizer tree by `make fuzz`). The sources a target explores are compiled into it with the
# coverage instrumentation that guides the fuzzer, and their objects take precedence over the
# library's; the rest comes uninstrumented from the library. (Instrumenting the whole library
# instead slows the sanitized unit tests from 50 s to 2 min.)
option(KNUDSEN_FUZZ "Build the libFuzzer targets (clang, with KNUDSEN_SANITIZE)" OFF)
set(KNUDSEN_FUZZ_params src/common/params.cpp src/common/scene_keys.cpp src/common/json_file.cpp)
set(KNUDSEN_FUZZ_checkpoint src/common/checkpoint_file.cpp src/common/state_io.cpp src/runs/checkpoint.cpp
    src/runs/replica.cpp src/runs/interruption.cpp src/engine/chain.cpp src/engine/event_tree.cpp
    src/engine/collapse_watch.cpp src/observers/exact_profile.cpp)
if(KNUDSEN_FUZZ)
  file(GLOB KNUDSEN_FUZZ_SOURCES CONFIGURE_DEPENDS tests/fuzz/*_fuzz.cpp)
  foreach(src ${KNUDSEN_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    string(REGEX REPLACE "_fuzz$" "" name ${name})
    add_executable(knudsen-fuzz-${name} ${src} ${KNUDSEN_FUZZ_${name}})
    target_compile_options(knudsen-fuzz-${name} PRIVATE -fsanitize=fuzzer-no-link)
    target_link_options(knudsen-fuzz-${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(knudsen-fuzz-${name} PRIVATE knudsen_core)
    # Its own precompiled headers (the library's were made without the fuzzer's instrumentation).
    target_precompile_headers(knudsen-fuzz-${name} PRIVATE ${KNUDSEN_PCH})
  endforeach()
endif()

# Unity builds, in batches of 8 sources: the json and Catch2 templates are then instantiated once a
# batch rather than once a source, which takes a third off the tests' build and off the sanitized
# library's (make test builds both trees). The release library stays one object a source, the
# build its benchmarks and published results were made with; so do the sources a fuzz target
# compiles itself, whose objects must replace the library's one for one.
set_target_properties(knudsen-tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
set_source_files_properties(tests/main.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
if(KNUDSEN_SANITIZE)
  set_target_properties(knudsen_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  set_source_files_properties(${KNUDSEN_FUZZ_params} ${KNUDSEN_FUZZ_checkpoint}
                              PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
