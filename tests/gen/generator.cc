#include "tests/gen/generator.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "tests/gen/families.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {
namespace {

using BuildFn = absl::StatusOr<LabeledPart> (*)(int variant, uint32_t seed);

struct Family {
  const char* name;
  BuildFn build;
};

// The family table. GEN-B's families are listed only when their source files are part
// of the build (tests/gen/CMakeLists.txt sets the definitions).
const std::vector<Family>& Families() {
  static const std::vector<Family>* const kFamilies = new std::vector<Family>{
      {"open_box", &BuildOpenBox},
      {"ribs_bosses", &BuildRibsBosses},
      {"through_holes", &BuildThroughHoles},
      {"step_wall", &BuildStepWall},
      {"curved", &BuildCurved},
      {"large", &BuildLarge},
      {"freeform", &BuildFreeform},
#ifdef SHELLSEG_GEN_HAS_OUTER
      {"outer_sparse", &BuildOuterSparse},
      {"outer_ribs", &BuildOuterRibs},
      {"flange", &BuildFlange},
      {"concave_bottom", &BuildConcaveBottom},
#endif
#ifdef SHELLSEG_GEN_HAS_RIM
      {"rim_step", &BuildRimStep},
      {"rim_open_step", &BuildRimOpenStep},
      {"rim_extruded_ridge", &BuildRimExtrudedRidge},
      {"rim_depressed_ridge", &BuildRimDepressedRidge},
#endif
      {"rim_details", &BuildRimDetails},
      {"wall_features", &BuildWallFeatures},
      {"large_openings", &BuildLargeOpenings},
      {"outlines", &BuildOutlines},
      {"contoured_rim", &BuildContouredRim},
#ifdef SHELLSEG_GEN_HAS_OUTER  // vents builds on the block kit of families_outer.cc
      {"vents", &BuildVents},
      {"sleeves", &BuildSleeves},  // also on the block kit
      {"compartments", &BuildCompartments},  // also on the block kit
      {"housing_details", &BuildHousingDetails},  // also on the block kit
      {"battery_bay", &BuildBatteryBay},  // also on the block kit
      {"handheld", &BuildHandheld},  // also on the block kit
      {"clips", &BuildClips},  // also on the block kit
      {"grids", &BuildGrids},  // also on the block kit
      {"chamfered", &BuildChamfered},  // also on the block kit
      {"sloped_floor", &BuildSlopedFloor},  // also on the block kit
#endif
      {"revolved", &BuildRevolved},
  };
  return *kFamilies;
}

absl::StatusOr<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot open ", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return absl::DataLossError(absl::StrCat("cannot read ", path));
  return ss.str();
}

}  // namespace

std::vector<std::string> FamilyNames() {
  std::vector<std::string> names;
  for (const Family& f : Families()) names.emplace_back(f.name);
  return names;
}

absl::StatusOr<LabeledPart> Generate(std::string_view family, int variant, uint32_t seed) {
  if (variant < 0) {
    return absl::InvalidArgumentError(absl::StrCat("variant must be >= 0, got ", variant));
  }
  for (const Family& f : Families()) {
    if (family == f.name) return f.build(variant, seed);
  }
  return absl::NotFoundError(absl::StrCat("unknown family '", std::string(family), "' (known: ",
                                          absl::StrJoin(FamilyNames(), ", "), ")"));
}

std::string LabelsToJson(const LabeledPart& part) {
  nlohmann::ordered_json j;
  j["name"] = part.name;
  j["family"] = part.family;
  j["seed"] = part.seed;
  j["face_count"] = part.faces.size();
  j["transition_type"] = std::string(TransitionTypeName(part.transition));
  j["outer_bottom_type"] = std::string(ConcavityTypeName(part.outer_bottom));
  j["outer_wall_type"] = std::string(ConcavityTypeName(part.outer_wall));
  nlohmann::ordered_json faces = nlohmann::ordered_json::array();
  for (size_t i = 0; i < part.faces.size(); ++i) {
    const FaceLabel& f = part.faces[i];
    nlohmann::ordered_json jf;
    jf["index"] = i;
    nlohmann::ordered_json accepted = nlohmann::ordered_json::array();
    for (FaceType t : f.accepted) accepted.push_back(std::string(FaceTypeName(t)));
    jf["accepted"] = std::move(accepted);
    jf["fillet"] = f.fillet;
    jf["origin"] = f.origin;
    faces.push_back(std::move(jf));
  }
  j["faces"] = std::move(faces);
  nlohmann::ordered_json groups = nlohmann::ordered_json::array();
  for (const GroupLabel& g : part.protrusion_groups) {
    nlohmann::ordered_json jg;
    jg["side"] = std::string(SideName(g.side));
    jg["faces"] = g.faces;
    groups.push_back(std::move(jg));
  }
  j["protrusion_groups"] = std::move(groups);
  return j.dump(1);
}

