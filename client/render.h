// Printing a PartResult: a table for people, JSON for programs. Both read only the
// proto messages, so embedded and remote runs print the same.
#ifndef SHELLSEG_CLIENT_RENDER_H_
#define SHELLSEG_CLIENT_RENDER_H_

#include <string>
#include <vector>

#include "absl/strings/string_view.h"
#include "client/runner.h"

namespace shellseg::cli {

// Per solid: the mold opening direction used (whether chosen automatically, and its
// confidence), counts per face type (all ten, with the total), transition type,
// outer bottom and wall types, parting line, protrusion groups, holes, fillets,
// warnings and stage timings.
std::string RenderTable(const PartResult& result);

// {"file": ..., "solids": [{"summary": SolidSummary, "faces": [FaceResult...]}]}
// where SolidSummary and FaceResult are proto3 JSON with the .proto's field names
// (google::protobuf::util::MessageToJsonString, preserve_proto_field_names,
// fields with default values printed so every face has the same keys).
std::string RenderJson(const PartResult& result);

// "FACE_TYPE_INNER_WALL" -> "INNER_WALL": enum value names without their prefix.
absl::string_view EnumSuffix(absl::string_view value_name, absl::string_view prefix);

// Faces per type of one solid in FaceType order (index = proto enum value - 1),
// from the summary's face_type_counts.
std::vector<int> CountsByType(const v1::SolidSummary& summary);

}  // namespace shellseg::cli

#endif  // SHELLSEG_CLIENT_RENDER_H_
