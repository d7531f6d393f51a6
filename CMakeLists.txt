cmake_minimum_required(VERSION 3.22)
project(meander VERSION 0.1.0 LANGUAGES CXX)

# Options are prefixed with the project name (STYLE.md, CMake).
option(MEANDER_BUILD_TESTS "Build the GoogleTest suites" ON)
option(MEANDER_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MEANDER_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(MEANDER_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(MEANDER_NATIVE "Tune for the build machine (-march=native)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Debian ships OpenCV's CMake config only with the heavy libopencv-dev meta package; the three
# modules we use (core, imgproc, imgcodecs) are found directly instead.
find_path(MEANDER_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(cv_module core imgproc imgcodecs)
  find_library(MEANDER_OPENCV_${cv_module} opencv_${cv_module} REQUIRED)
endforeach()
find_package(octomap REQUIRED)
find_package(ompl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# OMPL's Debian config exports variables, not targets: wrap them in an interface target of ours.
add_library(meander_ompl INTERFACE)
target_include_directories(meander_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(meander_ompl INTERFACE ${OMPL_LIBRARIES})
add_library(meander::ompl ALIAS meander_ompl)

add_library(meander_octomap INTERFACE)
target_include_directories(meander_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(meander_octomap INTERFACE ${OCTOMAP_LIBRARIES})
add_library(meander::octomap ALIAS meander_octomap)

add_library(meander_opencv INTERFACE)
target_include_directories(meander_opencv SYSTEM INTERFACE ${MEANDER_OPENCV_INCLUDE_DIR})
target_link_libraries(meander_opencv INTERFACE
  ${MEANDER_OPENCV_imgcodecs} ${MEANDER_OPENCV_imgproc} ${MEANDER_OPENCV_core})
add_library(meander::opencv ALIAS meander_opencv)

# Warnings and sanitizers, set per target through one function.
function(meander_set_compile_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12 reports std::string concatenation at -O3 as overlapping memcpy (GCC bug 105329,
    # a false positive inside libstdc++), which -Werror would turn into a build failure.
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(MEANDER_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(MEANDER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MEANDER_NATIVE)
  add_compile_options(-march=native)
endif()

# meander_add_module(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Defines the library meander_<NAME> with the alias meander::<NAME>.
function(meander_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(STATUS "meander: module ${name} has no sources yet, skipped")
    return()
  endif()
  add_library(meander_${name} STATIC ${ARG_SOURCES})
  add_library(meander::${name} ALIAS meander_${name})
  target_include_directories(meander_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(meander_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  meander_set_compile_options(meander_${name})
endfunction()

# Modules in dependency order (DESIGN.md §2). A module folder without a CMakeLists is skipped.
set(MEANDER_MODULES core io world sim homing localization topomap occupancy control meander planner eval app)
foreach(module IN LISTS MEANDER_MODULES)
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()

if(MEANDER_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  # meander_add_test(NAME SOURCES ... LIBS ...): one GoogleTest binary, every test its own ctest entry.
  function(meander_add_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    if(NOT ARG_SOURCES)
      return()
    endif()
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      MEANDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      MEANDER_BINARY_DIR="${PROJECT_BINARY_DIR}")
    meander_set_compile_options(${name})
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  endfunction()
  foreach(module IN LISTS MEANDER_MODULES)
    if(EXISTS ${PROJECT_SOURCE_DIR}/tests/${module}/CMakeLists.txt)
      add_subdirectory(tests/${module})
    endif()
  endforeach()
endif()

if(MEANDER_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # meander_add_benchmark(NAME SOURCES ... LIBS ...): one Google Benchmark program in bench/.
  function(meander_add_benchmark name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark benchmark::benchmark_main)
    target_compile_definitions(${name} PRIVATE MEANDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    meander_set_compile_options(${name})
  endfunction()
  foreach(module IN LISTS MEANDER_MODULES)
    if(EXISTS ${PROJECT_SOURCE_DIR}/bench/${module}/CMakeLists.txt)
      add_subdirectory(bench/${module})
    endif()
  endforeach()
endif()
