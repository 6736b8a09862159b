cmake_minimum_required(VERSION 3.22)
project(shellseg VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SHELLSEG_BUILD_TESTS "Build tests and benchmarks" ON)
option(SHELLSEG_BUILD_SERVICE "Build the gRPC server and client" ON)

# Third-party headers are SYSTEM includes so -Wall stays about our code.
find_package(OpenCASCADE REQUIRED CONFIG)
find_package(embree 3 REQUIRED)
find_package(absl REQUIRED CONFIG)
find_package(spdlog REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED CONFIG)
find_package(Threads REQUIRED)

# Warning flags for the project's own targets only.
add_library(shellseg_warnings INTERFACE)
target_compile_options(shellseg_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)

# OCCT as one imported interface target with SYSTEM headers.
add_library(shellseg_occt INTERFACE)
target_include_directories(shellseg_occt SYSTEM INTERFACE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(shellseg_occt INTERFACE
  TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKBO
  TKShHealing TKBool TKFillet TKOffset TKFeat TKMesh TKXSBase TKSTEPBase TKSTEPAttr
  TKSTEP209 TKSTEP)

add_library(shellseg_embree INTERFACE)
get_target_property(_embree_inc embree INTERFACE_INCLUDE_DIRECTORIES)
if(_embree_inc)
  target_include_directories(shellseg_embree SYSTEM INTERFACE ${_embree_inc})
endif()
if(EMBREE_INCLUDE_DIRS)
  target_include_directories(shellseg_embree SYSTEM INTERFACE ${EMBREE_INCLUDE_DIRS})
endif()
target_link_libraries(shellseg_embree INTERFACE embree)

add_subdirectory(core)

if(SHELLSEG_BUILD_SERVICE)
  find_package(Protobuf REQUIRED)
  find_package(gRPC CONFIG REQUIRED)
  foreach(_dir proto server client)
    if(EXISTS ${PROJECT_SOURCE_DIR}/${_dir}/CMakeLists.txt)
      add_subdirectory(${_dir})
    endif()
  endforeach()
endif()

if(SHELLSEG_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED CONFIG)
  find_package(benchmark REQUIRED CONFIG)
  add_subdirectory(tests)
endif()
