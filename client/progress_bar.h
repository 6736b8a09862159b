// A one-line progress bar on stderr, drawn only when stderr is a terminal so that
// logs and pipes never fill with carriage returns.
#ifndef SHELLSEG_CLIENT_PROGRESS_BAR_H_
#define SHELLSEG_CLIENT_PROGRESS_BAR_H_

#include <string>

#include "absl/strings/string_view.h"

namespace shellseg::cli {

class ProgressBar {
 public:
  // Draws only if `wanted` and stderr is a terminal.
  explicit ProgressBar(bool wanted);
  ~ProgressBar();  // clears the line
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  bool enabled() const { return enabled_; }
  // `solid_index` -1: reading the file. Solids are shown by index, as --solids
  // names them.
  void Update(int solid_index, absl::string_view stage, double fraction);
  // Clears the line so that what follows starts at column 0.
  void Clear();

 private:
  bool enabled_ = false;
  bool drawn_ = false;
};

}  // namespace shellseg::cli

#endif  // SHELLSEG_CLIENT_PROGRESS_BAR_H_
