cmake_minimum_required(VERSION 3.22)
project(sdhcal VERSION 0.13.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SDHCAL_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(SDHCAL_WERROR "Treat warnings as errors" OFF)

add_compile_options(-Wall -Wextra)
# No fused multiply-adds: the reconstruction's kernels exist for several instruction sets
# (reco/kernels/kernels.h), and every version must round exactly as the plain one does.
add_compile_options(-ffp-contract=off)
if(SDHCAL_WERROR)
  add_compile_options(-Werror)
endif()
option(SDHCAL_FUZZ "Build the libFuzzer harnesses in tests/fuzz (needs clang)" OFF)
if(SDHCAL_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SDHCAL_SANITIZE)
  # The instrumentation makes GCC 12 report false maybe-uninitialized warnings inside
  # libstdc++ (std::regex, std::function); they are not ours and would break -Werror.
  # -O1 (after the build type's -O3, so it wins) halves the instrumented compile time, which
  # is most of CI's; the sanitizers find the same bugs at -O1.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(gflags REQUIRED)
find_package(glog REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)

# Headers are included as "reco/geometry.h", "sim/...", etc.
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

# One library per folder; a folder is added once it has a CMakeLists.txt.
foreach(lib core io reco sim fit calib analysis plot report app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    add_subdirectory(${lib})
  endif()
endforeach()
add_subdirectory(tools)

if(SDHCAL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

enable_testing()
add_subdirectory(tests)
# Benchmarks time the Release build; instrumented, they would only cost compile time.
if(NOT SDHCAL_SANITIZE)
  add_subdirectory(bench)
endif()
