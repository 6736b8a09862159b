#include "server/frame_io.h"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "absl/strings/str_cat.h"

namespace shellseg {
namespace {

void PutLength(uint32_t length, char* out) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<char>((length >> (8 * i)) & 0xff);
}

uint32_t GetLength(const char* in) {
  uint32_t length = 0;
  for (int i = 0; i < 4; ++i) length |= static_cast<uint32_t>(static_cast<unsigned char>(in[i])) << (8 * i);
  return length;
}

}  // namespace

absl::Status WriteAll(int fd, std::string_view data) {
  while (!data.empty()) {
    // MSG_NOSIGNAL: a dead peer is an error to report, not a SIGPIPE.
    const ssize_t n = send(fd, data.data(), data.size(), MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      return absl::UnavailableError(absl::StrCat("write to peer failed: ", std::strerror(errno)));
    }
    data.remove_prefix(static_cast<size_t>(n));
  }
  return absl::OkStatus();
}

absl::Status ReadExact(int fd, char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = read(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return absl::UnavailableError(absl::StrCat("read from peer failed: ", std::strerror(errno)));
    }
    if (n == 0) return absl::UnavailableError("peer closed the stream mid-frame");
    data += n;
    size -= static_cast<size_t>(n);
  }
  return absl::OkStatus();
}

std::string EncodeFrame(const google::protobuf::MessageLite& message) {
  const size_t size = message.ByteSizeLong();
  std::string frame(4 + size, '\0');
  PutLength(static_cast<uint32_t>(size), frame.data());
  message.SerializeWithCachedSizesToArray(reinterpret_cast<uint8_t*>(frame.data() + 4));
  return frame;
}

absl::Status WriteFrame(int fd, const google::protobuf::MessageLite& message) {
  if (message.ByteSizeLong() > kMaxFrameBytes) {
    return absl::InternalError(
        absl::StrCat("frame of ", message.ByteSizeLong(), " bytes exceeds the frame limit"));
  }
  return WriteAll(fd, EncodeFrame(message));
}

absl::StatusOr<bool> ReadFrame(int fd, google::protobuf::MessageLite* message) {
  char prefix[4];
  size_t got = 0;
  while (got < sizeof(prefix)) {
    const ssize_t n = read(fd, prefix + got, sizeof(prefix) - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      return absl::UnavailableError(absl::StrCat("read from peer failed: ", std::strerror(errno)));
    }
    if (n == 0) {
      if (got == 0) return false;
      return absl::UnavailableError("peer closed the stream mid-frame");
    }
    got += static_cast<size_t>(n);
  }
  const uint32_t length = GetLength(prefix);
  if (length > kMaxFrameBytes) {
    return absl::InternalError(absl::StrCat("frame length ", length, " exceeds the frame limit"));
  }
  std::string payload(length, '\0');
  if (absl::Status s = ReadExact(fd, payload.data(), length); !s.ok()) return s;
  if (!message->ParseFromString(payload)) return absl::InternalError("malformed frame");
  return true;
}

absl::StatusOr<bool> FrameDecoder::Next(std::string* payload) {
  const size_t available = buffer_.size() - consumed_;
  if (available < 4) return false;
  const uint32_t length = GetLength(buffer_.data() + consumed_);
  if (length > kMaxFrameBytes) {
    return absl::InternalError(absl::StrCat("frame length ", length, " exceeds the frame limit"));
  }
  if (available < 4 + static_cast<size_t>(length)) return false;
  payload->assign(buffer_, consumed_ + 4, length);
  consumed_ += 4 + length;
  // Compact once the consumed prefix dominates, so the buffer stays small.
  if (consumed_ > (1u << 20) && consumed_ * 2 > buffer_.size()) {
    buffer_.erase(0, consumed_);
    consumed_ = 0;
  }
  return true;
}

}  // namespace shellseg
