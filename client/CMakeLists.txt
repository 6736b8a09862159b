# shellseg: the command-line client (embedded recognizer or gRPC client).
# The library holds everything but main() so integration tests can link it.
add_library(shellseg_client STATIC
  batch.cc embedded_runner.cc exit_codes.cc file_io.cc flags.cc options.cc progress_bar.cc
  remote_runner.cc render.cc)
target_include_directories(shellseg_client PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shellseg_client
  PUBLIC shellseg_proto shellseg_core gRPC::grpc++ protobuf::libprotobuf
         absl::flags absl::flags_reflection absl::status absl::statusor absl::strings
         absl::str_format absl::time
  PRIVATE shellseg_warnings shellseg_occt nlohmann_json::nlohmann_json Threads::Threads)

add_executable(shellseg shellseg.cc)
target_link_libraries(shellseg PRIVATE shellseg_client shellseg_warnings)
