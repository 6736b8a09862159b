// FaceRays on a real OCCT solid: a sample ray already cast along another direction of
// the same face (a normal exactly on an axis) is reused, with the answer a fresh cast
// gives; other rays are cast.
#include "core/face_rays.h"

#include <cstring>

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <gp_Ax1.hxx>
#include <gp_Trsf.hxx>

#include "core/model.h"
#include "core/params.h"
#include "core/ray_caster.h"
#include "gtest/gtest.h"

namespace shellseg {
namespace {

struct Built {
  std::unique_ptr<Model> model;
  std::unique_ptr<RayCaster> caster;
};

Built Build(const TopoDS_Shape& shape) {
  Built b;
  auto model = Model::Build(shape, Params{});
  EXPECT_TRUE(model.ok()) << model.status();
  if (!model.ok()) return b;
  b.model = std::move(*model);
  auto caster = RayCaster::Build(*b.model);
  EXPECT_TRUE(caster.ok()) << caster.status();
  if (caster.ok()) b.caster = std::move(*caster);
  return b;
}

// An open box (a tray): its floor's normals are exactly +Z or -Z.
TopoDS_Shape Tray() {
  const TopoDS_Shape block = BRepPrimAPI_MakeBox(60, 40, 20).Shape();
  const TopoDS_Shape cavity = BRepPrimAPI_MakeBox(gp_Pnt(3, 3, 3), 54, 34, 20).Shape();
  return BRepAlgoAPI_Cut(block, cavity).Shape();
}

void ExpectSameHits(const std::vector<RayHit>& a, const std::vector<RayHit>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].face, b[i].face) << "sample " << i;
    EXPECT_EQ(a[i].distance, b[i].distance) << "sample " << i;
  }
}

TEST(FaceRaysTest, AxisRayOfANormalOnTheAxisIsReused) {
  const Built b = Build(Tray());
  ASSERT_NE(b.caster, nullptr);
  const double lift = Params{}.grazing_ray_lift_rel * b.model->Diagonal();
  int reused_faces = 0;
  for (int f = 0; f < b.model->FaceCount(); ++f) {
    const std::vector<FaceSample>& samples = b.model->face(f).samples;
    if (samples.empty()) continue;
    const RayDir axis = ClosestAxis(samples[0].normal);
    // Reused only where every sample's normal is the axis vector bit for bit.
    bool exact = true;
    const Vec3 a = AxisVector(axis);
    for (const FaceSample& s : samples) {
      exact = exact && std::memcmp(&s.normal, &a, sizeof a) == 0;
    }
    const FaceRays both(*b.model, *b.caster, lift);
    const std::vector<RayHit> along_normal = both.SampleHits(f, RayDir::kNormal);
    const size_t after_normal = both.rays_cast();
    EXPECT_EQ(after_normal, samples.size());
    const std::vector<RayHit>& along_axis = both.SampleHits(f, axis);
    // A fresh FaceRays casting the axis rays itself answers the same.
    const FaceRays fresh(*b.model, *b.caster, lift);
    ExpectSameHits(along_axis, fresh.SampleHits(f, axis));
    if (exact) {
      ExpectSameHits(along_axis, along_normal);
      EXPECT_EQ(both.rays_cast(), after_normal) << "face " << f;
      ++reused_faces;
    }
  }
  // The tray's floors, rim and outer bottom face +Z or -Z with +0 components.
  EXPECT_GT(reused_faces, 0);
}

TEST(FaceRaysTest, RaysOfATurnedPartAreCast) {
  // Turned off the axes, no normal is an axis: every query casts its rays.
  gp_Trsf turn;
  turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(1, 2, 3)), 0.7);
  const Built b = Build(Tray().Moved(TopLoc_Location(turn)));
  ASSERT_NE(b.caster, nullptr);
  const FaceRays rays(*b.model, *b.caster, Params{}.grazing_ray_lift_rel * b.model->Diagonal());
  size_t expected = 0;
  for (int f = 0; f < b.model->FaceCount(); ++f) {
    const size_t n = b.model->face(f).samples.size();
    rays.SampleHits(f, RayDir::kNormal);
    rays.SampleHits(f, ClosestAxis(b.model->face(f).primary.normal));
    rays.SampleHits(f, RayDir::kNormal);  // memoised: no new rays
    expected += 2 * n;
  }
  EXPECT_EQ(rays.rays_cast(), expected);
}

}  // namespace
}  // namespace shellseg
