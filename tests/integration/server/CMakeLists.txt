# Server integration tests: each starts the real shellseg-server on a loopback
# port chosen by the kernel and drives it with the C++ client generated from
# proto/shellseg/v1/shellseg.proto (plus grpc.health.v1 and reflection clients).
add_library(shellseg_server_test_protos STATIC
  protos/grpc/health/v1/health.proto
  protos/grpc/reflection/v1alpha/reflection.proto)
# protoc names the files relative to this directory (protos/grpc/...), so the
# generated code lands in ${CMAKE_CURRENT_BINARY_DIR}/protos/grpc/...
set(_protos_out ${CMAKE_CURRENT_BINARY_DIR})
protobuf_generate(TARGET shellseg_server_test_protos LANGUAGE cpp
                  PROTOC_OUT_DIR ${_protos_out})
protobuf_generate(TARGET shellseg_server_test_protos LANGUAGE grpc
                  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
                  PLUGIN "protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>"
                  PROTOC_OUT_DIR ${_protos_out})
target_include_directories(shellseg_server_test_protos PUBLIC ${_protos_out} ${_protos_out}/protos)
target_link_libraries(shellseg_server_test_protos PUBLIC gRPC::grpc++ protobuf::libprotobuf)

add_library(shellseg_server_test_util STATIC server_test_util.cc)
target_include_directories(shellseg_server_test_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shellseg_server_test_util
  PUBLIC shellseg_server_test_protos shellseg_proto shellseg_core nlohmann_json::nlohmann_json
         absl::time absl::strings GTest::gtest
  PRIVATE shellseg_warnings)
target_compile_definitions(shellseg_server_test_util PUBLIC
  SHELLSEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHELLSEG_SERVER_BINARY="$<TARGET_FILE:shellseg-server>")

file(GLOB _server_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/server_*_test.cc)
foreach(_src ${_server_tests})
  get_filename_component(_name ${_src} NAME_WE)
  set(_target integration_${_name})
  add_executable(${_target} ${_src})
  target_link_libraries(${_target} PRIVATE shellseg_server_test_util GTest::gtest
                        GTest::gtest_main shellseg_warnings)
  add_dependencies(${_target} shellseg-server)
  gtest_discover_tests(${_target} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300 LABELS integration)
endforeach()
