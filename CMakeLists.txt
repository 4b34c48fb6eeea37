# stormer: a deterministic RoboCup 2D soccer simulator and the Brainstormers' RL skills on top.
cmake_minimum_required(VERSION 3.25)
project(stormer VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STORMER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STORMER_BUILD_TESTS "Build the GoogleTest suite and the Catch2 micro-benchmarks" ON)
option(STORMER_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; see scripts/fuzz.sh)" OFF)

# Determinism: no floating-point contraction (FMA) and never fast-math, so that the same seed
# gives bit-identical results whatever the compiler chooses to fuse. -fno-math-errno only lets
# sqrt and rint inline (no errno writes); it changes no value.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math -fno-math-errno)
if(STORMER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(STORMER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "STORMER_FUZZ=ON needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation and ASan + UBSan for everything; the fuzz executables add libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(STORMER_ROOT ${PROJECT_SOURCE_DIR})

add_subdirectory(libio)
add_subdirectory(libreport)
add_subdirectory(libsim)
add_subdirectory(libview)
add_subdirectory(rcss)
if(EXISTS ${PROJECT_SOURCE_DIR}/librl/CMakeLists.txt)
  add_subdirectory(librl)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/skills/CMakeLists.txt)
  add_subdirectory(skills)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/tactics/CMakeLists.txt)
  add_subdirectory(tactics)
endif()
if(TARGET stormer_skills AND TARGET stormer_tactics)
  add_subdirectory(rcss/transfer)
endif()
add_subdirectory(apps)
if(STORMER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(STORMER_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(Catch2 2 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
