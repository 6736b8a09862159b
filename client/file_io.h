// Reading input files and writing output files with errors that name the file.
#ifndef SHELLSEG_CLIENT_FILE_IO_H_
#define SHELLSEG_CLIENT_FILE_IO_H_

#include <cstdint>
#include <cstdio>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace shellseg::cli {

// An input file opened for reading in pieces (so that remote runs never hold a
// whole part in memory). Errors: NotFound (no such file), PermissionDenied (cannot
// be opened or read, or is a directory).
class InputFile {
 public:
  static absl::StatusOr<InputFile> Open(const std::string& path);
  InputFile(InputFile&& other) noexcept;
  InputFile& operator=(InputFile&& other) noexcept;
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile();

  uint64_t size() const { return size_; }
  // Reads up to `max_bytes` into `out` (replacing its content); an empty `out`
  // means end of file.
  absl::Status ReadChunk(size_t max_bytes, std::string* out);

 private:
  InputFile(std::string path, std::FILE* file, uint64_t size)
      : path_(std::move(path)), file_(file), size_(size) {}
  std::string path_;
  std::FILE* file_ = nullptr;
  uint64_t size_ = 0;
};

// The whole file (embedded mode: LoadStep reads from memory).
absl::StatusOr<std::string> ReadWholeFile(const std::string& path);

// Writes `content` to `path` through a temporary file in the same directory and a
// rename, so a reader never sees half a result.
absl::Status WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace shellseg::cli

#endif  // SHELLSEG_CLIENT_FILE_IO_H_
