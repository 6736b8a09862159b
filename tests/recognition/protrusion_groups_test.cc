// Protrusion groups on their own (core/protrusion_groups.h): the groups built from the
// stages' face types against the generator's labelled groups, their invariants, and
// exact groups and contours on hand-built parts.
#include "core/protrusion_groups.h"

#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/recognition.h"
#include "gtest/gtest.h"
#include "tests/recognition/stage_fixture.h"

namespace shellseg {
namespace {

using stage_test::PartSpec;
using stage_test::StagedPart;

FaceType ProtrusionOf(Side side) {
  return side == Side::kInner ? FaceType::kInnerProtrusion : FaceType::kOuterProtrusion;
}

// The invariants of every grouping: ids are positions; a group holds only protrusion
// faces of its side; groups are disjoint; every protrusion face is in a group; each
// group is connected; contour edges join a group face to a face that is neither in the
// group nor a through-hole face; the box holds every face's box.
void ExpectGroupInvariants(const Model& m, const std::vector<FaceType>& types,
                           const std::vector<ProtrusionGroup>& groups) {
  std::vector<int> group_of(m.FaceCount(), -1);
  for (size_t i = 0; i < groups.size(); ++i) {
    const ProtrusionGroup& g = groups[i];
    EXPECT_EQ(g.id, static_cast<int>(i));
    ASSERT_FALSE(g.faces.empty()) << "group " << g.id;
    for (int f : g.faces) {
      EXPECT_EQ(types[f], ProtrusionOf(g.side)) << "group " << g.id << " face " << f;
      EXPECT_EQ(group_of[f], -1) << "face " << f << " in groups " << group_of[f] << " and " << g.id;
      group_of[f] = g.id;
      const Box3& b = m.face(f).box;
      EXPECT_TRUE(g.box.min.x <= b.min.x && g.box.min.y <= b.min.y && g.box.min.z <= b.min.z &&
                  g.box.max.x >= b.max.x && g.box.max.y >= b.max.y && g.box.max.z >= b.max.z)
          << "group " << g.id << " box misses face " << f;
    }
    // Connected: every face reached from the first across edges inside the group.
    std::set<int> members(g.faces.begin(), g.faces.end()), reached = {g.faces[0]};
    std::vector<int> stack = {g.faces[0]};
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int a : m.face(f).adjacent) {
        if (members.count(a) && reached.insert(a).second) stack.push_back(a);
      }
    }
    EXPECT_EQ(reached, members) << "group " << g.id << " is not connected";
    for (int e : g.contour_edges) {
      const EdgeInfo& ei = m.edge(e);
      ASSERT_GE(ei.face1, 0) << "contour edge " << e;
      const bool in0 = members.count(ei.face0) > 0, in1 = members.count(ei.face1) > 0;
      EXPECT_NE(in0, in1) << "contour edge " << e << " of group " << g.id;
      const int outside = in0 ? ei.face1 : ei.face0;
      EXPECT_NE(types[outside], FaceType::kThroughHole) << "contour edge " << e;
    }
  }
  for (int f = 0; f < m.FaceCount(); ++f) {
    if (types[f] == FaceType::kInnerProtrusion || types[f] == FaceType::kOuterProtrusion) {
      EXPECT_GE(group_of[f], 0) << "protrusion face " << f << " in no group";
    }
  }
}

// Groups as (side, face set), for comparing with the labels.
std::set<std::pair<Side, std::vector<int>>> AsSets(const std::vector<ProtrusionGroup>& groups) {
  std::set<std::pair<Side, std::vector<int>>> sets;
  for (const ProtrusionGroup& g : groups) sets.insert({g.side, g.faces});
  return sets;
}
std::set<std::pair<Side, std::vector<int>>> AsSets(const std::vector<gen::GroupLabel>& groups) {
  std::set<std::pair<Side, std::vector<int>>> sets;
  for (const gen::GroupLabel& g : groups) sets.insert({g.side, g.faces});
  return sets;
}

std::string Show(const std::set<std::pair<Side, std::vector<int>>>& sets) {
  std::string s;
  for (const auto& [side, faces] : sets) {
    absl::StrAppend(&s, "\n  ", std::string(SideName(side)), ":");
    for (int f : faces) absl::StrAppend(&s, " ", f);
  }
  return s;
}

