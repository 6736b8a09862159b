// Length-prefixed frames over a socket between the server and its workers: a
// 4-byte little-endian length, then that many bytes (a serialized message).
#ifndef SHELLSEG_SERVER_FRAME_IO_H_
#define SHELLSEG_SERVER_FRAME_IO_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <google/protobuf/message_lite.h>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace shellseg {

// Largest frame either side accepts; a bigger length prefix means a corrupt
// stream. Face results are batched (proto/convert.h) far below this.
inline constexpr uint32_t kMaxFrameBytes = 256u << 20;

// Blocking I/O, for the worker (one job at a time, nothing else to wait for).
absl::Status WriteAll(int fd, std::string_view data);
absl::Status ReadExact(int fd, char* data, size_t size);
absl::Status WriteFrame(int fd, const google::protobuf::MessageLite& message);
// Returns false on a clean end of stream before the frame's first byte.
absl::StatusOr<bool> ReadFrame(int fd, google::protobuf::MessageLite* message);

// Prepends the length prefix to a serialized message.
std::string EncodeFrame(const google::protobuf::MessageLite& message);

// Incremental decoding of frames read from a non-blocking socket.
class FrameDecoder {
 public:
  void Append(const char* data, size_t size) { buffer_.append(data, size); }
  // Moves the next complete frame's payload into `payload`. Returns false if no
  // complete frame is buffered yet; an oversized length is an error.
  absl::StatusOr<bool> Next(std::string* payload);
  bool empty() const { return buffer_.size() == consumed_; }

 private:
  std::string buffer_;
  size_t consumed_ = 0;
};

}  // namespace shellseg

#endif  // SHELLSEG_SERVER_FRAME_IO_H_
