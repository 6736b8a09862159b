// Scoring recognizer output against generated labels, in the form of the paper's
// Table 1 (total faces, through-hole faces, inner total/failed, outer wall / flange /
// bottom / protrusion total/failed, success rate) plus type-level checks.
#ifndef SHELLSEG_TESTS_EVAL_ACCURACY_H_
#define SHELLSEG_TESTS_EVAL_ACCURACY_H_

#include <array>
#include <string>
#include <vector>

#include "core/face_type.h"
#include "core/recognition.h"
#include "tests/gen/generator.h"

namespace shellseg::eval {

struct Tally {
  int total = 0;
  int failed = 0;
};

struct PartScore {
  std::string name, family;
  int faces = 0;
  Tally through, inner, outer_wall, flange, outer_bottom, outer_protrusion;
  int failed = 0;
  bool transition_ok = false, bottom_type_ok = false, wall_type_ok = false;
  TransitionType expected_transition{}, got_transition{};
  double ms = 0;
  // confusion[label][predicted], label = the first accepted type.
  std::array<std::array<int, kFaceTypeCount>, kFaceTypeCount> confusion{};
  std::vector<std::string> mismatches;  // "face 12: INNER_WALL expected {..}, origin"
  double SuccessRate() const { return faces ? 100.0 * (faces - failed) / faces : 100.0; }
};

PartScore ScorePart(const gen::LabeledPart& part, const Recognition& result, double ms);

// Markdown report: per-part table, per-family and overall accuracy, confusion matrix.
std::string AccuracyMarkdown(const std::vector<PartScore>& scores);

// Cells of the real-corpus table for the mold opening direction a part was read
// along (Recognition::opening_direction, the part's own coordinates): "0.00 -1.00 0.00"
// (-0 printed as 0), and the confidence of an automatic choice ("0.87"), or "kept"
// when the direction was not chosen automatically (the caller's, or the default kept
// for a part that showed no clear cavity).
std::string OpeningDirectionCell(const Recognition& result);
std::string OpeningConfidenceCell(const Recognition& result);

}  // namespace shellseg::eval

#endif  // SHELLSEG_TESTS_EVAL_ACCURACY_H_
