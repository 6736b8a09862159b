// shellseg-debug: prints every stage's intermediate per-face data for one generated
// part, next to its labels. A developer tool for reading the rules against a part.
#include <iostream>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/str_format.h"
#include "core/face_rays.h"
#include "core/fillets.h"
#include "core/holes.h"
#include "core/inner_faces.h"
#include "core/model.h"
#include "core/outer_faces.h"
#include "core/ray_caster.h"
#include "core/separation.h"
#include "core/transition.h"
#include "tests/gen/generator.h"

ABSL_FLAG(std::string, family, "open_box", "generator family");
ABSL_FLAG(int, variant, 0, "variant");
ABSL_FLAG(uint32_t, seed, 1, "seed");

int main(int argc, char** argv) {
  using namespace shellseg;
  absl::ParseCommandLine(argc, argv);
  auto part = gen::Generate(absl::GetFlag(FLAGS_family), absl::GetFlag(FLAGS_variant),
                            absl::GetFlag(FLAGS_seed));
  if (!part.ok()) {
    std::cerr << part.status() << "\n";
    return 1;
  }
  Params params;
  auto model = Model::Build(part->part.shape, params);
  if (!model.ok()) return 1;
  const Model& m = **model;
  FilletSet fillets = RecognizeFillets(m, params);
  HoleSet holes = RecognizeHoles(m, fillets, params);
  auto rc = RayCaster::Build(m);
  FaceRays rays(m, **rc, params.grazing_ray_lift_rel * m.Diagonal());
  const auto across = NeighboursAcrossFillets(m, fillets);
  StageContext ctx{m, fillets, holes, rays, params, across, nullptr};
  SeparationResult sep = SeparateInnerOuter(ctx);
  TransitionResult tr = ClassifyTransition(ctx, sep);
  InnerResult inner = RecognizeInnerFaces(ctx, sep, tr);
  OuterResult outer = RecognizeOuterFaces(ctx, sep, tr);
  const char* cand[] = {"inner", "wall", "outer", "hole"};
  const char* side[] = {"IN", "OUT", "HOLE"};
  std::cout << absl::StrFormat("transition %s, parting line %d edges (closed %d), loops %d\n",
                               std::string(TransitionTypeName(tr.type)),
                               sep.parting_line.size(), sep.parting_line_closed,
                               sep.loops.size());
  for (const std::string& note : tr.notes) std::cout << "note: " << note << "\n";
  for (int f = 0; f < m.FaceCount(); ++f) {
    const FaceInfo& fi = m.face(f);
    std::string type = "-";
    if (inner.type[f]) type = std::string(FaceTypeName(*inner.type[f]));
    if (outer.type[f]) type = std::string(FaceTypeName(*outer.type[f]));
    std::string label;
    for (FaceType t : part->faces[f].accepted) label += std::string(FaceTypeName(t)) + " ";
    std::cout << absl::StrFormat(
        "%3d %-8s r=%5.2f th=%6.1f z=%7.2f cand=%-5s%s side=%-4s %-3s got=%-16s want=%-18s %s\n", f,
        SurfaceKindName(fi.surface), fi.radius, fi.primary.theta_deg, fi.centroid.z,
        cand[static_cast<int>(sep.candidate[f])], sep.marked[f] ? "*" : " ",
        side[static_cast<int>(sep.side[f])], fillets.IsFillet(f) ? "F" : "",
        type, label, part->faces[f].origin.substr(0, 60));
  }
  return 0;
}
