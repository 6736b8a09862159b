// The labeled-shape framework: fillet priority rules, history-carried roles through
// booleans / fillets / shelling, and the STEP round-trip finishing step.
#include "tests/gen/labeled_shape.h"

#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <gp_Ax2.hxx>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace shellseg::gen {
namespace {

using ::testing::ElementsAre;
using T = FaceType;

std::vector<FaceType> Blend(std::vector<FaceType> a, std::vector<FaceType> b) {
  absl::StatusOr<FaceRole> r = BlendRoles(RoleSet(a, "a"), RoleSet(b, "b"));
  EXPECT_TRUE(r.ok()) << r.status();
  return r.ok() ? r->accepted : std::vector<FaceType>{};
}

TEST(BlendRolesTest, InnerPriorityIsProtrusionThenBottomThenWall) {
  // Paper 4.3 intro.
  EXPECT_THAT(Blend({T::kInnerWall}, {T::kInnerBottom}), ElementsAre(T::kInnerBottom));
  EXPECT_THAT(Blend({T::kInnerProtrusion}, {T::kInnerBottom}),
              ElementsAre(T::kInnerProtrusion));
  EXPECT_THAT(Blend({T::kInnerWall}, {T::kInnerProtrusion}), ElementsAre(T::kInnerProtrusion));
  EXPECT_THAT(Blend({T::kInnerWall}, {T::kInnerWall}), ElementsAre(T::kInnerWall));
  EXPECT_THAT(Blend({T::kInnerStepWall}, {T::kInnerBottom}), ElementsAre(T::kInnerBottom));
}

TEST(BlendRolesTest, TransitionFilletsAreTransition) {
  // Paper 4.2.4.
  EXPECT_THAT(Blend({T::kTransition}, {T::kOuterWall}), ElementsAre(T::kTransition));
  EXPECT_THAT(Blend({T::kTransition}, {T::kInnerWall}), ElementsAre(T::kTransition));
}

TEST(BlendRolesTest, OuterRules) {
  EXPECT_THAT(Blend({T::kOuterWall}, {T::kOuterBottom}),
              ElementsAre(T::kOuterWall, T::kOuterBottom));
  // Paper 4.4.5 (5).
  EXPECT_THAT(Blend({T::kOuterProtrusion}, {T::kOuterWall}), ElementsAre(T::kOuterProtrusion));
  // Sets combine member-wise: a corner patch of wall/wall and wall/bottom fillets.
  EXPECT_THAT(Blend({T::kOuterWall, T::kOuterBottom}, {T::kOuterWall}),
              ElementsAre(T::kOuterWall, T::kOuterBottom));
}

TEST(BlendRolesTest, InnerWithOuterIsAnError) {
  EXPECT_FALSE(BlendRoles(Role(T::kInnerWall, "a"), Role(T::kOuterWall, "b")).ok());
}

TEST(InnerTwinRoleTest, MapsOuterSkinToInnerSkin) {
  EXPECT_THAT(InnerTwinRole(Role(T::kOuterWall, "w"))->accepted, ElementsAre(T::kInnerWall));
  EXPECT_THAT(InnerTwinRole(Role(T::kOuterBottom, "b"))->accepted,
              ElementsAre(T::kInnerBottom));
  // The twin of a wall/bottom fillet is an inner wall/bottom fillet: bottom (4.3).
  EXPECT_THAT(InnerTwinRole(RoleSet({T::kOuterWall, T::kOuterBottom}, "f", true))->accepted,
              ElementsAre(T::kInnerBottom));
  EXPECT_FALSE(InnerTwinRole(Role(T::kFlange, "fl")).ok());
}

LabeledShape LabeledBox(double dx, double dy, double dz, FaceType type) {
  absl::StatusOr<LabeledShape> s =
      LabelAll(BRepPrimAPI_MakeBox(gp_Pnt(-dx / 2, -dy / 2, 0), dx, dy, dz).Shape(),
               Role(type, "box"));
  EXPECT_TRUE(s.ok()) << s.status();
  return *s;
}

TEST(LabeledShapeTest, CutCarriesToolRolesToHoleFaces) {
  LabeledShape plate = LabeledBox(40, 30, 4, T::kInnerBottom);
  absl::StatusOr<LabeledShape> pin = LabelAll(
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -1), gp_Dir(0, 0, 1)), 3, 6).Shape(),
      Role(T::kThroughHole, "hole"));
  ASSERT_TRUE(pin.ok());
  absl::StatusOr<LabeledShape> cut = Cut(plate, *pin);
  ASSERT_TRUE(cut.ok()) << cut.status();
  EXPECT_EQ(cut->Faces().size(), 7u);  // 6 box faces + the hole's cylinder
  EXPECT_EQ(cut->FacesWith(T::kThroughHole).size(), 1u);
  EXPECT_EQ(cut->FacesWith(T::kInnerBottom).size(), 6u);
}

