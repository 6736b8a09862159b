#include "client/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "absl/strings/str_format.h"

namespace shellseg::cli {

ProgressBar::ProgressBar(bool wanted) : enabled_(wanted && isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() { Clear(); }

void ProgressBar::Update(int solid_index, absl::string_view stage, double fraction) {
  if (!enabled_) return;
  constexpr int kWidth = 30;
  const double f = std::clamp(fraction, 0.0, 1.0);
  const int filled = static_cast<int>(f * kWidth + 0.5);
  const std::string where = solid_index < 0 ? "file" : absl::StrFormat("solid %d", solid_index);
  // \r and "erase to end of line" redraw in place.
  absl::FPrintF(stderr, "\r\033[K[%s%s] %3d%%  %s  %s", std::string(filled, '#'),
                std::string(kWidth - filled, '.'), static_cast<int>(f * 100 + 0.5), where, stage);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::Clear() {
  if (!drawn_) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace shellseg::cli
