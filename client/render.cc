#include "client/render.h"

#include <google/protobuf/util/json_util.h>

#include <nlohmann/json.hpp>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/strip.h"

namespace shellseg::cli {
namespace {

constexpr int kFaceTypeCount = v1::FaceType_MAX;  // FACE_TYPE_TRANSITION .. THROUGH_HOLE

std::string FaceTypeLabel(int value) {
  return std::string(EnumSuffix(v1::FaceType_Name(static_cast<v1::FaceType>(value)), "FACE_TYPE_"));
}

std::string SideLabel(v1::Side side) {
  return absl::AsciiStrToLower(EnumSuffix(v1::Side_Name(side), "SIDE_"));
}

std::string FormatBox(const v1::Box3& box) {
  return absl::StrFormat("[%.1f %.1f %.1f] - [%.1f %.1f %.1f]", box.min().x(), box.min().y(),
                         box.min().z(), box.max().x(), box.max().y(), box.max().z());
}

// Shows at most `limit` ids so a table stays readable for groups of hundreds.
std::string IdList(const google::protobuf::RepeatedField<int32_t>& ids, size_t limit = 12) {
  std::vector<int32_t> shown(ids.begin(), ids.begin() + std::min<size_t>(ids.size(), limit));
  std::string out = absl::StrJoin(shown, " ");
  if (static_cast<size_t>(ids.size()) > limit) absl::StrAppend(&out, " ... (", ids.size(), ")");
  return out;
}

nlohmann::ordered_json MessageToJson(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  std::string text;
  // Printing a well-formed message cannot fail; the status is checked anyway so a
  // library surprise shows as an error in the output rather than as silence.
  const auto status = google::protobuf::util::MessageToJsonString(message, &text, options);
  if (!status.ok()) return nlohmann::ordered_json{{"error", std::string(status.message())}};
  return nlohmann::ordered_json::parse(text);
}

void RenderSolid(const PartResult& part, const SolidResult& solid, std::string* out) {
  const v1::SolidSummary& s = solid.summary;
  absl::StrAppendFormat(out,
                        "%s  solid %d (of %d in the file)  \"%s\"  "
                        "%d faces, %d edges (unit %s)\n",
                        part.file, s.solid_index(), s.solid_count(), s.solid_name(), s.face_count(),
                        s.edge_count(), s.length_unit());

  // Which way the part was read (4.1 reads it with this direction turned to +Z):
  // first, since every face type below depends on it.
  // "+ 0.0" prints -0 as 0.
  const v1::Vec3& d = s.opening_direction();
  absl::StrAppendFormat(out, "  opening direction      %.3f %.3f %.3f  %s\n", d.x() + 0.0,
                        d.y() + 0.0, d.z() + 0.0,
                        s.opening_direction_auto()
                            ? absl::StrFormat("(automatic, confidence %.2f)",
                                              s.opening_direction_confidence())
                            : std::string("(not automatic)"));

  const std::vector<int> counts = CountsByType(s);
  int total = 0;
  absl::StrAppend(out, "  face type              faces\n");
  for (int i = 0; i < kFaceTypeCount; ++i) {
    absl::StrAppendFormat(out, "    %-20s %5d\n", FaceTypeLabel(i + 1), counts[i]);
    total += counts[i];
  }
  absl::StrAppendFormat(out, "    %-20s %5d\n", "total", total);
  if (total != s.face_count()) {
    absl::StrAppendFormat(out, "    (warning: the counts add up to %d, not %d)\n", total,
                          s.face_count());
  }

  absl::StrAppendFormat(
      out, "  transition type        %s\n",
      EnumSuffix(v1::TransitionType_Name(s.transition_type()), "TRANSITION_TYPE_"));
  absl::StrAppendFormat(
      out, "  outer bottom type      %s\n",
      EnumSuffix(v1::ConcavityType_Name(s.outer_bottom_type()), "CONCAVITY_TYPE_"));
  absl::StrAppendFormat(out, "  outer wall type        %s\n",
                        EnumSuffix(v1::ConcavityType_Name(s.outer_wall_type()), "CONCAVITY_TYPE_"));
  absl::StrAppendFormat(out, "  parting line           %d edges%s\n", s.parting_line_edges_size(),
                        s.parting_line_edges_size() == 0 ? ""
                        : s.parting_line_closed()        ? ", closed"
                                                         : ", open");

  int inner_groups = 0;
  for (const v1::ProtrusionGroup& g : s.protrusion_groups()) {
    inner_groups += g.side() == v1::SIDE_INNER ? 1 : 0;
  }
  absl::StrAppendFormat(out, "  protrusion groups      %d (inner %d, outer %d)\n",
                        s.protrusion_groups_size(), inner_groups,
                        s.protrusion_groups_size() - inner_groups);
  for (const v1::ProtrusionGroup& g : s.protrusion_groups()) {
    absl::StrAppendFormat(out, "    #%-3d %-5s %4d faces  box %s  faces: %s\n", g.id(),
                          SideLabel(g.side()), g.faces_size(), FormatBox(g.bounding_box()),
                          IdList(g.faces()));
  }

  int through = 0;
  for (const v1::Hole& h : s.holes()) through += h.through() ? 1 : 0;
  absl::StrAppendFormat(out, "  holes                  %d (through %d, blind %d)\n", s.holes_size(),
                        through, s.holes_size() - through);
  for (const v1::Hole& h : s.holes()) {
    absl::StrAppendFormat(out, "    #%-3d %-7s perimeter %.2f mm%s  faces: %s\n", h.id(),
                          h.through() ? "through" : "blind", h.perimeter_mm(),
                          h.across_faces() ? " (across faces)" : "", IdList(h.faces()));
  }
  int vertex_blends = 0;
  for (const v1::Fillet& f : s.fillets()) {
    vertex_blends += f.kind() == v1::FILLET_KIND_VERTEX_BLEND ? 1 : 0;
  }
  absl::StrAppendFormat(out, "  fillets                %d (edge blends %d, vertex blends %d)\n",
                        s.fillets_size(), s.fillets_size() - vertex_blends, vertex_blends);
  for (const std::string& warning : s.warnings()) {
    absl::StrAppend(out, "  warning: ", warning, "\n");
  }
  double total_ms = 0;
  std::vector<std::string> stages;
  for (const v1::StageTiming& t : s.timings()) {
    stages.push_back(absl::StrFormat("%s %.1f", t.stage(), t.ms()));
    total_ms += t.ms();
  }
  // The file's read times are shared by its solids; the total includes them.
  absl::StrAppendFormat(out, "  timings (ms)           %s; total %.1f\n",
                        absl::StrJoin(stages, ", "), total_ms);
}

}  // namespace

absl::string_view EnumSuffix(absl::string_view value_name, absl::string_view prefix) {
  absl::ConsumePrefix(&value_name, prefix);
  return value_name;
}

std::vector<int> CountsByType(const v1::SolidSummary& summary) {
  std::vector<int> counts(kFaceTypeCount, 0);
  for (const v1::FaceTypeCount& c : summary.face_type_counts()) {
    const int slot = static_cast<int>(c.type()) - 1;
    if (slot >= 0 && slot < kFaceTypeCount) counts[slot] += c.count();
  }
  return counts;
}

std::string RenderTable(const PartResult& result) {
  std::string out;
  for (size_t i = 0; i < result.solids.size(); ++i) {
    if (i > 0) out += "\n";
    RenderSolid(result, result.solids[i], &out);
  }
  return out;
}

std::string RenderJson(const PartResult& result) {
  // ordered_json keeps the .proto's field order rather than sorting keys.
  nlohmann::ordered_json solids = nlohmann::ordered_json::array();
  for (const SolidResult& solid : result.solids) {
    nlohmann::ordered_json faces = nlohmann::ordered_json::array();
    for (const v1::FaceResult& face : solid.faces) faces.push_back(MessageToJson(face));
    solids.push_back({{"summary", MessageToJson(solid.summary)}, {"faces", std::move(faces)}});
  }
  const nlohmann::ordered_json document = {{"file", result.file}, {"solids", std::move(solids)}};
  // Solid names and paths come from outside and need not be UTF-8; replace bad
  // bytes rather than fail.
  return document.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace shellseg::cli
