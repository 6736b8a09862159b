// shellseg-debug: prints every stage's intermediate per-face data for one generated
// part, next to its labels. A developer tool for reading the rules against a part.
#include <fstream>
#include <iostream>
#include <iterator>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/flags/marshalling.h"
#include "core/face_rays.h"
#include "core/faceted.h"
#include "core/faceted_blends.h"
#include "core/fillets.h"
#include "core/holes.h"
#include "core/inner_faces.h"
#include "core/model.h"
#include "core/opening_direction.h"
#include "core/step_loader.h"
#include "tests/eval/part_source.h"
#include "core/outer_faces.h"
#include "core/ray_caster.h"
#include "core/separation.h"
#include "core/transition.h"
#include "tests/gen/generator.h"

ABSL_FLAG(std::string, family, "open_box", "generator family");
ABSL_FLAG(int, variant, 0, "variant");
ABSL_FLAG(uint32_t, seed, 1, "seed");
ABSL_FLAG(std::string, step, "",
          "a STEP file to read instead of a generated part (no labels; oriented as Recognize does)");
ABSL_FLAG(int, solid, 0, "with --step: which solid");
ABSL_FLAG(std::string, dialect, "native",
          "CAD-exporter dialect of the generated part (tests/gen/dialect.h): native, nurbs, "
          "split_closed, split_large");
ABSL_FLAG(double, scale, 1.0,
          "scale the part by this factor and r_max, l_max, d_w with it (see shellseg-eval)");
ABSL_FLAG(bool, auto_opening, true,
          "choose the mold opening direction (Params::auto_opening_direction); false keeps +Z");
ABSL_FLAG(std::vector<std::string>, edges, {},
          "face indices whose edges (neighbour, convexity, continuity, angle, length) are printed");
ABSL_FLAG(std::vector<std::string>, rays, {},
          "face indices whose per-sample ray hits (all 8 directions) are printed");

