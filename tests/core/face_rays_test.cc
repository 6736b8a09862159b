// FaceRays on a real OCCT solid: a sample ray already cast along another direction of
// the same face (a normal exactly on an axis) is reused, with the answer a fresh cast
// gives; other rays are cast; one sample's ray is cast alone and answers as the face's
// batch does; the majority verdict stops casting once decided and agrees with the share.
#include "core/face_rays.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <map>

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

// A part off the axes, so no ray is a twin of another and every cast is counted.
Built TurnedTray() {
  gp_Trsf turn;
  turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(1, 2, 3)), 0.7);
  return Build(Tray().Moved(TopLoc_Location(turn)));
}

TEST(FaceRaysTest, OneSampleCastsOneRayAndAnswersAsTheBatch) {
  const Built b = TurnedTray();
  ASSERT_NE(b.caster, nullptr);
  const double lift = Params{}.grazing_ray_lift_rel * b.model->Diagonal();
  for (int f = 0; f < b.model->FaceCount(); ++f) {
    const size_t n = b.model->face(f).samples.size();
    if (n < 2) continue;
    for (RayDir d : {RayDir::kNormal, RayDir::kAntiNormal, RayDir::kPosZ, RayDir::kNegX}) {
      const FaceRays lazy(*b.model, *b.caster, lift);
      const RayHit last = lazy.SampleHit(f, d, n - 1);
      EXPECT_EQ(lazy.rays_cast(), 1u) << "face " << f;
      lazy.SampleHit(f, d, n - 1);  // memoised
      EXPECT_EQ(lazy.rays_cast(), 1u) << "face " << f;
      // The face's batch casts only the samples not cast yet, and keeps the first answer.
      const std::vector<RayHit> all = lazy.SampleHits(f, d);
      EXPECT_EQ(lazy.rays_cast(), n) << "face " << f;
      EXPECT_EQ(all[n - 1].face, last.face);
      EXPECT_EQ(all[n - 1].distance, last.distance);
      const FaceRays batch(*b.model, *b.caster, lift);
      ExpectSameHits(all, batch.SampleHits(f, d));
      for (size_t s = 0; s < n; ++s) {
        EXPECT_EQ(lazy.SampleHit(f, d, s).face, all[s].face);
      }
      EXPECT_EQ(lazy.rays_cast(), n);
    }
  }
}

TEST(FaceRaysTest, MajorityVerdictAgreesWithTheShareAndStopsWhenDecided) {
  const Built b = TurnedTray();
  ASSERT_NE(b.caster, nullptr);
  const double lift = Params{}.grazing_ray_lift_rel * b.model->Diagonal();
  int early_yes = 0, early_no = 0, verdicts = 0;
  for (int f = 0; f < b.model->FaceCount(); ++f) {
    const size_t n = b.model->face(f).samples.size();
    for (int di = 0; di < kRayDirCount; ++di) {
      const RayDir d = static_cast<RayDir>(di);
      const FaceRays verdict(*b.model, *b.caster, lift);
      const FaceRays share(*b.model, *b.caster, lift);
      const bool hits = verdict.Hits(f, d);
      EXPECT_EQ(hits, share.HitShare(f, d) > 0.5) << "face " << f << " dir " << di;
      EXPECT_LE(verdict.rays_cast(), n);
      ++verdicts;
      if (verdict.rays_cast() < n) ++(hits ? early_yes : early_no);
    }
  }
  EXPECT_GT(verdicts, 0);
  // Against the normal, a tray's faces meet the opposite skin; along it, most of the
  // outside faces see nothing: both verdicts are reached before the last sample.
  EXPECT_GT(early_yes, 0);
  EXPECT_GT(early_no, 0);
}

// The closest face as a full weighted vote over every sample's hit (what ClosestFace
// answered before it stopped casting once the vote was decided).
int FullVote(const std::vector<RayHit>& hits, const std::vector<FaceSample>& samples,
             double* distance) {
  std::map<int, double> votes;
  for (size_t i = 0; i < hits.size(); ++i) votes[hits[i].face] += samples[i].weight;
  int best = -1;
  double best_w = -1;
  const int primary = hits.empty() ? -1 : hits[0].face;
  for (const auto& [face, w] : votes) {
    if (w > best_w + 1e-12 || (std::abs(w - best_w) <= 1e-12 && face == primary)) {
      best = face;
      best_w = w;
    }
  }
  *distance = std::numeric_limits<double>::infinity();
  for (const RayHit& h : hits) {
    if (h.face == best && best >= 0) {
      *distance = h.distance;
      break;
    }
  }
  return best;
}

