# shellseg_proto: the generated C++ messages and gRPC stubs of
# proto/shellseg/v1/shellseg.proto, plus convert.{h,cc} (core types <-> proto,
# absl::Status -> grpc::Status). Include as "shellseg/v1/shellseg.pb.h",
# "shellseg/v1/shellseg.grpc.pb.h" and "proto/convert.h".
set(SHELLSEG_PROTO_FILE ${CMAKE_CURRENT_SOURCE_DIR}/shellseg/v1/shellseg.proto)

add_library(shellseg_proto STATIC ${SHELLSEG_PROTO_FILE} convert.cc)
protobuf_generate(TARGET shellseg_proto LANGUAGE cpp
                  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
protobuf_generate(TARGET shellseg_proto LANGUAGE grpc
                  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
                  PLUGIN "protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>"
                  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(shellseg_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(shellseg_proto
  PUBLIC gRPC::grpc++ protobuf::libprotobuf shellseg_core absl::status absl::statusor)
# Our warning flags for convert.cc only; generated code is not ours to fix.
set_source_files_properties(convert.cc PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra;-Wpedantic")

# Python messages and stubs (protoc + grpc_python_plugin) for clients that run on
# Debian's python3-grpcio: ${CMAKE_CURRENT_BINARY_DIR}/python/shellseg/v1/shellseg_pb2{,_grpc}.py.
find_program(SHELLSEG_GRPC_PYTHON_PLUGIN grpc_python_plugin)
if(SHELLSEG_GRPC_PYTHON_PLUGIN)
  set(SHELLSEG_PROTO_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR}/python CACHE INTERNAL "")
  set(_py_out ${SHELLSEG_PROTO_PYTHON_DIR}/shellseg/v1/shellseg_pb2.py
              ${SHELLSEG_PROTO_PYTHON_DIR}/shellseg/v1/shellseg_pb2_grpc.py)
  add_custom_command(
    OUTPUT ${_py_out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SHELLSEG_PROTO_PYTHON_DIR}
    COMMAND protobuf::protoc -I ${CMAKE_CURRENT_SOURCE_DIR}
            --python_out=${SHELLSEG_PROTO_PYTHON_DIR}
            --grpc_python_out=${SHELLSEG_PROTO_PYTHON_DIR}
            --plugin=protoc-gen-grpc_python=${SHELLSEG_GRPC_PYTHON_PLUGIN}
            ${SHELLSEG_PROTO_FILE}
    DEPENDS ${SHELLSEG_PROTO_FILE}
    COMMENT "Generating Python stubs for shellseg.proto"
    VERBATIM)
  add_custom_target(shellseg_proto_python DEPENDS ${_py_out})
endif()
