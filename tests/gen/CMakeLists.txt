# shellseg_gen: the labeled thin-shell part generator (library) and the shellseg-gen tool.
# Every tests/gen/*.cc except *_test.cc is part of the library. GEN-B's family files are
# optional: the family table lists their families only when the files exist, so either
# engineer can build without the other's work.
file(GLOB SHELLSEG_GEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER SHELLSEG_GEN_SOURCES EXCLUDE REGEX ".*_test\\.cc$")
# Lets one engineer build while the other's optional family file is mid-edit.
option(SHELLSEG_GEN_SKIP_OPTIONAL_FAMILIES "Build shellseg_gen without families_outer.cc / families_rim.cc" OFF)
set(_gen_outer ${CMAKE_CURRENT_SOURCE_DIR}/families_outer.cc)
set(_gen_rim ${CMAKE_CURRENT_SOURCE_DIR}/families_rim.cc)
if(SHELLSEG_GEN_SKIP_OPTIONAL_FAMILIES)
  # families_vents.cc, families_sleeves.cc, families_compartments.cc,
  # families_housing_details.cc, families_battery_bay.cc, families_handheld.cc and
  # families_clips.cc and families_grids.cc build on the block kit in families_outer.cc.
  list(REMOVE_ITEM SHELLSEG_GEN_SOURCES ${_gen_outer} ${_gen_rim}
       ${CMAKE_CURRENT_SOURCE_DIR}/families_vents.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/families_sleeves.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/families_compartments.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/families_housing_details.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/families_battery_bay.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/families_handheld.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/families_clips.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/families_grids.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/families_chamfered.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/families_sloped_floor.cc)
endif()
add_library(shellseg_gen STATIC ${SHELLSEG_GEN_SOURCES})
target_include_directories(shellseg_gen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shellseg_gen
  PUBLIC shellseg_core shellseg_occt absl::status absl::statusor absl::strings
  PRIVATE shellseg_warnings nlohmann_json::nlohmann_json)
if(${_gen_outer} IN_LIST SHELLSEG_GEN_SOURCES)
  target_compile_definitions(shellseg_gen PRIVATE SHELLSEG_GEN_HAS_OUTER=1)
endif()
if(${_gen_rim} IN_LIST SHELLSEG_GEN_SOURCES)
  target_compile_definitions(shellseg_gen PRIVATE SHELLSEG_GEN_HAS_RIM=1)
endif()

add_executable(shellseg-gen ${CMAKE_CURRENT_SOURCE_DIR}/tool/shellseg_gen_main.cc)
target_link_libraries(shellseg-gen PRIVATE shellseg_gen shellseg_warnings)
