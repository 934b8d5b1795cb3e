cmake_minimum_required(VERSION 3.25)
project(crater VERSION 0.1.0 LANGUAGES C CXX)

# Release unless the user picks another build type: explicit dynamics is unusable at -O0.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CRATER_WERROR "Treat warnings in crater's own code as errors (CI sets this)" OFF)
# Off by default so that a build runs on any x86-64 machine: results then do not depend on
# the CPU a run (or its restart) lands on. On for speed on a known machine (AVX2/FMA).
option(CRATER_NATIVE "Compile for this machine's CPU (-march=native)" OFF)

# Every dependency is a Debian package; nothing is vendored or downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 1.10 REQUIRED COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(GTest REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)

# -Wno-restrict: GCC 12 reports false overlaps inside std::string at -O3 (GCC PR 105329).
set(CRATER_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wno-restrict)
if(CRATER_WERROR)
  list(APPEND CRATER_WARNINGS -Werror)
endif()
if(CRATER_NATIVE)
  add_compile_options(-march=native)
endif()
# crater never reads errno after a math call; without this GCC keeps a branch to libm beside
# every sqrt for errno's sake, and a loop holding one does not vectorise (fem/hex8_lanes.hpp).
# Results are the same bits: IEEE square roots are exact roundings either way.
add_compile_options(-fno-math-errno)

# Keywords, materials and elements register themselves from their own files (static
# registrars), so the core is an OBJECT library: every object reaches every executable and
# no registrar is dropped by the linker.
file(GLOB_RECURSE CRATER_CORE_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/fem/*.cpp ${PROJECT_SOURCE_DIR}/sph/*.cpp
  ${PROJECT_SOURCE_DIR}/contact/*.cpp ${PROJECT_SOURCE_DIR}/meshes/*.cpp)
list(FILTER CRATER_CORE_SOURCES EXCLUDE REGEX "/src/app/main\\.cpp$")
add_library(crater_core OBJECT ${CRATER_CORE_SOURCES})
target_include_directories(crater_core PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_include_directories(crater_core SYSTEM PUBLIC ${GMSH_INCLUDE_DIR} ${METIS_INCLUDE_DIR} ${HDF5_INCLUDE_DIRS})
target_compile_options(crater_core PRIVATE ${CRATER_WARNINGS})
target_compile_definitions(crater_core PUBLIC CRATER_VERSION="${PROJECT_VERSION}")
target_link_libraries(crater_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX VTK::CommonCore
  ${HDF5_C_LIBRARIES} ${GMSH_LIBRARY} ${METIS_LIBRARY})

add_executable(crater src/app/main.cpp)
target_compile_options(crater PRIVATE ${CRATER_WARNINGS})
target_link_libraries(crater PRIVATE crater_core)

enable_testing()
add_subdirectory(tests)