int main(int argc, char** argv) {
  using namespace shellseg;
  absl::ParseCommandLine(argc, argv);
  Params params;
  params.auto_opening_direction = absl::GetFlag(FLAGS_auto_opening);
  gen::Dialect dialect = gen::Dialect::kNative;
  if (!gen::ParseDialect(absl::GetFlag(FLAGS_dialect), &dialect)) {
    std::cerr << "unknown --dialect " << absl::GetFlag(FLAGS_dialect) << "\n";
    return 1;
  }
  gen::LabeledPart labeled;
  std::unique_ptr<Model> owned_model;
  std::unique_ptr<RayCaster> owned_rays;
  auto loaded = eval::LoadToolPart(absl::GetFlag(FLAGS_step), absl::GetFlag(FLAGS_solid),
                                   absl::GetFlag(FLAGS_family), absl::GetFlag(FLAGS_variant),
                                   absl::GetFlag(FLAGS_seed), dialect);
  if (!loaded.ok()) {
    std::cerr << loaded.status() << "\n";
    return 1;
  }
  labeled = std::move(*loaded);
  if (absl::GetFlag(FLAGS_scale) != 1) {
    auto scaled = eval::ScaledPart(labeled, absl::GetFlag(FLAGS_scale));
    if (!scaled.ok()) {
      std::cerr << scaled.status() << "\n";
      return 1;
    }
    labeled = std::move(*scaled);
    params = eval::ScaledParams(params, absl::GetFlag(FLAGS_scale));
  }
  auto oriented = BuildOrientedModel(labeled.part.shape, params);
  if (!oriented.ok()) {
    std::cerr << oriented.status() << "\n";
    return 1;
  }
  std::cout << "opening: " << oriented->choice.reason << "\n";
  for (const OpeningCandidate& c : oriented->choice.candidates) {
    // A candidate scored in the first pass only is marked "coarse"; one scored in full
    // shows its first-pass estimate too (Params::opening_coarse_stride).
    std::cout << absl::StrFormat("  candidate (%.2f %.2f %.2f) %-9s score %+.3f lines %d%s\n",
                                 c.axis.x, c.axis.y, c.axis.z, c.source, c.score, c.lines_hit,
                                 c.coarse ? " coarse"
                                 : c.coarse_score != 0
                                     ? absl::StrFormat(" (first pass %+.3f)", c.coarse_score)
                                     : std::string());
  }
  owned_model = std::move(oriented->model);
  owned_rays = std::move(oriented->rays);
  std::cout << absl::StrFormat("opening direction (%.2f %.2f %.2f)\n", oriented->opening_direction.x,
                               oriented->opening_direction.y, oriented->opening_direction.z);
  const Model& m = *owned_model;
  std::cout << absl::StrFormat("box (%.2f %.2f %.2f)-(%.2f %.2f %.2f)\n", m.box().min.x,
                               m.box().min.y, m.box().min.z, m.box().max.x, m.box().max.y,
                               m.box().max.z);
  const gen::LabeledPart* part = &labeled;
  FilletSet fillets = RecognizeFillets(m, params);
  // As core/recognize.cc: a faceted part's blends are read from its strips of facets.
  const bool faceted = DetectFaceted(m).faceted;
  FacetedBlendReport faceted_blends;
  if (faceted) faceted_blends = AddFacetedBlends(m, params, &fillets);
  HoleSet holes = RecognizeHoles(m, fillets, params);
  FaceRays rays(m, *owned_rays, params.grazing_ray_lift_rel * m.Diagonal());
  const auto across = NeighboursAcrossFillets(m, fillets);
  const auto same_surface = SameSurfaceFaces(m);
  StageContext ctx{m, fillets, holes, rays, params, across, same_surface, nullptr};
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
  std::cout << absl::StrFormat("outer bottom %s, outer wall %s, step transition %d\n",
                               std::string(ConcavityTypeName(outer.bottom_type)),
                               std::string(ConcavityTypeName(outer.wall_type)),
                               outer.step_transition);
  for (const std::string& note : tr.notes) std::cout << "note: " << note << "\n";
  std::cout << "parting line edges (face0/face1 z):";
  for (int e : sep.parting_line) {
    const EdgeInfo& ei = m.edge(e);
    std::cout << absl::StrFormat(" %d/%d@%.2f", ei.face0, ei.face1, ei.midpoint.z);
  }
  std::cout << "\ng_dtr:";
  for (int f : tr.g_dtr) std::cout << " " << f;
  std::cout << "\n";
  // As Recognize merges them: a large opening's lining is TRANSITION on either side, and
  // a faceted blend's facets take one type.
  std::vector<FaceType> types(m.FaceCount(), FaceType::kInnerProtrusion);
  std::vector<bool> typed(m.FaceCount(), false);
  for (int f = 0; f < m.FaceCount(); ++f) {
    std::optional<FaceType> t = inner.type[f];
    if (outer.type[f]) t = outer.type[f];
    if (f < static_cast<int>(tr.is_opening.size()) && tr.is_opening[f]) t = FaceType::kTransition;
    if (t) {
      types[f] = *t;
    } else if (sep.side[f] != Side::kInner) {
      types[f] = sep.side[f] == Side::kThroughHole ? FaceType::kThroughHole
                                                   : FaceType::kOuterProtrusion;
    }
    typed[f] = t.has_value();
  }
  if (faceted) UnifyFacetedRuns(m, faceted_blends, sep.parting_line, &types);
  for (int f = 0; f < m.FaceCount(); ++f) {
    const FaceInfo& fi = m.face(f);
    const std::string type = typed[f] ? std::string(FaceTypeName(types[f])) : "-";
    std::string label;
    if (f < static_cast<int>(part->faces.size())) {
      for (FaceType t : part->faces[f].accepted) label += std::string(FaceTypeName(t)) + " ";
    }
    std::cout << absl::StrFormat(
        "%3d %-8s r=%5.2f th=%6.1f z=%7.2f a=%8.1f cand=%-5s%s side=%-4s %-3s got=%-16s want=%-18s "
        "%s\n",
        f, SurfaceKindName(fi.surface), fi.radius, fi.primary.theta_deg, fi.centroid.z, fi.area,
        cand[static_cast<int>(sep.candidate[f])], sep.marked[f] ? "*" : " ",
        side[static_cast<int>(sep.side[f])], fillets.IsFillet(f) ? "F" : "",
        type, label,
        f < static_cast<int>(part->faces.size()) ? part->faces[f].origin.substr(0, 60) : "");
  }
  const char* convexity_names[] = {"convex", "concave", "smooth"};
  for (const std::string& fs : absl::GetFlag(FLAGS_edges)) {
    int f = -1;
    if (!absl::SimpleAtoi(fs, &f) || f < 0 || f >= m.FaceCount()) continue;
    std::cout << absl::StrFormat("edges of face %d (max curvature %.4g):\n", f,
                                 m.face(f).max_curvature);
    for (int e : m.face(f).edges) {
      const EdgeInfo& ei = m.edge(e);
      std::cout << absl::StrFormat("  edge %d -> face %d: %s G%d angle %.2f length %.4g%s\n", e,
                                   ei.Other(f), convexity_names[static_cast<int>(ei.convexity)],
                                   static_cast<int>(ei.continuity), ei.normal_angle_deg,
                                   ei.length, IsTangentEdge(ei) ? " tangent" : "");
    }
  }
  const char* dir_names[] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z", "n", "-n"};
  for (const std::string& fs : absl::GetFlag(FLAGS_rays)) {
    int f = -1;
    if (!absl::SimpleAtoi(fs, &f) || f < 0 || f >= m.FaceCount()) continue;
    const FaceInfo& fi = m.face(f);
    std::cout << absl::StrFormat("rays of face %d: area %.3f box (%.2f %.2f %.2f)-(%.2f %.2f %.2f), adjacent", f,
                                 fi.area, fi.box.min.x, fi.box.min.y, fi.box.min.z,
                                 fi.box.max.x, fi.box.max.y, fi.box.max.z);
    for (int a : fi.adjacent) std::cout << " " << a;
    if (fillets.IsFillet(f)) {
      std::cout << absl::StrFormat("; fillet (%s, %s, r %.2f) joins",
                                   fillets.Of(f).vertex_blend ? "VBF" : "EBF",
                                   fillets.Of(f).convex ? "convex" : "concave",
                                   fillets.Of(f).radius_mm);
      for (int j : fillets.Of(f).joins) std::cout << " " << j;
    }
    std::cout << "\n";
    for (const Hole& h : holes.holes) {
      if (!std::binary_search(h.faces.begin(), h.faces.end(), f)) continue;
      std::cout << absl::StrFormat("  in %s hole (perimeter %.1f mm, %d mouths), faces",
                                   h.through ? "a through" : "a blind", h.perimeter_mm,
                                   h.boundary_loops.size());
      for (int g : h.faces) std::cout << " " << g;
      std::cout << "\n";
    }
    const char* convexity[] = {"convex", "concave", "smooth"};
    for (int a : fi.adjacent) {
      for (int e : m.EdgesBetween(f, a)) {
        const EdgeInfo& ei = m.edge(e);
        std::cout << absl::StrFormat("  edge %d to %d: %s, normal angle %.2f deg, z %.2f\n", e, a,
                                     convexity[static_cast<int>(ei.convexity)],
                                     ei.normal_angle_deg, ei.midpoint.z);
      }
    }
    for (size_t si = 0; si < fi.samples.size(); ++si) {
      const FaceSample& smp = fi.samples[si];
      std::cout << absl::StrFormat("  s%zu p=(%.2f %.2f %.2f) n=(%.2f %.2f %.2f) w=%.2f:", si,
                                   smp.point.x, smp.point.y, smp.point.z, smp.normal.x,
                                   smp.normal.y, smp.normal.z, smp.weight);
      for (int d = 0; d < kRayDirCount; ++d) {
        const RayHit& h = rays.SampleHits(f, static_cast<RayDir>(d))[si];
        if (h.hit()) {
          std::cout << absl::StrFormat(" %s:%d@%.2f", dir_names[d], h.face, h.distance);
        } else {
          std::cout << " " << dir_names[d] << ":-";
        }
      }
      std::cout << "\n";
    }
  }
  return 0;
}
