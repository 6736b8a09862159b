#include "tests/eval/accuracy.h"

#include <algorithm>
#include <map>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"

namespace shellseg::eval {
namespace {

Tally* Column(PartScore& s, FaceType label) {
  switch (label) {
    case FaceType::kThroughHole: return &s.through;
    case FaceType::kOuterWall: return &s.outer_wall;
    case FaceType::kFlange: return &s.flange;
    case FaceType::kOuterBottom: return &s.outer_bottom;
    case FaceType::kOuterProtrusion: return &s.outer_protrusion;
    default: return &s.inner;
  }
}

std::string TallyCell(const Tally& t) { return absl::StrCat(t.total, "/", t.failed); }

}  // namespace

PartScore ScorePart(const gen::LabeledPart& part, const Recognition& result, double ms) {
  PartScore s;
  s.name = part.name;
  s.family = part.family;
  s.faces = static_cast<int>(part.faces.size());
  s.ms = ms;
  for (size_t f = 0; f < part.faces.size(); ++f) {
    const gen::FaceLabel& label = part.faces[f];
    const FaceType primary = label.accepted.empty() ? FaceType::kInnerProtrusion
                                                    : label.accepted.front();
    const FaceType got = f < result.faces.size() ? result.faces[f].type
                                                 : FaceType::kInnerProtrusion;
    const bool ok = std::find(label.accepted.begin(), label.accepted.end(), got) !=
                    label.accepted.end();
    Tally* col = Column(s, primary);
    ++col->total;
    ++s.confusion[static_cast<int>(primary)][static_cast<int>(ok ? primary : got)];
    if (!ok) {
      ++col->failed;
      ++s.failed;
      std::vector<std::string> names;
      for (FaceType t : label.accepted) names.emplace_back(FaceTypeName(t));
      s.mismatches.push_back(absl::StrCat("face ", f, ": got ", std::string(FaceTypeName(got)),
                                          ", expected {", absl::StrJoin(names, ","), "} (",
                                          label.origin, ")"));
    }
  }
  s.expected_transition = part.transition;
  s.got_transition = result.transition;
  s.transition_ok = part.transition == result.transition;
  s.bottom_type_ok = part.outer_bottom == result.outer_bottom;
  s.wall_type_ok = part.outer_wall == result.outer_wall;
  return s;
}

std::string OpeningDirectionCell(const Recognition& result) {
  const Vec3& d = result.opening_direction;
  // "+ 0.0" turns -0 into 0, so an axis reads "0.00 -1.00 0.00".
  return absl::StrFormat("%.2f %.2f %.2f", d.x + 0.0, d.y + 0.0, d.z + 0.0);
}

std::string OpeningConfidenceCell(const Recognition& result) {
  if (!result.opening_direction_auto) return "kept";
  return absl::StrFormat("%.2f", result.opening_direction_confidence);
}

std::string AccuracyMarkdown(const std::vector<PartScore>& scores) {
  std::string md;
  absl::StrAppend(&md,
                  "| Part | Total faces | Through faces | Inner (Total/Fail) | Outer wall | "
                  "Flange | Outer bottom | Outer protrusion | Success rate (%) | Transition | "
                  "Bottom/wall type | Time (ms) |\n");
  absl::StrAppend(&md, "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  struct FamilyTotals {
    int parts = 0, faces = 0, failed = 0, transition_ok = 0, types_ok = 0;
    double ms = 0;
  };
  std::map<std::string, FamilyTotals> families;
  FamilyTotals all;
  std::array<std::array<int, kFaceTypeCount>, kFaceTypeCount> confusion{};
  for (const PartScore& s : scores) {
    absl::StrAppend(
        &md, "| ", s.name, " | ", s.faces, " | ", TallyCell(s.through), " | ",
        TallyCell(s.inner), " | ", TallyCell(s.outer_wall), " | ", TallyCell(s.flange), " | ",
        TallyCell(s.outer_bottom), " | ", TallyCell(s.outer_protrusion), " | ",
        absl::StrFormat("%.1f", s.SuccessRate()), " | ",
        s.transition_ok ? "ok" : absl::StrCat("**", std::string(TransitionTypeName(s.got_transition)),
                                              "** (", std::string(TransitionTypeName(s.expected_transition)),
                                              ")"),
        " | ", (s.bottom_type_ok && s.wall_type_ok) ? "ok" : "**wrong**", " | ",
        absl::StrFormat("%.1f", s.ms), " |\n");
    for (FamilyTotals* t : {&families[s.family], &all}) {
      ++t->parts;
      t->faces += s.faces;
      t->failed += s.failed;
      t->transition_ok += s.transition_ok ? 1 : 0;
      t->types_ok += (s.bottom_type_ok && s.wall_type_ok) ? 1 : 0;
      t->ms += s.ms;
    }
    for (int i = 0; i < kFaceTypeCount; ++i) {
      for (int j = 0; j < kFaceTypeCount; ++j) confusion[i][j] += s.confusion[i][j];
    }
  }
  absl::StrAppend(&md, "\n### Per family\n\n| Family | Parts | Faces | Failed faces | Face "
                       "accuracy (%) | Transition type right | Bottom/wall type right | Mean "
                       "time (ms) |\n|---|---|---|---|---|---|---|---|\n");
  auto row = [&](const std::string& name, const FamilyTotals& t) {
    absl::StrAppend(&md, "| ", name, " | ", t.parts, " | ", t.faces, " | ", t.failed, " | ",
                    absl::StrFormat("%.2f", t.faces ? 100.0 * (t.faces - t.failed) / t.faces
                                                    : 100.0),
                    " | ", t.transition_ok, "/", t.parts, " | ", t.types_ok, "/", t.parts, " | ",
                    absl::StrFormat("%.1f", t.parts ? t.ms / t.parts : 0.0), " |\n");
  };
  for (const auto& [name, t] : families) row(name, t);
  row("**all**", all);
  absl::StrAppend(&md, "\n### Confusion matrix (rows: label, columns: recognized)\n\n| |");
  for (int j = 0; j < kFaceTypeCount; ++j) {
    absl::StrAppend(&md, " ", std::string(FaceTypeName(static_cast<FaceType>(j))), " |");
  }
  absl::StrAppend(&md, "\n|---|");
  for (int j = 0; j < kFaceTypeCount; ++j) absl::StrAppend(&md, "---|");
  absl::StrAppend(&md, "\n");
  for (int i = 0; i < kFaceTypeCount; ++i) {
    absl::StrAppend(&md, "| ", std::string(FaceTypeName(static_cast<FaceType>(i))), " |");
    for (int j = 0; j < kFaceTypeCount; ++j) absl::StrAppend(&md, " ", confusion[i][j], " |");
    absl::StrAppend(&md, "\n");
  }
  return md;
}

}  // namespace shellseg::eval