TEST(LabeledShapeTest, FuseKeepsBothOperandsRoles) {
  LabeledShape base = LabeledBox(40, 30, 4, T::kInnerBottom);
  absl::StatusOr<LabeledShape> boss = LabelAll(
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 2), gp_Dir(0, 0, 1)), 3, 8).Shape(),
      Role(T::kInnerProtrusion, "boss"));
  ASSERT_TRUE(boss.ok());
  absl::StatusOr<LabeledShape> fused = Fuse(base, *boss);
  ASSERT_TRUE(fused.ok()) << fused.status();
  // The boss's side and top survive; its bottom disc is inside the base.
  EXPECT_EQ(fused->FacesWith(T::kInnerProtrusion).size(), 2u);
  EXPECT_EQ(fused->FacesWith(T::kInnerBottom).size(), 6u);
}

TEST(LabeledShapeTest, FilletRolesComeFromTheBlendedFaces) {
  absl::StatusOr<LabeledShape> box = [] {
    BRepPrimAPI_MakeBox make(gp_Pnt(-20, -15, 0), 40, 30, 10);
    make.Build();
    const TopoDS_Face bottom = make.BottomFace();
    return LabelShape(make.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
      return f.IsSame(bottom) ? Role(T::kOuterBottom, "bottom") : Role(T::kOuterWall, "side");
    });
  }();
  ASSERT_TRUE(box.ok());
  std::vector<FilletEdge> edges;
  for (const TopoDS_Edge& e : EdgesBetween(*box, T::kOuterWall, T::kOuterBottom)) {
    edges.push_back({e, 2.0});
  }
  ASSERT_EQ(edges.size(), 4u);
  absl::StatusOr<LabeledShape> filleted = FilletEdges(*box, edges);
  ASSERT_TRUE(filleted.ok()) << filleted.status();
  int fillets = 0;
  for (const TopoDS_Face& f : filleted->Faces()) {
    const FaceRole* r = filleted->RoleOf(f);
    ASSERT_NE(r, nullptr);
    if (r->fillet) {
      ++fillets;
      EXPECT_THAT(r->accepted, ElementsAre(T::kOuterWall, T::kOuterBottom));
    }
  }
  EXPECT_EQ(fillets, 4);
}

TEST(LabeledShapeTest, ThickSolidLabelsSkinTwinsAndRim) {
  BRepPrimAPI_MakeBox make(gp_Pnt(-20, -15, 0), 40, 30, 10);
  make.Build();
  const TopoDS_Face top = make.TopFace(), bottom = make.BottomFace();
  absl::StatusOr<LabeledShape> box =
      LabelShape(make.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
        if (f.IsSame(top)) return Role(T::kTransition, "cap");
        return f.IsSame(bottom) ? Role(T::kOuterBottom, "bottom") : Role(T::kOuterWall, "side");
      });
  ASSERT_TRUE(box.ok());
  absl::StatusOr<LabeledShape> shell = ThickSolid(*box, {top}, -1.5, InnerTwinRole, SimpleRimRole);
  ASSERT_TRUE(shell.ok()) << shell.status();
  EXPECT_EQ(shell->Faces().size(), 11u);
  EXPECT_EQ(shell->FacesWith(T::kTransition).size(), 1u);
  EXPECT_EQ(shell->FacesWith(T::kInnerWall).size(), 4u);
  EXPECT_EQ(shell->FacesWith(T::kInnerBottom).size(), 1u);
  EXPECT_EQ(shell->FacesWith(T::kOuterWall).size(), 4u);
  EXPECT_EQ(shell->FacesWith(T::kOuterBottom).size(), 1u);

  absl::StatusOr<LabeledPart> part = FinishPart("unit_box", 0, 7, *shell, PartTypes{});
  ASSERT_TRUE(part.ok()) << part.status();
  EXPECT_EQ(part->name, "unit_box-0");
  EXPECT_EQ(part->faces.size(), 11u);
  EXPECT_EQ(part->part.face_count, 11);
  EXPECT_TRUE(part->protrusion_groups.empty());
}