struct GroupCase {
  PartSpec part;
  Side side;       // the side whose protrusions the part is for
  int min_groups;  // labelled groups on that side, at least
};
void PrintTo(const GroupCase& c, std::ostream* os) { *os << SpecName(c.part); }

class ProtrusionGroupsOnGeneratedPart : public ::testing::TestWithParam<GroupCase> {};

TEST_P(ProtrusionGroupsOnGeneratedPart, GroupsEqualLabelledGroups) {
  const PartSpec& spec = GetParam().part;
  auto staged = stage_test::RunGenerated(spec.family, spec.variant, spec.seed);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const std::vector<FaceType> types = s.CombinedTypes();
  const std::vector<ProtrusionGroup> groups = GroupProtrusions(*s.model, types);
  ExpectGroupInvariants(*s.model, types, groups);
  int on_side = 0;
  for (const gen::GroupLabel& g : s.labeled.protrusion_groups) {
    on_side += g.side == GetParam().side ? 1 : 0;
  }
  ASSERT_GE(on_side, GetParam().min_groups)
      << s.labeled.name << ": the part was meant to have protrusions on the "
      << SideName(GetParam().side) << " side";
  const auto got = AsSets(groups), want = AsSets(s.labeled.protrusion_groups);
  EXPECT_EQ(got, want) << s.labeled.name << "\ngot:" << Show(got) << "\nwant:" << Show(want);
  // Each group's contour is where it stands on the shell: never empty.
  for (const ProtrusionGroup& g : groups) {
    EXPECT_FALSE(g.contour_edges.empty()) << s.labeled.name << " group " << g.id;
  }
}

INSTANTIATE_TEST_SUITE_P(Parts, ProtrusionGroupsOnGeneratedPart,
                         ::testing::Values(GroupCase{{"ribs_bosses", 0, 1}, Side::kInner, 2},
                                           GroupCase{{"outer_ribs", 0, 1}, Side::kOuter, 1},
                                           GroupCase{{"outer_sparse", 0, 1}, Side::kOuter, 2}),
                         [](const ::testing::TestParamInfo<GroupCase>& info) {
                           return SpecName(info.param.part);
                         });

// Two ribs on the floor of the hand-built box shell, one of them with a boss at its end
// (touching it), the other apart: two inner groups, the rib-and-boss group one group,
// each standing on the floor along its base edges.
TEST(ProtrusionGroupsOnBoxShell, TwoRibsOneWithABoss) {
  const stage_test::BoxShellDims dims;
  const double t = dims.thickness, h = 10;
  const TopoDS_Shape rib_a =
      BRepPrimAPI_MakeBox(gp_Pnt(-30, -1, t - 0.5), gp_Pnt(-5, 1, t + h)).Shape();
  const TopoDS_Shape rib_b =
      BRepPrimAPI_MakeBox(gp_Pnt(5, -1, t - 0.5), gp_Pnt(30, 1, t + h)).Shape();
  const TopoDS_Shape boss = stage_test::VerticalCylinder(30, 0, 3, t - 0.5, h + 0.5);
  TopoDS_Shape part = BRepAlgoAPI_Fuse(stage_test::BoxShell(dims), rib_a).Shape();
  part = BRepAlgoAPI_Fuse(part, rib_b).Shape();
  part = BRepAlgoAPI_Fuse(part, boss).Shape();
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const std::vector<FaceType> types = s.CombinedTypes();
  const std::vector<ProtrusionGroup> groups = GroupProtrusions(*s.model, types);
  ExpectGroupInvariants(*s.model, types, groups);
  ASSERT_EQ(groups.size(), 2u);
  // Which faces stand on the floor, by where they lie (the construction).
  std::map<int, int> expected_group_of;  // face -> 0 (rib a) or 1 (rib b + boss)
  for (int f = 0; f < s.FaceCount(); ++f) {
    const Box3& b = s.model->face(f).box;
    if (b.min.z < t - 1e-6) continue;  // the shell's own faces reach below the floor
    if (b.max.x < -5 + 1e-6 && b.min.x > -30 - 1e-6 && std::abs(b.min.y) < 1 + 1e-6) {
      expected_group_of[f] = 0;
    } else if (b.min.x > 5 - 1e-6 && b.max.x < 33 + 1e-6 && std::abs(b.min.y) < 3 + 1e-6) {
      expected_group_of[f] = 1;
    }
  }
  std::vector<std::vector<int>> expected(2);
  for (const auto& [f, g] : expected_group_of) expected[g].push_back(f);
  EXPECT_EQ(expected[0].size(), 5u);  // top and four sides
  EXPECT_EQ(AsSets(groups), (std::set<std::pair<Side, std::vector<int>>>{
                                {Side::kInner, expected[0]}, {Side::kInner, expected[1]}}));
  for (const ProtrusionGroup& g : groups) {
    EXPECT_EQ(g.side, Side::kInner);
    // The base edges lie on the floor and are the whole contour.
    ASSERT_FALSE(g.contour_edges.empty());
    for (int e : g.contour_edges) {
      EXPECT_NEAR(s.model->edge(e).midpoint.z, t, 1e-6) << "group " << g.id << " edge " << e;
    }
    EXPECT_NEAR(g.box.max.z, t + h, 1e-3);
  }
}

