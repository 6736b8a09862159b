// Test-side checks of a LabeledPart shared by the gen tests (GEN-A's and GEN-B's). They
// use geometry freely: they verify the labeler, they are not part of it.
#ifndef SHELLSEG_TESTS_GEN_PART_CHECKS_H_
#define SHELLSEG_TESTS_GEN_PART_CHECKS_H_

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <BRepAdaptor_Surface.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepGProp_Face.hxx>
#include <BRepTools.hxx>
#include <GProp_GProps.hxx>
#include <ShapeAnalysis_FreeBounds.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <unistd.h>

#include "gtest/gtest.h"
#include "tests/gen/generator.h"

namespace shellseg::gen::testing {

inline TopTools_IndexedMapOfShape FaceMapOf(const LabeledPart& p) {
  TopTools_IndexedMapOfShape m;
  TopExp::MapShapes(p.part.shape, TopAbs_FACE, m);
  return m;
}

// Read-back indices of the faces sharing an edge with face i, given the part's face map
// (FaceMapOf) and its edge-to-faces map (TopExp::MapShapesAndAncestors, EDGE to FACE).
inline std::vector<int> AdjacentFaceIndices(
    const TopTools_IndexedMapOfShape& faces,
    const TopTools_IndexedDataMapOfShapeListOfShape& edge_faces, int i) {
  std::vector<int> out;
  for (TopExp_Explorer ex(faces(i + 1), TopAbs_EDGE); ex.More(); ex.Next()) {
    for (const TopoDS_Shape& n : edge_faces.FindFromKey(ex.Current())) {
      const int ni = faces.FindIndex(n) - 1;
      if (ni != i && std::find(out.begin(), out.end(), ni) == out.end()) out.push_back(ni);
    }
  }
  return out;
}

inline bool Accepts(const FaceLabel& l, FaceType t) {
  return std::find(l.accepted.begin(), l.accepted.end(), t) != l.accepted.end();
}
inline bool IsExactly(const FaceLabel& l, FaceType t) {
  return l.accepted.size() == 1 && l.accepted[0] == t;
}
// Whether `s` starts with `prefix`.
inline bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

// The non-fillet faces whose origin starts with `prefix` (a feature's faces).
inline std::vector<int> FacesWithPrefix(const LabeledPart& part, const std::string& prefix) {
  std::vector<int> out;
  for (size_t i = 0; i < part.faces.size(); ++i) {
    if (!part.faces[i].fillet && StartsWith(part.faces[i].origin, prefix)) {
      out.push_back(static_cast<int>(i));
    }
  }
  return out;
}

// The faces a feature's origin names, all of one exact type (and at least `min` of them).
inline void ExpectFeature(const LabeledPart& part, const std::string& prefix, FaceType type,
                          size_t min) {
  const std::vector<int> faces = FacesWithPrefix(part, prefix);
  EXPECT_GE(faces.size(), min) << prefix;
  for (int f : faces) EXPECT_TRUE(IsExactly(part.faces[f], type)) << "face " << f << " " << prefix;
}

inline int CountExactly(const LabeledPart& p, FaceType t, bool fillet_only = false) {
  int n = 0;
  for (const FaceLabel& l : p.faces) n += IsExactly(l, t) && (!fillet_only || l.fillet);
  return n;
}
inline int CountAccepting(const LabeledPart& p, FaceType t) {
  int n = 0;
  for (const FaceLabel& l : p.faces) n += Accepts(l, t);
  return n;
}

// Centroid and the outward normal at the middle of the face's parameter range.
struct FaceGeometry {
  GeomAbs_SurfaceType type = GeomAbs_OtherSurface;
  gp_Pnt centroid;
  gp_Dir normal;
  double area = 0;
};
inline FaceGeometry GeometryOf(const TopoDS_Face& f) {
  FaceGeometry g;
  g.type = BRepAdaptor_Surface(f, false).GetType();
  GProp_GProps props;
  BRepGProp::SurfaceProperties(f, props);
  g.centroid = props.CentreOfMass();
  g.area = props.Mass();
  double u0, u1, v0, v1;
  BRepTools::UVBounds(f, u0, u1, v0, v1);
  BRepGProp_Face gf(f);
  gp_Pnt p;
  gp_Vec n;
  gf.Normal((u0 + u1) / 2, (v0 + v1) / 2, p, n);  // accounts for the face orientation
  if (n.Magnitude() > 0) g.normal = gp_Dir(n);
  return g;
}

// Invariants every generated part must satisfy (gen_common.md "Tests").
inline void ExpectWellFormed(const LabeledPart& p) {
  SCOPED_TRACE(p.name);
  ASSERT_FALSE(p.part.shape.IsNull());
  EXPECT_TRUE(BRepCheck_Analyzer(p.part.shape).IsValid());
  TopTools_IndexedMapOfShape solids;
  TopExp::MapShapes(p.part.shape, TopAbs_SOLID, solids);
  EXPECT_EQ(solids.Extent(), 1);
  ShapeAnalysis_FreeBounds free_bounds(p.part.shape);
  TopTools_IndexedMapOfShape free_edges;
  TopExp::MapShapes(free_bounds.GetOpenWires(), TopAbs_EDGE, free_edges);
  TopExp::MapShapes(free_bounds.GetClosedWires(), TopAbs_EDGE, free_edges);
  EXPECT_EQ(free_edges.Extent(), 0) << "solid is not closed";

  const TopTools_IndexedMapOfShape faces = FaceMapOf(p);
  ASSERT_EQ(static_cast<int>(p.faces.size()), faces.Extent());
  EXPECT_EQ(p.part.face_count, faces.Extent());
  EXPECT_GE(faces.Extent(), 20);
  EXPECT_LE(faces.Extent(), 1000);
  for (size_t i = 0; i < p.faces.size(); ++i) {
    const FaceLabel& l = p.faces[i];
    EXPECT_FALSE(l.accepted.empty()) << "face " << i;
    EXPECT_TRUE(std::is_sorted(l.accepted.begin(), l.accepted.end())) << "face " << i;
    EXPECT_TRUE(std::adjacent_find(l.accepted.begin(), l.accepted.end()) == l.accepted.end());
    EXPECT_FALSE(l.origin.empty()) << "face " << i;
    // A set never mixes inner and outer: the side of a face is never in doubt. The one
    // exception is TRANSITION with a single outer skin type: the outer-edge finish of a
    // through opening larger than l_max blends the transition into the outer skin
    // (families_openings.h).
    std::set<Side> sides;
    for (FaceType t : l.accepted) sides.insert(SideOf(t));
    const bool transition_into_outer_skin =
        l.accepted.size() == 2 && l.accepted[0] == FaceType::kTransition &&
        (l.accepted[1] == FaceType::kOuterWall || l.accepted[1] == FaceType::kOuterBottom);
    EXPECT_TRUE(sides.size() == 1u || transition_into_outer_skin)
        << "face " << i << " (" << l.origin << ")";
  }

  // Protrusion groups: disjoint, connected, exactly the definite protrusion faces.
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(p.part.shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  std::vector<int> group_of(p.faces.size(), -1);
  for (size_t g = 0; g < p.protrusion_groups.size(); ++g) {
    const GroupLabel& group = p.protrusion_groups[g];
    ASSERT_FALSE(group.faces.empty());
    const FaceType want =
        group.side == Side::kInner ? FaceType::kInnerProtrusion : FaceType::kOuterProtrusion;
    for (int f : group.faces) {
      ASSERT_GE(f, 0);
      ASSERT_LT(f, static_cast<int>(p.faces.size()));
      EXPECT_EQ(group_of[f], -1) << "face " << f << " in two groups";
      group_of[f] = static_cast<int>(g);
      EXPECT_TRUE(IsExactly(p.faces[f], want)) << "group face " << f;
    }
    // Connected: flood fill within the group reaches every member.
    std::set<int> members(group.faces.begin(), group.faces.end()), reached = {group.faces[0]};
    std::vector<int> stack = {group.faces[0]};
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (TopExp_Explorer ex(faces(f + 1), TopAbs_EDGE); ex.More(); ex.Next()) {
        for (const TopoDS_Shape& n : edge_faces.FindFromKey(ex.Current())) {
          const int ni = faces.FindIndex(n) - 1;
          if (members.count(ni) && reached.insert(ni).second) stack.push_back(ni);
        }
      }
    }
    EXPECT_EQ(reached.size(), members.size()) << "group " << g << " is not connected";
  }
  for (size_t i = 0; i < p.faces.size(); ++i) {
    if (IsExactly(p.faces[i], FaceType::kInnerProtrusion) ||
        IsExactly(p.faces[i], FaceType::kOuterProtrusion)) {
      EXPECT_GE(group_of[i], 0) << "protrusion face " << i << " in no group";
    }
  }
}

// Writes the part's files to a fresh temp dir, loads them with LoadLabeledPart and
// expects every label field equal.
inline void ExpectJsonRoundTrip(const LabeledPart& p) {
  SCOPED_TRACE(p.name);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("shellseg_gen_rt_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string step_path = (dir / (p.name + ".step")).string();
  const std::string labels_path = (dir / (p.name + ".labels.json")).string();
  {
    std::ofstream(step_path, std::ios::binary) << p.step;
    std::ofstream(labels_path, std::ios::binary) << LabelsToJson(p);
  }
  absl::StatusOr<LabeledPart> back = LoadLabeledPart(step_path, labels_path);
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->name, p.name);
  EXPECT_EQ(back->family, p.family);
  EXPECT_EQ(back->seed, p.seed);
  EXPECT_EQ(back->transition, p.transition);
  EXPECT_EQ(back->outer_bottom, p.outer_bottom);
  EXPECT_EQ(back->outer_wall, p.outer_wall);
  EXPECT_EQ(back->part.face_count, p.part.face_count);
  ASSERT_EQ(back->faces.size(), p.faces.size());
  for (size_t i = 0; i < p.faces.size(); ++i) {
    EXPECT_EQ(back->faces[i].accepted, p.faces[i].accepted) << "face " << i;
    EXPECT_EQ(back->faces[i].fillet, p.faces[i].fillet) << "face " << i;
    EXPECT_EQ(back->faces[i].origin, p.faces[i].origin) << "face " << i;
  }
  ASSERT_EQ(back->protrusion_groups.size(), p.protrusion_groups.size());
  for (size_t g = 0; g < p.protrusion_groups.size(); ++g) {
    EXPECT_EQ(back->protrusion_groups[g].side, p.protrusion_groups[g].side);
    EXPECT_EQ(back->protrusion_groups[g].faces, p.protrusion_groups[g].faces);
  }
  EXPECT_EQ(LabelsToJson(*back), LabelsToJson(p));
}

// The DATA section of the STEP bytes without what OCCT varies per write: the header's
// time stamp and the per-process counter in the product name ("...translator 7.6 10").
inline std::string StepData(const std::string& step) {
  const size_t at = step.find("DATA;");
  const std::string data = at == std::string::npos ? step : step.substr(at);
  static const std::regex kProductCounter("(STEP translator [0-9.]+) [0-9]+");
  static const std::regex kSpace("\\s+");  // the writer wraps lines by length
  return std::regex_replace(std::regex_replace(data, kProductCounter, "$1"), kSpace, "");
}

// Generates each (family, variant, seed) once per test binary: several tests inspect the
// same parts, and modelling dominates the run time. nullptr (and a test failure) if the
// part could not be generated.
inline const LabeledPart* CachedPart(const std::string& family, int variant, uint32_t seed) {
  static auto* cache = new std::map<std::tuple<std::string, int, uint32_t>, LabeledPart>();
  const auto key = std::make_tuple(family, variant, seed);
  auto it = cache->find(key);
  if (it == cache->end()) {
    absl::StatusOr<LabeledPart> part = Generate(family, variant, seed);
    if (!part.ok()) {
      ADD_FAILURE() << family << "-" << variant << ": " << part.status();
      return nullptr;
    }
    it = cache->emplace(key, *std::move(part)).first;
  }
  return &it->second;
}

// Two generations of each variant of a family at one seed give the same STEP data and the
// same labels: the generator may draw only from its seeded random source.
inline void ExpectSameSeedGivesTheSamePart(const std::string& family, int variants,
                                           uint32_t seed) {
  for (int v = 0; v < variants; ++v) {
    absl::StatusOr<LabeledPart> a = Generate(family, v, seed);
    absl::StatusOr<LabeledPart> b = Generate(family, v, seed);
    ASSERT_TRUE(a.ok() && b.ok()) << family << "-" << v;
    // EXPECT_TRUE: a failure message of two STEP files would be unreadable.
    EXPECT_TRUE(StepData(a->step) == StepData(b->step)) << family << "-" << v << ": STEP data differ";
    EXPECT_EQ(LabelsToJson(*a), LabelsToJson(*b)) << family << "-" << v;
  }
}

}  // namespace shellseg::gen::testing

#endif  // SHELLSEG_TESTS_GEN_PART_CHECKS_H_
