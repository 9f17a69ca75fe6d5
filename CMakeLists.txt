cmake_minimum_required(VERSION 3.24)
project(ratchet VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the engine's speed is a feature (bench/README.md).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RATCHET_BUILD_TESTS "Build the GoogleTest suites" ON)
option(RATCHET_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(RATCHET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RATCHET_NATIVE "Tune for this CPU (-march=native); off keeps binaries portable" OFF)

# Eigen must allocate the same way in our objects and in Debian's libceres.a, which is linked
# statically: both instantiate the same Eigen templates (DenseStorage::resize, ...), the linker
# keeps one copy of each, and Ceres' inlined code frees what the kept copy allocated. libceres
# was built without sanitizers and without -march (16-byte alignment, where Eigen takes glibc's
# malloc as aligned: Eigen/src/Core/util/Memory.h). Under AddressSanitizer Eigen switches to its
# own offset ("handmade") aligned malloc, and Ceres' free() then meets an offset pointer (ASan:
# bad-free in CovarianceImpl::GetCovarianceBlockInTangentOrAmbientSpace). The definition below
# keeps Eigen on Debian's allocation: ASan's malloc is 16-byte aligned too (eigen_assert checks
# it in every Debug allocation). docs/reliability.md, "Sanitizers".
if(RATCHET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(RATCHET_NATIVE)
  add_compile_options(-march=native)
endif()

# Warnings are applied per target, PRIVATE, so that third-party headers are not held to them.
function(ratchet_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
endfunction()

set(RATCHET_VERSION ${PROJECT_VERSION})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(glog CONFIG REQUIRED)  # Ceres logs through it; the program quiets it (app/cli/main.cc)
find_package(yaml-cpp REQUIRED)
find_package(GSL REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(ZLIB REQUIRED)  # CRC-32 of run checkpoints
# `ratchet sweep` across machines (issue 6): on when OpenMPI is installed (libopenmpi-dev).
find_package(MPI COMPONENTS CXX QUIET)
option(RATCHET_MPI "Spread sweep members over MPI ranks (under mpirun)" ${MPI_CXX_FOUND})
if(RATCHET_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "RATCHET_MPI is ON but no MPI was found (Debian: libopenmpi-dev openmpi-bin)")
endif()

# Library boundaries (enforced by what each target links):
#   models       header-only equations, no dependencies
#   dem          the engine: no YAML, no Ceres
#   dem_biaxial      the virtual biaxial lab on the engine (dem/biaxial): no YAML, no Ceres
#   calibration  Ceres + Eigen + models; never dem
#   ratchet_io   file formats (YAML scenes and materials, CSV) for the command-line program
add_subdirectory(models)
add_subdirectory(dem)
add_subdirectory(dem/biaxial)
add_subdirectory(calibration)
add_subdirectory(app)

if(RATCHET_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(RATCHET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