TEST(LabeledShapeTest, FinishPartRejectsAnUnlabeledFace) {
  LabeledShape s = LabeledBox(10, 10, 10, T::kOuterWall);
  s.roles.erase(s.Faces().front());
  absl::StatusOr<LabeledPart> part = FinishPart("broken", 0, 1, s, PartTypes{});
  ASSERT_FALSE(part.ok());
  EXPECT_THAT(std::string(part.status().message()), ::testing::HasSubstr("without a role"));
}

TEST(LabeledShapeTest, FinishPartRejectsTwoSolids) {
  LabeledShape a = LabeledBox(10, 10, 10, T::kOuterWall);
  absl::StatusOr<LabeledShape> b =
      Transform(a, [] {
        gp_Trsf t;
        t.SetTranslation(gp_Vec(50, 0, 0));
        return t;
      }());
  ASSERT_TRUE(b.ok());
  absl::StatusOr<LabeledShape> both = Fuse(a, *b);
  ASSERT_TRUE(both.ok()) << both.status();
  EXPECT_FALSE(FinishPart("two", 0, 1, *both, PartTypes{}).ok());
}

TEST(ProtrusionGroupsTest, GroupsAreEdgeConnectedProtrusionFaces) {
  // Two bosses on a plate: two INNER groups of two faces each.
  LabeledShape plate = LabeledBox(60, 30, 4, T::kInnerBottom);
  absl::StatusOr<LabeledShape> s = plate;
  for (double x : {-15.0, 15.0}) {
    absl::StatusOr<LabeledShape> boss = LabelAll(
        BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, 0, 2), gp_Dir(0, 0, 1)), 3, 8).Shape(),
        Role(T::kInnerProtrusion, "boss"));
    ASSERT_TRUE(boss.ok());
    s = Fuse(*s, *boss);
    ASSERT_TRUE(s.ok()) << s.status();
  }
  absl::StatusOr<LabeledPart> part = FinishPart("bosses", 0, 1, *s, PartTypes{});
  ASSERT_TRUE(part.ok()) << part.status();
  ASSERT_EQ(part->protrusion_groups.size(), 2u);
  for (const GroupLabel& g : part->protrusion_groups) {
    EXPECT_EQ(g.side, Side::kInner);
    EXPECT_EQ(g.faces.size(), 2u);
  }
}

TEST(RngTest, DeterministicPerFamilyVariantSeed) {
  Rng a("open_box", 3, 42), b("open_box", 3, 42), c("open_box", 4, 42), d("ribs", 3, 42);
  const double va = a.Uniform(0, 1);
  EXPECT_EQ(va, b.Uniform(0, 1));
  EXPECT_NE(va, c.Uniform(0, 1));
  EXPECT_NE(va, d.Uniform(0, 1));
  for (int i = 0; i < 1000; ++i) {
    const int k = a.UniformInt(2, 5);
    EXPECT_GE(k, 2);
    EXPECT_LE(k, 5);
    const double u = a.Uniform(-1, 3);
    EXPECT_GE(u, -1);
    EXPECT_LT(u, 3);
  }
}

}  // namespace
}  // namespace shellseg::gen