TEST(FaceRaysTest, ClosestFaceStopsWhenDecidedAndAnswersAsTheFullVote) {
  for (const bool turned : {false, true}) {
    const Built b = turned ? TurnedTray() : Build(Tray());
    ASSERT_NE(b.caster, nullptr);
    const double lift = Params{}.grazing_ray_lift_rel * b.model->Diagonal();
    size_t cast = 0, full = 0;
    for (int f = 0; f < b.model->FaceCount(); ++f) {
      const std::vector<FaceSample>& samples = b.model->face(f).samples;
      for (int di = 0; di < kRayDirCount; ++di) {
        const RayDir d = static_cast<RayDir>(di);
        const FaceRays lazy(*b.model, *b.caster, lift);
        double lazy_distance = 0;
        const int lazy_face = lazy.ClosestFace(f, d, &lazy_distance);
        cast += lazy.rays_cast();
        const FaceRays all(*b.model, *b.caster, lift);
        double want_distance = 0;
        const int want_face = FullVote(all.SampleHits(f, d), samples, &want_distance);
        full += all.rays_cast();
        EXPECT_EQ(lazy_face, want_face) << "face " << f << " dir " << di;
        EXPECT_EQ(lazy_distance, want_distance) << "face " << f << " dir " << di;
        // Asked again after every ray is cast: the same answer.
        lazy.SampleHits(f, d);
        double again = 0;
        EXPECT_EQ(lazy.ClosestFace(f, d, &again), want_face);
        EXPECT_EQ(again, want_distance);
      }
    }
    // The tray's faces mostly see one face per direction: most votes end early.
    EXPECT_LT(cast, full) << (turned ? "turned" : "on the axes");
  }
}

// The narrow-gap check's tilted pairs (4.1.1): the answer of the four rays cast directly
// (either plane, both of its rays meeting the part), and asked again, no ray cast.
TEST(FaceRaysTest, TiltedPairsAreCastOnceAndAnswerAsTheRays) {
  const Built b = Build(Tray());
  ASSERT_NE(b.caster, nullptr);
  const double lift = Params{}.grazing_ray_lift_rel * b.model->Diagonal();
  const double tilt = Params{}.gap_tilt_deg * M_PI / 180.0;
  const FaceRays rays(*b.model, *b.caster, lift);
  int yes = 0, no = 0;
  for (int f = 0; f < b.model->FaceCount(); ++f) {
    const std::vector<FaceSample>& samples = b.model->face(f).samples;
    for (size_t s = 0; s < samples.size(); ++s) {
      for (RayDir d : {RayDir::kNormal, ClosestAxis(samples[s].normal), RayDir::kPosX}) {
        const Vec3 dir = d == RayDir::kNormal ? samples[s].normal : AxisVector(d);
        Vec3 across = dir.Cross(Vec3{0, 0, 1});
        if (across.Norm() < 1e-6) across = dir.Cross(Vec3{1, 0, 0});
        across = across.Normalized();
        const Vec3 along = across.Cross(dir).Normalized();
        const Vec3& p = samples[s].point;
        const double c = std::cos(tilt), sn = std::sin(tilt);
        bool want = false;
        for (const Vec3& axis : {across, along}) {
          want = want || (rays.Cast(p, dir * c + axis * sn, f).hit() &&
                          rays.Cast(p, dir * c - axis * sn, f).hit());
        }
        const bool got = rays.TiltedPairsHit(f, d, s, tilt);
        EXPECT_EQ(got, want) << "face " << f << " sample " << s;
        const size_t cast = rays.rays_cast();
        EXPECT_EQ(rays.TiltedPairsHit(f, d, s, tilt), got);
        EXPECT_EQ(rays.rays_cast(), cast) << "face " << f << " sample " << s;
        ++(got ? yes : no);
      }
    }
  }
  // Inside the tray the walls see the opposite wall either way; up and out, rays escape.
  EXPECT_GT(yes, 0);
  EXPECT_GT(no, 0);
}

}  // namespace
}  // namespace shellseg
