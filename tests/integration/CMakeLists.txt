# Integration tests of the CLI against a real shellseg-server on a loopback port,
# and of an independent Python client (Debian's python3-grpcio, stubs generated
# here from the .proto) against the same server. Each test is a Python unittest
# module run by ctest; each starts and stops its own server.

# Unit tests of the CLI's parser, exit codes and batch rules (C++, gtest).
file(GLOB _cli_unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli_*_test.cc)
foreach(_src ${_cli_unit_tests})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(integration_${_name} ${_src})
  target_link_libraries(integration_${_name} PRIVATE shellseg_client GTest::gtest GTest::gmock
                        GTest::gtest_main shellseg_warnings)
  gtest_discover_tests(integration_${_name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endforeach()

# Unit tests of proto/convert.{h,cc} (options <-> Params, Recognition -> summary).
file(GLOB _proto_unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proto_*_test.cc)
foreach(_src ${_proto_unit_tests})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(integration_${_name} ${_src})
  target_link_libraries(integration_${_name} PRIVATE shellseg_proto GTest::gtest GTest::gmock
                        GTest::gtest_main shellseg_warnings)
  # Prefixed so that `ctest -R proto` finds them.
  gtest_discover_tests(integration_${_name} TEST_PREFIX "proto." DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 120)
endforeach()

# The Python that has Debian's grpcio: /usr/bin/python3 even when a different
# python3 comes first on PATH (pyenv, venv).
find_program(SHELLSEG_TEST_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SHELLSEG_TEST_PYTHON)
  find_program(SHELLSEG_TEST_PYTHON NAMES python3 REQUIRED)
endif()
execute_process(COMMAND ${SHELLSEG_TEST_PYTHON} -c "import grpc, google.protobuf"
                RESULT_VARIABLE _grpc_missing OUTPUT_QUIET ERROR_QUIET)
if(_grpc_missing)
  message(FATAL_ERROR "${SHELLSEG_TEST_PYTHON} cannot import grpc and google.protobuf: "
                      "install python3-grpcio and python3-protobuf (scripts/install-deps.sh)")
endif()
find_program(SHELLSEG_GRPC_PYTHON_PLUGIN_TESTS grpc_python_plugin REQUIRED)

# grpc.health.v1 client stubs (Debian has no grpcio-health-checking package).
set(_py_src ${CMAKE_CURRENT_SOURCE_DIR}/python)
set(_py_gen ${CMAKE_CURRENT_BINARY_DIR}/python)
set(_health_out ${_py_gen}/grpc_health_v1/health_pb2.py ${_py_gen}/grpc_health_v1/health_pb2_grpc.py)
add_custom_command(
  OUTPUT ${_health_out}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_py_gen}
  COMMAND protobuf::protoc -I ${_py_src} --python_out=${_py_gen} --grpc_python_out=${_py_gen}
          --plugin=protoc-gen-grpc_python=${SHELLSEG_GRPC_PYTHON_PLUGIN_TESTS}
          ${_py_src}/grpc_health_v1/health.proto
  DEPENDS ${_py_src}/grpc_health_v1/health.proto
  COMMENT "Generating Python stubs for grpc.health.v1"
  VERBATIM)
# Built with `all` so that ctest finds every module it imports.
add_custom_target(shellseg_integration_python ALL DEPENDS ${_health_out})
add_dependencies(shellseg_integration_python shellseg_proto_python)

set(_pythonpath "${SHELLSEG_PROTO_PYTHON_DIR}:${_py_gen}:${_py_src}")
file(GLOB _cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli_*_test.py)
foreach(_test ${_cli_tests})
  get_filename_component(_name ${_test} NAME_WE)
  add_test(NAME integration_${_name}
           COMMAND ${SHELLSEG_TEST_PYTHON} -m unittest -v ${_name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(integration_${_name} PROPERTIES
    TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${_pythonpath};PYTHONDONTWRITEBYTECODE=1;GRPC_ENABLE_FORK_SUPPORT=false;SHELLSEG_CLI=$<TARGET_FILE:shellseg>;SHELLSEG_SERVER=$<TARGET_FILE:shellseg-server>;SHELLSEG_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    LABELS integration)
endforeach()

# Server tests with the generated C++ client (tests/integration/server/, owned by the server).
add_subdirectory(server)
