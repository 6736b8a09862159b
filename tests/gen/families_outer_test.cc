// Tests of GEN-B's families (families_outer.cc, families_rim.cc): every part is a valid
// labeled solid that survives the STEP and JSON round trips, generation is deterministic,
// and per-family checks that would catch a broken labeler: the labels are compared with
// the geometry they must have by the paper's definitions (these checks use geometry
// freely; the labeler never does).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepClass3d_SolidExplorer.hxx>
#include <BRepTools.hxx>
#include <ElSLib.hxx>
#include <gp_Cylinder.hxx>
#include <gp_Lin.hxx>
#include <Bnd_Box.hxx>

#include "absl/strings/match.h"
#include "core/params.h"
#include "gtest/gtest.h"
#include "tests/gen/generator.h"
#include "tests/gen/part_checks.h"

namespace shellseg::gen {
namespace {

using testing::Accepts;
using testing::CountExactly;
using testing::FaceGeometry;
using testing::FaceMapOf;
using testing::GeometryOf;
using testing::IsExactly;
using T = FaceType;

constexpr uint32_t kSeed = 7;
constexpr int kVariants = 2;

const std::vector<std::string>& GenBFamilies() {
  static const std::vector<std::string>* const kNames = new std::vector<std::string>{
      "outer_sparse", "outer_ribs",    "flange",             "concave_bottom",
      "rim_step",     "rim_open_step", "rim_extruded_ridge", "rim_depressed_ridge"};
  return *kNames;
}

// Parts are slow to build (seconds); every test shares one per (family, variant).
const LabeledPart& PartOf(const std::string& family, int variant) {
  static auto* const cache = new std::map<std::pair<std::string, int>, LabeledPart>();
  auto it = cache->find({family, variant});
  if (it == cache->end()) {
    absl::StatusOr<LabeledPart> p = Generate(family, variant, kSeed);
    EXPECT_TRUE(p.ok()) << family << "-" << variant << ": " << p.status();
    LabeledPart part = p.ok() ? *std::move(p) : LabeledPart{};
    it = cache->emplace(std::make_pair(family, variant), std::move(part)).first;
  }
  return it->second;
}

// Per-face geometry of a part, with its label.
struct Face {
  int index;
  const FaceLabel* label;
  FaceGeometry g;
  bool planar() const { return g.type == GeomAbs_Plane; }
  bool facing_up() const { return planar() && g.normal.Z() > 1 - 1e-9; }
  bool facing_down() const { return planar() && g.normal.Z() < -1 + 1e-9; }
  // Side faces: drafted at most 5 deg (plus margin) from vertical.
  bool upright() const { return planar() && std::abs(g.normal.Z()) < std::sin(6 * M_PI / 180); }
};

std::vector<Face> FacesOf(const LabeledPart& p) {
  const TopTools_IndexedMapOfShape m = FaceMapOf(p);
  std::vector<Face> out;
  for (int i = 0; i < m.Extent(); ++i) {
    out.push_back({i, &p.faces[i], GeometryOf(TopoDS::Face(m(i + 1)))});
  }
  return out;
}

Bnd_Box BoxOf(const LabeledPart& p) {
  Bnd_Box box;
  BRepBndLib::AddOptimal(p.part.shape, box, false, false);
  return box;
}

// Distinct values (to within tol) of z over `faces`.
std::vector<double> Levels(const std::vector<const Face*>& faces, double tol) {
  std::vector<double> z;
  for (const Face* f : faces) z.push_back(f->g.centroid.Z());
  std::sort(z.begin(), z.end());
  std::vector<double> levels;
  for (double v : z) {
    if (levels.empty() || v - levels.back() > tol) levels.push_back(v);
  }
  return levels;
}

// Edge adjacency of a part's faces: neighbours[i] = faces sharing an edge with face i.
std::vector<std::set<int>> Neighbours(const LabeledPart& p) {
  const TopTools_IndexedMapOfShape faces = FaceMapOf(p);
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(p.part.shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  std::vector<std::set<int>> out(faces.Extent());
  for (int e = 1; e <= edge_faces.Extent(); ++e) {
    for (const TopoDS_Shape& a : edge_faces(e)) {
      for (const TopoDS_Shape& b : edge_faces(e)) {
        const int ia = faces.FindIndex(a) - 1, ib = faces.FindIndex(b) - 1;
        if (ia >= 0 && ib >= 0 && ia != ib) out[ia].insert(ib);
      }
    }
  }
  return out;
}

// Connected components (by shared edges) of the faces satisfying `in`.
int Components(const LabeledPart& p, const std::function<bool(const FaceLabel&)>& in) {
  const TopTools_IndexedMapOfShape faces = FaceMapOf(p);
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(p.part.shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  std::vector<int> seen(p.faces.size(), 0);
  int components = 0;
  for (size_t s = 0; s < p.faces.size(); ++s) {
    if (seen[s] || !in(p.faces[s])) continue;
    ++components;
    std::vector<int> stack = {static_cast<int>(s)};
    seen[s] = 1;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (TopExp_Explorer ex(faces(f + 1), TopAbs_EDGE); ex.More(); ex.Next()) {
        for (const TopoDS_Shape& n : edge_faces.FindFromKey(ex.Current())) {
          const int ni = faces.FindIndex(n) - 1;
          if (ni >= 0 && !seen[ni] && in(p.faces[ni])) {
            seen[ni] = 1;
            stack.push_back(ni);
          }
        }
      }
    }
  }
  return components;
}

// Every plain outer protrusion face lies outside the outer skin (paper 3: protrusions
// reside on the shell). The skin of these parts is convex (a drafted rounded box), so a
// point is outside it iff it is outside a tangent plane: the planes of the plain outer
// wall / bottom faces, or the tangent plane of a corner fillet cylinder in the point's
// direction when that direction is within the fillet's angular range.
void ExpectProtrusionsOutsideSkin(const LabeledPart& p, const std::vector<Face>& faces,
                                  double tol) {
  const TopTools_IndexedMapOfShape face_map = FaceMapOf(p);
  std::vector<const Face*> planes, cylinders;
  for (const Face& f : faces) {
    if (!IsExactly(*f.label, T::kOuterWall) && !IsExactly(*f.label, T::kOuterBottom)) continue;
    if (f.planar() && !f.label->fillet) planes.push_back(&f);
    if (f.g.type == GeomAbs_Cylinder && f.label->fillet) cylinders.push_back(&f);
  }
  ASSERT_FALSE(planes.empty());
  auto outside_cylinder = [&](const Face* c, const gp_Pnt& x) {
    const TopoDS_Face& face = TopoDS::Face(face_map(c->index + 1));
    const BRepAdaptor_Surface surface(face);
    const gp_Cylinder cyl = surface.Cylinder();
    double u, v, u0, u1, v0, v1;
    ElSLib::Parameters(cyl, x, u, v);
    BRepTools::UVBounds(face, u0, u1, v0, v1);
    while (u < u0) u += 2 * M_PI;
    if (u > u1) return false;
    const gp_Lin axis(cyl.Axis());
    return axis.Distance(x) > cyl.Radius() + tol;
  };
  for (const Face& f : faces) {
    if (f.label->fillet || !IsExactly(*f.label, T::kOuterProtrusion)) continue;
    // A point inside the face (the centroid of a strip round a corner is not on it).
    gp_Pnt x;
    double u, v;
    ASSERT_TRUE(BRepClass3d_SolidExplorer::FindAPointInTheFace(
        TopoDS::Face(face_map(f.index + 1)), x, u, v));
    bool outside = false;
    for (const Face* s : planes) {
      if (gp_Vec(s->g.centroid, x).Dot(gp_Vec(s->g.normal)) > tol) outside = true;
    }
    for (const Face* c : cylinders) outside = outside || outside_cylinder(c, x);
    EXPECT_TRUE(outside) << "protrusion face " << f.index << " (" << f.label->origin
                         << ") is not outside the outer skin";
  }
}

// No face of the inner side is ever a protrusion in GEN-B's parts, and outer protrusion
// faces never touch an inner face (they sit on the outside of the shell).
void ExpectOuterSideOnly(const LabeledPart& p) {
  EXPECT_EQ(CountExactly(p, T::kInnerProtrusion), 0);
  for (const GroupLabel& g : p.protrusion_groups) EXPECT_EQ(g.side, Side::kOuter);
  const std::vector<std::set<int>> neighbours = Neighbours(p);
  for (size_t i = 0; i < p.faces.size(); ++i) {
    if (!IsExactly(p.faces[i], T::kOuterProtrusion)) continue;
    for (int j : neighbours[i]) {
      if (SideOf(p.faces[j].accepted[0]) == Side::kInner) {
        ADD_FAILURE() << "outer protrusion face " << i << " touches inner face " << j << " ("
                      << p.faces[j].origin << ")";
      }
    }
  }
}

// The rim of a simple transition: one plain TRANSITION face, planar, facing +Z, on top
// (`pieces` > 1: mounting tabs continue the rim and split it into that many pieces at
// most, all on top).
void ExpectSimpleRimOnTop(const std::vector<Face>& faces, double zmax, double tol,
                          int pieces = 1) {
  int rims = 0;
  for (const Face& f : faces) {
    if (f.label->fillet || !IsExactly(*f.label, T::kTransition)) continue;
    ++rims;
    EXPECT_TRUE(f.facing_up()) << f.index;
    EXPECT_NEAR(f.g.centroid.Z(), zmax, tol) << f.index;
  }
  if (pieces == 1) {
    EXPECT_EQ(rims, 1);
  } else {
    EXPECT_GE(rims, 1);
    EXPECT_LE(rims, pieces);
  }
}

// The shell's own faces (paper 3, Fig. 1) have the orientation their type implies: walls
// upright, outer walls facing away from the part's axis and inner walls towards it,
// bottoms facing down (outer) or up (inner). Outer walls below `inward_below` may face
// the axis (the concave walls of a sunken bottom, Fig. 3c).
void ExpectShellOrientation(const std::vector<Face>& faces, double inward_below) {
  for (const Face& f : faces) {
    if (f.label->fillet || !f.planar() || f.label->accepted.size() != 1) continue;
    const double outward = f.g.normal.X() * f.g.centroid.X() + f.g.normal.Y() * f.g.centroid.Y();
    switch (f.label->accepted[0]) {
      case T::kInnerWall:
        EXPECT_TRUE(f.upright()) << f.index;
        EXPECT_LT(outward, 0) << "inner wall " << f.index << " faces away from the cavity";
        break;
      case T::kOuterWall:
        EXPECT_TRUE(f.upright()) << f.index;
        if (f.g.centroid.Z() >= inward_below) {
          EXPECT_GT(outward, 0) << "outer wall " << f.index << " faces the axis";
        }
        break;
      case T::kInnerBottom: EXPECT_TRUE(f.facing_up()) << f.index; break;
      case T::kOuterBottom: EXPECT_TRUE(f.facing_down()) << f.index; break;
      default: break;
    }
  }
}

class GenBFamilyTest : public ::testing::TestWithParam<std::tuple<std::string, int>> {
 protected:
  const LabeledPart& part() { return PartOf(std::get<0>(GetParam()), std::get<1>(GetParam())); }
};

TEST_P(GenBFamilyTest, WellFormedAndRoundTrips) {
  const LabeledPart& p = part();
  ASSERT_FALSE(p.name.empty()) << "generation failed";
  EXPECT_EQ(p.family, std::get<0>(GetParam()));
  testing::ExpectWellFormed(p);
  testing::ExpectJsonRoundTrip(p);
}

TEST_P(GenBFamilyTest, LabelsMatchTheFamilyGeometry) {
  const LabeledPart& p = part();
  ASSERT_FALSE(p.name.empty()) << "generation failed";
  SCOPED_TRACE(p.name);
  const std::vector<Face> faces = FacesOf(p);
  const Bnd_Box box = BoxOf(p);
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  const double tol = 1e-6 * std::sqrt(box.SquareExtent());
  const std::string& family = p.family;
  // Concave walls of concave_bottom sit below its sunken bottom (at most 10 mm up).
  ExpectShellOrientation(faces, family == "concave_bottom" ? z0 + 10.5 : z0 - 1);
  EXPECT_EQ(CountExactly(p, T::kInnerBottom, /*fillet_only=*/false) -
                CountExactly(p, T::kInnerBottom, /*fillet_only=*/true),
            1)
      << "one plain inner bottom face";
  std::vector<const Face*> plain_transition;
  for (const Face& f : faces) {
    if (!f.label->fillet && IsExactly(*f.label, T::kTransition)) plain_transition.push_back(&f);
  }
  // Whatever the rim, its faces are near the top: the deepest rim feature is 3 mm.
  for (const Face* f : plain_transition) {
    EXPECT_GT(f->g.centroid.Z(), z1 - 3.5) << f->index << " " << f->label->origin;
  }

  if (family == "outer_sparse" || family == "outer_ribs") {
    EXPECT_EQ(p.transition, TransitionType::kSimple);
    EXPECT_EQ(p.outer_bottom, ConcavityType::kNonConcave);
    ExpectSimpleRimOnTop(faces, z1, tol);
    ExpectOuterSideOnly(p);
    ExpectProtrusionsOutsideSkin(p, faces, tol);
    ASSERT_GE(p.protrusion_groups.size(), 1u);
    if (family == "outer_sparse") {
      EXPECT_EQ(p.outer_wall, ConcavityType::kNonConcave);
    } else {
      // 4.4.3.5: concave where two vertical ribs stand side by side on a wall (each rib
      // slab runs across two opposite walls, along X or along Y). One rib: never; four
      // or more: two of them run along one axis.
      std::set<std::string> vertical_ribs;
      for (const FaceLabel& l : p.faces) {
        if (absl::StartsWith(l.origin, "vertical rib ") &&
            !absl::StartsWith(l.origin, "vertical rib envelope")) {
          vertical_ribs.insert(l.origin);
        }
      }
      if (vertical_ribs.size() <= 1) {
        EXPECT_EQ(p.outer_wall, ConcavityType::kNonConcave);
      }
      if (vertical_ribs.size() >= 4) {
        EXPECT_EQ(p.outer_wall, ConcavityType::kConcave);
      }
      // Fig. 3a: the ribs are one continuous network that divides the outer walls.
      EXPECT_EQ(p.protrusion_groups.size(), 1u);
      EXPECT_GE(Components(p, [](const FaceLabel& l) { return IsExactly(l, T::kOuterWall); }), 2)
          << "the ribs should split the outer walls into regions";
    }
  } else if (family == "flange") {
    // Odd variants: mounting tabs (2 or 4) instead of a lip all round; each tab's top
    // continues the rim, each has its own underside.
    const bool tabs = std::get<1>(GetParam()) % 2 == 1;
    EXPECT_EQ(p.transition, TransitionType::kSimple);
    ExpectSimpleRimOnTop(faces, z1, tol, tabs ? 9 : 1);
    EXPECT_TRUE(p.protrusion_groups.empty());
    int undersides = 0;
    for (const Face& f : faces) {
      if (!Accepts(*f.label, T::kFlange)) continue;
      // Fig. 1c: between the outer wall and the rim, i.e. at the top of the part.
      EXPECT_GT(f.g.centroid.Z(), z1 - 5) << f.index;
      if (f.label->fillet) continue;
      EXPECT_TRUE(IsExactly(*f.label, T::kFlange));
      EXPECT_TRUE(f.facing_down() || f.upright()) << f.index << " " << f.label->origin;
      undersides += f.facing_down();
    }
    EXPECT_GE(CountExactly(p, T::kFlange), 1);
    if (tabs) {
      EXPECT_TRUE(undersides == 2 || undersides == 4) << undersides << " tab undersides";
    } else {
      EXPECT_EQ(undersides, 1) << "one underside face below the rim";
    }
    int holes = 0;
    for (const Face& f : faces) {
      if (!IsExactly(*f.label, T::kThroughHole)) continue;
      ++holes;
      EXPECT_EQ(f.g.type, GeomAbs_Cylinder) << f.index;
    }
    EXPECT_EQ(holes % 2, 0);
  } else if (family == "concave_bottom") {
    EXPECT_EQ(p.outer_bottom, ConcavityType::kConcave);
    EXPECT_EQ(p.outer_wall, ConcavityType::kNonConcave);
    ExpectSimpleRimOnTop(faces, z1, tol);
    ExpectOuterSideOnly(p);
    std::vector<const Face*> bottoms;
    for (const Face& f : faces) {
      if (f.label->fillet || !IsExactly(*f.label, T::kOuterBottom)) continue;
      EXPECT_TRUE(f.facing_down()) << f.index;
      bottoms.push_back(&f);
    }
    // Fig. 3c: the foot ring at the bottom and the sunken bottom above it.
    const std::vector<double> levels = Levels(bottoms, 1e-3);
    ASSERT_EQ(levels.size(), 2u);
    EXPECT_NEAR(levels[0], z0, tol);
    const double sunken = levels[1];
    EXPECT_GT(sunken, z0 + 2.9);
    int concave_walls = 0;
    for (const Face& f : faces) {
      if (f.label->fillet || !IsExactly(*f.label, T::kOuterWall) || !f.upright()) continue;
      const double outward = f.g.normal.X() * f.g.centroid.X() + f.g.normal.Y() * f.g.centroid.Y();
      if (outward < 0) {
        ++concave_walls;
        EXPECT_LT(f.g.centroid.Z(), sunken) << "a concave wall lies below the sunken bottom";
      }
    }
    EXPECT_EQ(concave_walls, 4);
    for (const Face& f : faces) {
      if (IsExactly(*f.label, T::kOuterProtrusion) && !f.label->fillet) {
        EXPECT_LT(f.g.centroid.Z(), sunken + tol) << "recess protrusion " << f.index;
        EXPECT_GT(f.g.centroid.Z(), z0) << "recess protrusion " << f.index;
      }
    }
  } else {
    // Rims (Fig. 2b-e): two levels of horizontal transition faces and upright transition
    // faces between them; nothing else is a transition face.
    ASSERT_TRUE(absl::StartsWith(family, "rim_")) << family;
    EXPECT_EQ(p.outer_bottom, ConcavityType::kNonConcave);
    EXPECT_EQ(p.outer_wall, ConcavityType::kNonConcave);
    EXPECT_TRUE(p.protrusion_groups.empty());
    std::vector<const Face*> horizontal, upright;
    for (const Face* f : plain_transition) {
      if (f->facing_up()) {
        horizontal.push_back(f);
      } else if (f->upright()) {
        upright.push_back(f);
      } else {
        ADD_FAILURE() << "rim face " << f->index << " is neither horizontal nor upright";
      }
    }
    const std::vector<double> levels = Levels(horizontal, 1e-3);
    ASSERT_EQ(levels.size(), 2u);
    EXPECT_NEAR(levels[1], z1, tol);
    const std::map<std::string, TransitionType> expected = {
        {"rim_step", TransitionType::kStep},
        {"rim_open_step", TransitionType::kOpenStep},
        {"rim_extruded_ridge", TransitionType::kExtrudedRidge},
        {"rim_depressed_ridge", TransitionType::kDepressedRidge}};
    EXPECT_EQ(p.transition, expected.at(family));
    if (family == "rim_step") {
      EXPECT_GE(upright.size(), 4u) << "the riser runs round the rim";
    } else if (family == "rim_open_step") {
      // 4.2.1: the lower rim (simple transition) meets the inner wall somewhere, and the
      // inner wall also rises to a tongue top: the step is open.
      bool simple_region = false, tongue = false;
      const std::vector<std::set<int>> neighbours = Neighbours(p);
      for (const Face* f : horizontal) {
        for (int w : neighbours[f->index]) {
          if (!IsExactly(p.faces[w], T::kInnerWall)) continue;
          (std::abs(f->g.centroid.Z() - levels[0]) < 1e-3 ? simple_region : tongue) = true;
        }
      }
      EXPECT_TRUE(simple_region);
      EXPECT_TRUE(tongue);
      EXPECT_GE(upright.size(), 3u) << "a riser and two tongue ends at least";
    } else {
      // 4.2.2 / 4.2.3: the ridge (groove) sides are parallel pairs closer than d_w.
      const double d_w = Params{}.ridge_max_width_mm;
      EXPECT_GE(upright.size(), 8u);
      for (const Face* a : upright) {
        double nearest = 1e9;
        for (const Face* b : upright) {
          if (a->g.normal.Dot(b->g.normal) > -0.999) continue;
          nearest = std::min(nearest, std::abs(gp_Vec(a->g.centroid, b->g.centroid)
                                                   .Dot(gp_Vec(a->g.normal))));
        }
        EXPECT_LT(nearest, d_w) << "ridge face " << a->index << " has no partner within d_w";
      }
    }
    // The wall well below the rim is never transition.
    for (const Face& f : faces) {
      if (f.g.centroid.Z() < z1 - 5) {
        EXPECT_FALSE(Accepts(*f.label, T::kTransition)) << f.index << " " << f.label->origin;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllVariants, GenBFamilyTest,
    ::testing::Combine(::testing::ValuesIn(GenBFamilies()), ::testing::Range(0, kVariants)),
    [](const ::testing::TestParamInfo<GenBFamilyTest::ParamType>& info) {
      return std::get<0>(info.param) + "_" + std::to_string(std::get<1>(info.param));
    });

class GenBDeterminismTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GenBDeterminismTest, SameSeedSameBytesOtherVariantOtherPart) {
  const LabeledPart& first = PartOf(GetParam(), 0);
  ASSERT_FALSE(first.name.empty());
  absl::StatusOr<LabeledPart> again = Generate(GetParam(), 0, kSeed);
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_EQ(testing::StepData(again->step), testing::StepData(first.step));
  EXPECT_EQ(LabelsToJson(*again), LabelsToJson(first));
  const LabeledPart& other = PartOf(GetParam(), 1);
  ASSERT_FALSE(other.name.empty());
  EXPECT_NE(testing::StepData(other.step), testing::StepData(first.step));
}

INSTANTIATE_TEST_SUITE_P(AllFamilies, GenBDeterminismTest, ::testing::ValuesIn(GenBFamilies()));

// A recess whose edge chain OCCT cannot blend (seed 24, variant 2: a faulty contour) keeps
// those edges sharp: the variant builds, well formed, its concave walls labeled.
TEST(GenBConcaveBottom, BuildsWhereTheRecessFilletFails) {
  absl::StatusOr<LabeledPart> p = Generate("concave_bottom", 2, 24);
  ASSERT_TRUE(p.ok()) << p.status();
  testing::ExpectWellFormed(*p);
  int concave_walls = 0;
  for (const FaceLabel& label : p->faces) {
    if (absl::StartsWith(label.origin, "concave wall") && !label.fillet) ++concave_walls;
  }
  EXPECT_GE(concave_walls, 4);
}

// rim_open_step is built two ways (families_rim.cc); both must occur, and the lip-feature
// way must give the situation 4.2.1 (b) describes: the inner faces next to the tongue tops
// (G_in) touch no face of the lower rim (G_dtr), while the tongue's outward faces (G_out)
// all do.
TEST(GenBRimOpenStep, BothConstructionsAndTheLipFeatureMatches421b) {
  bool cut_seen = false, lip_seen = false;
  for (int v = 0; v < 8 && !(cut_seen && lip_seen); ++v) {
    const LabeledPart& p = PartOf("rim_open_step", v);
    ASSERT_FALSE(p.name.empty());
    SCOPED_TRACE(p.name);
    bool lip = false;
    for (const FaceLabel& l : p.faces) lip = lip || absl::StartsWith(l.origin, "tongue inner face");
    (lip ? lip_seen : cut_seen) = true;
    if (!lip) continue;
    const std::vector<std::set<int>> neighbours = Neighbours(p);
    auto is = [&](int f, const char* origin_prefix) {
      return !p.faces[f].fillet && absl::StartsWith(p.faces[f].origin, origin_prefix);
    };
    int tops = 0;
    for (size_t top = 0; top < p.faces.size(); ++top) {
      if (!is(top, "tongue top")) continue;
      ++tops;
      for (int n : neighbours[top]) {
        bool touches_lower_rim = false;
        for (int m : neighbours[n]) touches_lower_rim = touches_lower_rim || is(m, "lower rim");
        if (IsExactly(p.faces[n], T::kInnerWall)) {
          EXPECT_FALSE(touches_lower_rim) << "G_in face " << n << " touches G_dtr";
        } else if (is(n, "tongue riser") || is(n, "tongue end")) {
          EXPECT_TRUE(touches_lower_rim) << "G_out face " << n << " does not touch G_dtr";
        }
      }
    }
    EXPECT_GE(tops, 1);
  }
  EXPECT_TRUE(cut_seen);
  EXPECT_TRUE(lip_seen);
}

TEST(GenBFamilies, AreInTheFamilyTable) {
  const std::vector<std::string> names = FamilyNames();
  for (const std::string& f : GenBFamilies()) {
    EXPECT_NE(std::find(names.begin(), names.end(), f), names.end()) << f;
  }
}

}  // namespace
}  // namespace shellseg::gen
