// The labeled thin-shell part generator: parts whose every face's true type is known by
// construction (see tests/gen/labeled_shape.h for how labels are carried through the
// modelling history). Consumed by the recognizer tests and `shellseg eval`.
//
// Conventions of every family: millimetres, mold opening +Z (the open side of the shell
// faces +Z, the outer bottom faces -Z), 20 to 1000 faces, deterministic for a seed.
#ifndef SHELLSEG_TESTS_GEN_GENERATOR_H_
#define SHELLSEG_TESTS_GEN_GENERATOR_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/face_type.h"
#include "core/step_loader.h"

namespace shellseg::gen {

// The true type(s) of one read-back face.
struct FaceLabel {
  // Sorted, non-empty. More than one member where the paper leaves the face ambiguous
  // (e.g. a fillet between outer wall and outer bottom): any member is correct.
  std::vector<FaceType> accepted;
  bool fillet = false;
  std::string origin;  // how the face was made, for humans reading a failure
};

// A connected set of protrusion faces (paper 4.3.4, 4.4.5).
struct GroupLabel {
  Side side = Side::kInner;
  std::vector<int> faces;  // read-back face indices, ascending
};

struct LabeledPart {
  std::string name;      // "<family>-<variant>"
  std::string family;
  uint32_t seed = 0;
  std::string step;      // the STEP bytes written
  Part part;             // read back from `step` (core/step_loader.h)
  std::vector<FaceLabel> faces;  // by read-back face index (face index contract)
  TransitionType transition = TransitionType::kSimple;
  ConcavityType outer_bottom = ConcavityType::kNonConcave;
  ConcavityType outer_wall = ConcavityType::kNonConcave;
  std::vector<GroupLabel> protrusion_groups;  // sorted by first face index
};

// Names of the families this build knows, in table order.
std::vector<std::string> FamilyNames();

// Builds variant `variant` (>= 0) of `family` from `seed`. NotFound for an unknown
// family, InvalidArgument for a negative variant, Internal if modelling failed.
absl::StatusOr<LabeledPart> Generate(std::string_view family, int variant, uint32_t seed);

// The labels of a part as JSON (schema in /work/notes/gen_common.md: name, family, seed,
// face_count, transition_type, outer_bottom_type, outer_wall_type, faces[], protrusion_groups[]).
std::string LabelsToJson(const LabeledPart& part);

// Reads `<name>.step` and `<name>.labels.json` back into a LabeledPart (for `shellseg
// eval`). Fails if the files cannot be read, the JSON is malformed or names unknown
// types, or the label count differs from the STEP file's face count.
absl::StatusOr<LabeledPart> LoadLabeledPart(const std::string& step_path,
                                            const std::string& labels_path);

// Parses labels JSON text into `part` (everything but `step` and `part`).
absl::Status ParseLabelsJson(std::string_view json, LabeledPart* part);

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_GENERATOR_H_
