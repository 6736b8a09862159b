# Tests mirror the source tree: tests/core/<unit>_test.cc tests core/<unit>.
# Every *_test.cc in a test folder becomes its own gtest binary registered with ctest.
include(GoogleTest)

# The labeled-part generator (tests/gen) is a library plus a command-line tool.
option(SHELLSEG_SKIP_GEN "Skip the labeled-part generator (developer builds)" OFF)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gen/CMakeLists.txt AND NOT SHELLSEG_SKIP_GEN)
  add_subdirectory(gen)
endif()

function(shellseg_add_tests dir)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  foreach(_src ${_tests})
    get_filename_component(_name ${_src} NAME_WE)
    set(_target ${dir}_${_name})
    add_executable(${_target} ${_src})
    target_link_libraries(${_target} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main
                          shellseg_warnings)
    target_compile_definitions(${_target} PRIVATE
      SHELLSEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      SHELLSEG_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(${_target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  endforeach()
endfunction()

shellseg_add_tests(core shellseg_core shellseg_embree)
if(TARGET shellseg_gen)
  # Tests that need generated labeled parts live in tests/recognition.
  shellseg_add_tests(gen shellseg_gen shellseg_core)
  add_subdirectory(eval)
  shellseg_add_tests(recognition shellseg_eval shellseg_gen shellseg_core)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/integration/CMakeLists.txt AND SHELLSEG_BUILD_SERVICE)
  add_subdirectory(integration)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