absl::Status ParseLabelsJson(std::string_view text, LabeledPart* part) {
  nlohmann::json j = nlohmann::json::parse(text.begin(), text.end(), nullptr,
                                           /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) {
    return absl::InvalidArgumentError("labels are not a JSON object");
  }
  try {
    part->name = j.at("name").get<std::string>();
    part->family = j.at("family").get<std::string>();
    part->seed = j.at("seed").get<uint32_t>();
    const std::string transition = j.at("transition_type").get<std::string>();
    if (!ParseTransitionType(transition, &part->transition)) {
      return absl::InvalidArgumentError(absl::StrCat("unknown transition_type ", transition));
    }
    const std::string bottom = j.at("outer_bottom_type").get<std::string>();
    if (!ParseConcavityType(bottom, &part->outer_bottom)) {
      return absl::InvalidArgumentError(absl::StrCat("unknown outer_bottom_type ", bottom));
    }
    const std::string wall = j.at("outer_wall_type").get<std::string>();
    if (!ParseConcavityType(wall, &part->outer_wall)) {
      return absl::InvalidArgumentError(absl::StrCat("unknown outer_wall_type ", wall));
    }
    const size_t face_count = j.at("face_count").get<size_t>();
    const nlohmann::json& faces = j.at("faces");
    if (!faces.is_array() || faces.size() != face_count) {
      return absl::InvalidArgumentError(absl::StrCat("faces[] has ", faces.size(),
                                                     " entries, face_count says ", face_count));
    }
    part->faces.assign(face_count, FaceLabel{});
    std::vector<bool> seen(face_count, false);
    for (const nlohmann::json& jf : faces) {
      const size_t index = jf.at("index").get<size_t>();
      if (index >= face_count || seen[index]) {
        return absl::InvalidArgumentError(absl::StrCat("bad or repeated face index ", index));
      }
      seen[index] = true;
      FaceLabel& f = part->faces[index];
      for (const nlohmann::json& t : jf.at("accepted")) {
        FaceType type;
        const std::string name = t.get<std::string>();
        if (!ParseFaceType(name, &type)) {
          return absl::InvalidArgumentError(absl::StrCat("unknown face type ", name));
        }
        f.accepted.push_back(type);
      }
      if (f.accepted.empty()) {
        return absl::InvalidArgumentError(absl::StrCat("face ", index, " has no type"));
      }
      f.fillet = jf.value("fillet", false);
      f.origin = jf.value("origin", std::string());
    }
    part->protrusion_groups.clear();
    for (const nlohmann::json& jg : j.at("protrusion_groups")) {
      GroupLabel g;
      const std::string side = jg.at("side").get<std::string>();
      if (side == SideName(Side::kInner)) {
        g.side = Side::kInner;
      } else if (side == SideName(Side::kOuter)) {
        g.side = Side::kOuter;
      } else {
        return absl::InvalidArgumentError(absl::StrCat("bad protrusion group side ", side));
      }
      for (const nlohmann::json& f : jg.at("faces")) {
        const int index = f.get<int>();
        if (index < 0 || static_cast<size_t>(index) >= face_count) {
          return absl::InvalidArgumentError(absl::StrCat("group face ", index, " out of range"));
        }
        g.faces.push_back(index);
      }
      part->protrusion_groups.push_back(std::move(g));
    }
  } catch (const nlohmann::json::exception& e) {
    return absl::InvalidArgumentError(absl::StrCat("malformed labels JSON: ", e.what()));
  }
  return absl::OkStatus();
}

absl::StatusOr<LabeledPart> LoadLabeledPart(const std::string& step_path,
                                            const std::string& labels_path) {
  absl::StatusOr<std::string> step = ReadFile(step_path);
  if (!step.ok()) return step.status();
  absl::StatusOr<std::string> labels = ReadFile(labels_path);
  if (!labels.ok()) return labels.status();
  LabeledPart part;
  if (absl::Status s = ParseLabelsJson(*labels, &part); !s.ok()) {
    return absl::Status(s.code(), absl::StrCat(labels_path, ": ", s.message()));
  }
  absl::StatusOr<LoadedStep> loaded = LoadStep(*step);
  if (!loaded.ok()) {
    return absl::Status(loaded.status().code(),
                        absl::StrCat(step_path, ": ", loaded.status().message()));
  }
  if (loaded->parts.size() != 1) {
    return absl::InvalidArgumentError(absl::StrCat(step_path, " holds ", loaded->parts.size(),
                                                   " solids; labeled parts have one"));
  }
  part.step = *std::move(step);
  part.part = std::move(loaded->parts[0]);
  if (part.part.face_count != static_cast<int>(part.faces.size())) {
    return absl::InvalidArgumentError(absl::StrCat(
        labels_path, " labels ", part.faces.size(), " faces but ", step_path, " has ",
        part.part.face_count));
  }
  return part;
}

}  // namespace shellseg::gen