// GroupProtrusions alone, on types given by hand: two adjacent outer walls of the box
// shell marked OUTER_PROTRUSION make one outer group, and a face marked THROUGH_HOLE
// next to it is left out of its contour.
TEST(ProtrusionGroupsOnBoxShell, GivenTypesGroupAcrossSharedEdges) {
  const stage_test::BoxShellDims dims;
  auto staged = stage_test::RunStages(stage_test::BoxShell(dims));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const Model& m = *(*staged)->model;
  std::vector<FaceType> types(m.FaceCount());
  int wall_x = -1, wall_y = -1, bottom = -1;
  for (int f = 0; f < m.FaceCount(); ++f) {
    const std::optional<FaceType> type = stage_test::BoxShellFaceType(m, f, dims);
    ASSERT_TRUE(type.has_value()) << "face " << f;
    types[f] = *type;
    const Vec3& n = m.face(f).primary.normal;
    if (*type == FaceType::kOuterWall && n.x > 0.5) wall_x = f;
    if (*type == FaceType::kOuterWall && n.y > 0.5) wall_y = f;
    if (*type == FaceType::kOuterBottom) bottom = f;
  }
  ASSERT_GE(wall_x, 0);
  ASSERT_GE(wall_y, 0);
  ASSERT_GE(bottom, 0);
  types[wall_x] = types[wall_y] = FaceType::kOuterProtrusion;
  types[bottom] = FaceType::kThroughHole;
  const std::vector<ProtrusionGroup> groups = GroupProtrusions(m, types);
  ExpectGroupInvariants(m, types, groups);
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].side, Side::kOuter);
  EXPECT_EQ(groups[0].faces,
            (std::vector<int>{std::min(wall_x, wall_y), std::max(wall_x, wall_y)}));
  // Contour: each wall meets the rim and one other outer wall (2 + 2 edges); the edges
  // to the "hole" bottom and the edge between the two walls are not on it.
  EXPECT_EQ(groups[0].contour_edges.size(), 4u);
}

// The fixture's CombinedTypes() and the groups built from them are what Recognize()
// reports for the same part (so the generated-part tests above test the real thing).
TEST(ProtrusionGroupsOnBoxShell, FixtureAgreesWithRecognize) {
  const stage_test::BoxShellDims dims;
  const TopoDS_Shape rib =
      BRepPrimAPI_MakeBox(gp_Pnt(-20, -1, dims.thickness - 0.5), gp_Pnt(20, 1, 12)).Shape();
  const TopoDS_Shape part = BRepAlgoAPI_Fuse(stage_test::BoxShell(dims), rib).Shape();
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  Part p;
  p.shape = part;
  auto recognized = Recognize(p, Params{});
  ASSERT_TRUE(recognized.ok()) << recognized.status();
  const std::vector<FaceType> types = (*staged)->CombinedTypes();
  ASSERT_EQ(recognized->faces.size(), types.size());
  for (size_t f = 0; f < types.size(); ++f) {
    EXPECT_EQ(recognized->faces[f].type, types[f]) << "face " << f;
  }
  EXPECT_EQ(recognized->transition, (*staged)->PartTransition());
  EXPECT_EQ(AsSets(recognized->protrusion_groups),
            AsSets(GroupProtrusions(*(*staged)->model, types)));
  EXPECT_EQ(recognized->protrusion_groups.size(), 1u);
}

}  // namespace
}  // namespace shellseg
