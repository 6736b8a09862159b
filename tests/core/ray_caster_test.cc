// RayCaster on real OCCT solids: known answers on primitives, agreement with OCCT's
// exact-geometry IntCurvesFace_ShapeIntersector on random rays (primitives and two
// real parts of the corpus), batch == single, concurrent queries, bad input.
#include "core/ray_caster.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <xmmintrin.h>
#endif

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <Bnd_Box.hxx>
#include <Poly_Triangulation.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepOffsetAPI_MakeThickSolid.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <GeomLProp_SLProps.hxx>
#include <Geom_Surface.hxx>
#include <IntCurvesFace_ShapeIntersector.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Ax2.hxx>
#include <gp_Lin.hxx>
#include <gp_Pln.hxx>

#include "core/model.h"
#include "core/params.h"
#include "core/step_loader.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace shellseg {
namespace {

using ::testing::SizeIs;

// ---------------------------------------------------------------------------------
// Test solids (mm). Box: [0,100]x[0,80]x[0,60].

constexpr double kBoxX = 100, kBoxY = 80, kBoxZ = 60;

TopoDS_Shape MakeBox() { return BRepPrimAPI_MakeBox(kBoxX, kBoxY, kBoxZ).Shape(); }

// Box with a 60x40x30 pocket open at the top: x in [20,80], y in [20,60], z in [30,60].
TopoDS_Shape MakePocketBox() {
  const TopoDS_Shape pocket = BRepPrimAPI_MakeBox(gp_Pnt(20, 20, 30), 60, 40, 40).Shape();
  return BRepAlgoAPI_Cut(MakeBox(), pocket).Shape();
}

// Tube along Z: outer radius 30, coaxial hole radius 12, height 40.
constexpr double kTubeOuter = 30, kTubeInner = 12, kTubeHeight = 40;
TopoDS_Shape MakeTube() {
  const TopoDS_Shape outer = BRepPrimAPI_MakeCylinder(kTubeOuter, kTubeHeight).Shape();
  const TopoDS_Shape hole =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -1), gp_Dir(0, 0, 1)), kTubeInner,
                               kTubeHeight + 2)
          .Shape();
  return BRepAlgoAPI_Cut(outer, hole).Shape();
}

// The box shelled inwards with its top face removed: an open box, walls 2 mm thick.
constexpr double kShellWall = 2;
TopoDS_Shape MakeShelledBox() {
  const TopoDS_Shape box = MakeBox();
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(box, TopAbs_FACE, faces);
  TopTools_ListOfShape removed;
  for (int i = 1; i <= faces.Extent(); ++i) {
    const TopoDS_Face& face = TopoDS::Face(faces(i));
    // The top face is the one whose vertices all have z == kBoxZ.
    bool top = true;
    for (TopExp_Explorer v(face, TopAbs_VERTEX); v.More(); v.Next()) {
      top = top && std::abs(BRep_Tool::Pnt(TopoDS::Vertex(v.Current())).Z() - kBoxZ) < 1e-9;
    }
    if (top) removed.Append(face);
  }
  BRepOffsetAPI_MakeThickSolid shell;
  shell.MakeThickSolidByJoin(box, removed, -kShellWall, 1e-4);
  return shell.Shape();
}

constexpr double kSphereRadius = 40;
TopoDS_Shape MakeSphere() { return BRepPrimAPI_MakeSphere(kSphereRadius).Shape(); }

// ---------------------------------------------------------------------------------

struct Built {
  std::unique_ptr<Model> model;
  std::unique_ptr<RayCaster> caster;
};

// Model::Build then RayCaster::Build; on failure records it and returns nulls.
Built BuildAll(const TopoDS_Shape& shape) {
  Built built;
  absl::StatusOr<std::unique_ptr<Model>> model = Model::Build(shape, Params{});
  if (!model.ok()) {
    ADD_FAILURE() << "Model::Build: " << model.status();
    return built;
  }
  absl::StatusOr<std::unique_ptr<RayCaster>> caster = RayCaster::Build(**model);
  if (!caster.ok()) {
    ADD_FAILURE() << "RayCaster::Build: " << caster.status();
    return built;
  }
  built.model = *std::move(model);
  built.caster = *std::move(caster);
  return built;
}

// The one face for which `pred` holds, or -1 (none, or more than one).
int OnlyFace(const Model& model, const std::function<bool(const FaceInfo&)>& pred) {
  int found = -1;
  for (int f = 0; f < model.FaceCount(); ++f) {
    if (!pred(model.face(f))) continue;
    if (found >= 0) return -1;
    found = f;
  }
  return found;
}

bool Near(const Vec3& a, const Vec3& b, double tol = 1e-6) { return (a - b).Norm() < tol; }

// ---------------------------------------------------------------------------------
// OCCT reference: the same query as RayCaster::FirstHit on the exact B-rep, with the
// same rules (a ray leaving from_face starts start_offset off it and ignores that face
// closer than self_skip). Kept small so the benchmark can reuse it as the baseline.
class OcctFirstHit {
 public:
  OcctFirstHit(const Model& model, const RayCaster& caster)
      : start_offset_(caster.start_offset()),
        self_skip_(caster.self_skip()),
        far_(10 * model.Diagonal()) {
    intersector_.Load(model.shape(), 1e-7 * model.Diagonal());
    TopExp::MapShapes(model.shape(), TopAbs_FACE, faces_);
  }

  RayHit operator()(const Ray& ray) {
    const gp_Lin line(gp_Pnt(ray.origin.x, ray.origin.y, ray.origin.z),
                      gp_Dir(ray.direction.x, ray.direction.y, ray.direction.z));
    intersector_.Perform(line, ray.from_face >= 0 ? start_offset_ : 0.0, far_);
    RayHit best;
    if (!intersector_.IsDone()) return best;
    for (int i = 1; i <= intersector_.NbPnt(); ++i) {
      const double w = intersector_.WParameter(i);
      const int face = faces_.FindIndex(intersector_.Face(i)) - 1;  // 0-based contract
      if (face == ray.from_face && w < self_skip_) continue;
      if (w < best.distance) best = RayHit{face, w};
    }
    return best;
  }

 private:
  IntCurvesFace_ShapeIntersector intersector_;
  TopTools_IndexedMapOfShape faces_;
  double start_offset_, self_skip_, far_;
};

// ---------------------------------------------------------------------------------
// Known answers.

TEST(RayCasterTest, BoxCentreRayHitsPlusXFaceAtHalfWidth) {
  Built b = BuildAll(MakeBox());
  ASSERT_NE(b.caster, nullptr);
  const int plus_x = OnlyFace(*b.model, [](const FaceInfo& f) {
    return f.primary.normal.x > 0.999 && std::abs(f.centroid.x - kBoxX) < 1e-6;
  });
  ASSERT_GE(plus_x, 0);
  const Ray ray{{kBoxX / 2, kBoxY / 2, kBoxZ / 2}, {1, 0, 0}};
  const RayHit hit = b.caster->FirstHit(ray);
  EXPECT_EQ(hit.face, plus_x);
  EXPECT_NEAR(hit.distance, kBoxX / 2, 1e-4);
  EXPECT_TRUE(b.caster->AnyHit(ray));
  EXPECT_FALSE(b.caster->ReachesBoundingBox(ray));
  // A non-unit direction gives the same distance in mm.
  const RayHit scaled = b.caster->FirstHit(Ray{ray.origin, {3, 0, 0}});
  EXPECT_EQ(scaled.face, plus_x);
  EXPECT_NEAR(scaled.distance, kBoxX / 2, 1e-4);
}

TEST(RayCasterTest, RayFromOutsidePointingAwayMissesBox) {
  Built b = BuildAll(MakeBox());
  ASSERT_NE(b.caster, nullptr);
  const Ray away{{-10, 40, 30}, {-1, 0, 0}};
  EXPECT_FALSE(b.caster->FirstHit(away).hit());
  EXPECT_TRUE(std::isinf(b.caster->FirstHit(away).distance));
  EXPECT_FALSE(b.caster->AnyHit(away));
  EXPECT_TRUE(b.caster->ReachesBoundingBox(away));
  EXPECT_THAT(b.caster->AllHits(away), SizeIs(0));
  // Passing beside the box (above it) also misses.
  EXPECT_FALSE(b.caster->AnyHit(Ray{{-10, 40, kBoxZ + 1}, {1, 0, 0}}));
  // The same point looking at the box hits the -X face 10 mm away.
  const RayHit toward = b.caster->FirstHit(Ray{{-10, 40, 30}, {1, 0, 0}});
  ASSERT_TRUE(toward.hit());
  EXPECT_NEAR(toward.distance, 10, 1e-4);
  EXPECT_TRUE(Near(b.model->face(toward.face).primary.normal, {-1, 0, 0}));
}

TEST(RayCasterTest, InvalidDirectionHitsNothing) {
  Built b = BuildAll(MakeBox());
  ASSERT_NE(b.caster, nullptr);
  const Ray zero{{50, 40, 30}, {0, 0, 0}};
  const Ray nan{{50, 40, 30}, {std::nan(""), 0, 0}};
  EXPECT_FALSE(b.caster->FirstHit(zero).hit());
  EXPECT_FALSE(b.caster->AnyHit(nan));
  EXPECT_TRUE(b.caster->AllHits(zero).empty());
}

// A ray through the middle of the box's ±X faces passes exactly through the shared
// diagonal of each face's two triangles: one crossing per face, not two.
TEST(RayCasterTest, AllHitsCountsSharedTriangleEdgeOnce) {
  Built b = BuildAll(MakeBox());
  ASSERT_NE(b.caster, nullptr);
  const Ray ray{{-10, kBoxY / 2, kBoxZ / 2}, {1, 0, 0}};
  const std::vector<RayHit> hits = b.caster->AllHits(ray);
  ASSERT_THAT(hits, SizeIs(2));
  EXPECT_NEAR(hits[0].distance, 10, 1e-4);
  EXPECT_NEAR(hits[1].distance, 10 + kBoxX, 1e-4);
  EXPECT_NE(hits[0].face, hits[1].face);
  EXPECT_EQ(b.caster->HitCount(ray), 2);
  EXPECT_EQ(hits[0].face, b.caster->FirstHit(ray).face);
}

TEST(RayCasterTest, AllHitsThroughShelledBoxCountsTwoCrossingsPerWall) {
  Built b = BuildAll(MakeShelledBox());
  ASSERT_NE(b.caster, nullptr);
  // Through the -X and +X walls at mid height.
  const std::vector<RayHit> x_hits = b.caster->AllHits(Ray{{-10, 40, 30}, {1, 0, 0}});
  ASSERT_THAT(x_hits, SizeIs(4));
  const double expected[] = {10, 10 + kShellWall, 10 + kBoxX - kShellWall, 10 + kBoxX};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(x_hits[i].distance, expected[i], 1e-3) << i;
  // Down through the open top: only the bottom wall, two crossings.
  const std::vector<RayHit> z_hits = b.caster->AllHits(Ray{{50, 40, kBoxZ + 5}, {0, 0, -1}});
  ASSERT_THAT(z_hits, SizeIs(2));
  EXPECT_NEAR(z_hits[0].distance, 5 + kBoxZ - kShellWall, 1e-3);
  EXPECT_NEAR(z_hits[1].distance, 5 + kBoxZ, 1e-3);
  // From inside the cavity straight up: out through the open top.
  EXPECT_TRUE(b.caster->ReachesBoundingBox(Ray{{50, 40, 30}, {0, 0, 1}}));
}

// On a convex solid every ray leaving a face along its outward normal escapes; on the
// sphere this needs the self-skip (the exact-surface point lies outside the chords).
TEST(RayCasterTest, OutwardNormalRaysOnConvexSolidsReachBoundingBox) {
  for (const TopoDS_Shape& shape : {MakeBox(), MakeSphere()}) {
    Built b = BuildAll(shape);
    ASSERT_NE(b.caster, nullptr);
    int rays = 0;
    for (int f = 0; f < b.model->FaceCount(); ++f) {
      for (const FaceSample& s : b.model->face(f).samples) {
        const Ray ray{s.point, s.normal, f};
        EXPECT_TRUE(b.caster->ReachesBoundingBox(ray)) << "face " << f;
        EXPECT_FALSE(b.caster->FirstHit(ray).hit()) << "face " << f;
        EXPECT_TRUE(b.caster->AllHits(ray).empty()) << "face " << f;
        ++rays;
      }
    }
    EXPECT_GT(rays, 0);
  }
}

TEST(RayCasterTest, InwardNormalRayHitsOppositeFaceAtThickness) {
  // Box: from each face straight through to the opposite face.
  {
    Built b = BuildAll(MakeBox());
    ASSERT_NE(b.caster, nullptr);
    for (int f = 0; f < b.model->FaceCount(); ++f) {
      const FaceSample& s = b.model->face(f).primary;
      const RayHit hit = b.caster->FirstHit(Ray{s.point, -s.normal, f});
      ASSERT_TRUE(hit.hit()) << f;
      EXPECT_TRUE(Near(b.model->face(hit.face).primary.normal, -s.normal)) << f;
      const double extent = std::abs(s.normal.x) * kBoxX + std::abs(s.normal.y) * kBoxY +
                            std::abs(s.normal.z) * kBoxZ;
      EXPECT_NEAR(hit.distance, extent, 1e-3) << f;
    }
  }
  // Shelled box: from every outer side wall inwards, the inner wall is 2 mm away.
  {
    Built b = BuildAll(MakeShelledBox());
    ASSERT_NE(b.caster, nullptr);
    int outer_walls = 0;
    for (int f = 0; f < b.model->FaceCount(); ++f) {
      const FaceInfo& face = b.model->face(f);
      const Vec3 c = face.centroid;
      const bool outer = std::abs(c.x) < 1e-6 || std::abs(c.x - kBoxX) < 1e-6 ||
                         std::abs(c.y) < 1e-6 || std::abs(c.y - kBoxY) < 1e-6 ||
                         std::abs(c.z) < 1e-6;
      if (!outer) continue;
      ++outer_walls;
      for (const FaceSample& s : face.samples) {
        const RayHit hit = b.caster->FirstHit(Ray{s.point, -s.normal, f});
        ASSERT_TRUE(hit.hit()) << f;
        EXPECT_NE(hit.face, f);
        EXPECT_NEAR(hit.distance, kShellWall, 1e-3) << f;
      }
    }
    EXPECT_EQ(outer_walls, 5);
  }
}

// Curved faces: the tube's outer cylinder inwards reaches the hole at R - r; a ray
// leaving the hole's face into the hole crosses it and hits the same face at 2r; a ray
// from the sphere inwards hits the sphere itself at 2R.
TEST(RayCasterTest, CurvedFacesHitOppositeSideIncludingTheSameFace) {
  {
    Built b = BuildAll(MakeTube());
    ASSERT_NE(b.caster, nullptr);
    const auto is_cylinder_of = [](double radius) {
      return [radius](const FaceInfo& f) {
        return f.surface == SurfaceKind::kCylinder && std::abs(f.radius - radius) < 1e-6;
      };
    };
    const int outer = OnlyFace(*b.model, is_cylinder_of(kTubeOuter));
    const int hole = OnlyFace(*b.model, is_cylinder_of(kTubeInner));
    ASSERT_GE(outer, 0);
    ASSERT_GE(hole, 0);
    const double tol = 2 * b.caster->tessellation_tolerance();
    for (const FaceSample& s : b.model->face(outer).samples) {
      const RayHit hit = b.caster->FirstHit(Ray{s.point, -s.normal, outer});
      EXPECT_EQ(hit.face, hole);
      EXPECT_NEAR(hit.distance, kTubeOuter - kTubeInner, tol);
    }
    for (const FaceSample& s : b.model->face(hole).samples) {
      // The hole face's outward normal points into the hole, towards the axis.
      const RayHit hit = b.caster->FirstHit(Ray{s.point, s.normal, hole});
      EXPECT_EQ(hit.face, hole);
      EXPECT_NEAR(hit.distance, 2 * kTubeInner, tol);
    }
  }
  {
    Built b = BuildAll(MakeSphere());
    ASSERT_NE(b.caster, nullptr);
    ASSERT_EQ(b.model->FaceCount(), 1);
    for (const FaceSample& s : b.model->face(0).samples) {
      const RayHit hit = b.caster->FirstHit(Ray{s.point, -s.normal, 0});
      EXPECT_EQ(hit.face, 0);
      EXPECT_NEAR(hit.distance, 2 * kSphereRadius, 2 * b.caster->tessellation_tolerance());
    }
  }
}

// A cup whose inner wall has the paper's 3° draft (a cone widening upwards). A +Z
// ray from the inner wall leaves the exact surface 3° off tangent and runs up into
// the open top; on the mesh it crosses the wall's own chords ~19 tolerances up
// (out of the material), which must not count as a hit (paper 4.1 casts exactly
// these rays). A ray along the inward normal (into the material) still finds the
// outer wall.
TEST(RayCasterTest, DraftedInnerWallRayAlongZReachesBoundingBox) {
  const double tan_draft = std::tan(3.0 * M_PI / 180.0);
  const TopoDS_Shape outer = BRepPrimAPI_MakeCone(30, 30 + 40 * tan_draft, 40).Shape();
  const TopoDS_Shape inner =
      BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(0, 0, 5), gp_Dir(0, 0, 1)), 24,
                           24 + 40 * tan_draft, 40)
          .Shape();
  Built b = BuildAll(BRepAlgoAPI_Cut(outer, inner).Shape());
  ASSERT_NE(b.caster, nullptr);
  const int inner_wall = OnlyFace(*b.model, [](const FaceInfo& f) {
    return f.surface == SurfaceKind::kCone && f.centroid.z > 5 && f.primary.normal.z > 0 &&
           f.box.max.x < 29;
  });
  ASSERT_GE(inner_wall, 0);
  int rays = 0;
  for (const FaceSample& s : b.model->face(inner_wall).samples) {
    EXPECT_NEAR(AngleDeg(s.normal, {0, 0, 1}), 87, 0.5);
    EXPECT_TRUE(b.caster->ReachesBoundingBox(Ray{s.point, {0, 0, 1}, inner_wall}));
    EXPECT_FALSE(b.caster->FirstHit(Ray{s.point, {0, 0, 1}, inner_wall}).hit());
    EXPECT_TRUE(b.caster->AllHits(Ray{s.point, {0, 0, 1}, inner_wall}).empty());
    const RayHit through = b.caster->FirstHit(Ray{s.point, -s.normal, inner_wall});
    ASSERT_TRUE(through.hit());
    EXPECT_NE(through.face, inner_wall);
    EXPECT_NEAR(through.distance, 6 * std::cos(3.0 * M_PI / 180.0), 3 * b.caster->self_skip());
    ++rays;
  }
  EXPECT_GT(rays, 0);
}

TEST(RayCasterTest, PocketWallsBottomAndTop) {
  Built b = BuildAll(MakePocketBox());
  ASSERT_NE(b.caster, nullptr);
  const int pocket_bottom = OnlyFace(*b.model, [](const FaceInfo& f) {
    return f.primary.normal.z > 0.999 && std::abs(f.centroid.z - 30) < 1e-6;
  });
  const int wall_x20 = OnlyFace(*b.model, [](const FaceInfo& f) {
    return f.primary.normal.x > 0.999 && std::abs(f.centroid.x - 20) < 1e-6;
  });
  const int wall_x80 = OnlyFace(*b.model, [](const FaceInfo& f) {
    return f.primary.normal.x < -0.999 && std::abs(f.centroid.x - 80) < 1e-6;
  });
  ASSERT_GE(pocket_bottom, 0);
  ASSERT_GE(wall_x20, 0);
  ASSERT_GE(wall_x80, 0);
  // Up from the pocket bottom: out through the opening.
  const FaceSample& bottom = b.model->face(pocket_bottom).primary;
  EXPECT_TRUE(b.caster->ReachesBoundingBox(Ray{bottom.point, {0, 0, 1}, pocket_bottom}));
  // Down from the pocket bottom: the part's bottom, 30 mm below.
  const RayHit down = b.caster->FirstHit(Ray{bottom.point, {0, 0, -1}, pocket_bottom});
  EXPECT_NEAR(down.distance, 30, 1e-3);
  // Across the pocket: wall to opposite wall, 60 mm.
  const FaceSample& wall = b.model->face(wall_x20).primary;
  const RayHit across = b.caster->FirstHit(Ray{wall.point, wall.normal, wall_x20});
  EXPECT_EQ(across.face, wall_x80);
  EXPECT_NEAR(across.distance, 60, 1e-3);
  // Down beside the pocket (x = 10): top and bottom, 2 crossings; down through the
  // pocket (x = 50): in through the opening, then pocket bottom and part bottom.
  EXPECT_THAT(b.caster->AllHits(Ray{{10, 40, 70}, {0, 0, -1}}), SizeIs(2));
  const std::vector<RayHit> through_pocket = b.caster->AllHits(Ray{{50, 40, 70}, {0, 0, -1}});
  ASSERT_THAT(through_pocket, SizeIs(2));
  EXPECT_EQ(through_pocket[0].face, pocket_bottom);
  EXPECT_NEAR(through_pocket[0].distance, 40, 1e-3);
}

// ---------------------------------------------------------------------------------
// Agreement with OCCT on random rays.

struct Agreement {
  int rays = 0, agree = 0, grazing = 0, near_edge = 0, near_origin = 0, unexplained = 0;
  std::string unexplained_examples;
};

// Random rays: from face samples (into the solid's side and in any direction) and
// from random points around the part in random directions. Rays leaving a face
// within ~6° of its tangent plane are not drawn: a ray that dips less than the
// tessellation tolerance below a convex face never enters its mesh, so mesh and
// exact geometry disagree there by construction (the near-tangent case the paper
// needs, a +Z ray from a drafted wall, has its own test).
constexpr double kMinDepartureCosine = 0.1;

std::vector<Ray> RandomRays(const Model& model, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> unit(0, 1);
  const auto random_direction = [&] {
    Vec3 d;
    do d = Vec3{gauss(rng), gauss(rng), gauss(rng)};
    while (d.Norm() < 1e-6);
    return d.Normalized();
  };
  const Box3& box = model.box();
  const Vec3 size = box.Size();
  std::vector<Ray> rays;
  rays.reserve(count);
  while (static_cast<int>(rays.size()) < count) {
    const double kind = unit(rng);
    if (kind < 0.75) {
      const int f = static_cast<int>(unit(rng) * model.FaceCount()) % model.FaceCount();
      const std::vector<FaceSample>& samples = model.face(f).samples;
      if (samples.empty()) continue;
      const FaceSample& s = samples[static_cast<size_t>(unit(rng) * samples.size()) %
                                   samples.size()];
      Vec3 d = random_direction();
      if (std::abs(d.Dot(s.normal)) < kMinDepartureCosine) continue;
      if (kind < 0.5 && d.Dot(s.normal) > 0) d = -d;  // into the material side
      rays.push_back(Ray{s.point, d, f});
    } else {
      const Vec3 o{box.min.x + (unit(rng) * 1.2 - 0.1) * size.x,
                   box.min.y + (unit(rng) * 1.2 - 0.1) * size.y,
                   box.min.z + (unit(rng) * 1.2 - 0.1) * size.z};
      rays.push_back(Ray{o, random_direction(), -1});
    }
  }
  return rays;
}

// Cosine between the ray and the exact surface normal of `face` at point p.
double IncidenceCosine(const Model& model, int face, const Vec3& p, const Vec3& dir) {
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(model.occ_face(face));
  GeomAPI_ProjectPointOnSurf projection(gp_Pnt(p.x, p.y, p.z), surface);
  if (projection.NbPoints() == 0) return 1;
  double u, v;
  projection.LowerDistanceParameters(u, v);
  GeomLProp_SLProps props(surface, u, v, 1, 1e-9);
  if (!props.IsNormalDefined()) return 0;
  const gp_Dir n = props.Normal();
  return std::abs(n.X() * dir.x + n.Y() * dir.y + n.Z() * dir.z);
}

Agreement CompareWithOcct(const Model& model, const RayCaster& caster, int count,
                          unsigned seed) {
  OcctFirstHit occt(model, caster);
  // Every B-rep edge in one compound, for "is this hit near an edge".
  TopoDS_Compound edges;
  BRep_Builder builder;
  builder.MakeCompound(edges);
  for (int e = 0; e < model.EdgeCount(); ++e) builder.Add(edges, model.occ_edge(e));
  // The mesh lies within the tolerance of the exact surface along its normal; along a
  // ray meeting the surface at angle θ from the normal that is tolerance / cos θ. The
  // self-skip (4 tolerances) covers the start point's offset and the hit's.
  const double normal_tol = caster.self_skip();
  // A mesh edge lies within the tolerance of the exact edge; a ray within a few
  // tolerances of an edge may land on either face.
  const double edge_band = caster.self_skip();
  constexpr double kGrazingCosine = 0.26;  // > 75° from the normal

  Agreement result;
  for (const Ray& ray : RandomRays(model, count, seed)) {
    const Vec3 dir = ray.direction.Normalized();
    const RayHit mine = caster.FirstHit(ray);
    const RayHit ref = occt(ray);
    ++result.rays;
    const double ref_cosine =
        ref.hit() ? IncidenceCosine(model, ref.face, ray.origin + dir * ref.distance, dir) : 1;
    if (mine.face == ref.face &&
        (!mine.hit() ||
         std::abs(mine.distance - ref.distance) <= normal_tol / std::max(ref_cosine, 0.05))) {
      ++result.agree;
      continue;
    }
    // The ray starts within the tolerance of a surface: on the exact surface and on
    // the mesh it may be on different sides.
    if (std::min(mine.distance, ref.distance) < normal_tol) {
      ++result.near_origin;
      continue;
    }
    // Grazing: at either hit, or where the ray leaves its face (nearly tangent rays
    // cross that face's chords far from the start).
    bool grazing = ray.from_face >= 0 &&
                   IncidenceCosine(model, ray.from_face, ray.origin, dir) < kGrazingCosine;
    bool near_edge = false;
    for (const RayHit& h : {mine, ref}) {
      if (!h.hit()) continue;
      const Vec3 p = ray.origin + dir * h.distance;
      grazing = grazing || IncidenceCosine(model, h.face, p, dir) < kGrazingCosine;
      BRepExtrema_DistShapeShape dist(BRepBuilderAPI_MakeVertex(gp_Pnt(p.x, p.y, p.z)),
                                      edges);
      near_edge = near_edge || (dist.IsDone() && dist.Value() < edge_band);
    }
    if (grazing) {
      ++result.grazing;
    } else if (near_edge) {
      ++result.near_edge;
    } else {
      ++result.unexplained;
      std::ostringstream example;
      example << " [o=(" << ray.origin.x << "," << ray.origin.y << "," << ray.origin.z
              << ") d=(" << dir.x << "," << dir.y << "," << dir.z << ") from=" << ray.from_face
              << " embree=" << mine.face << "@" << mine.distance << " occt=" << ref.face << "@"
              << ref.distance << "]";
      if (result.unexplained <= 5) result.unexplained_examples += example.str();
    }
  }
  return result;
}

void ExpectAgreement(const std::string& name, const Model& model, const RayCaster& caster,
                     int count) {
  const Agreement a = CompareWithOcct(model, caster, count, /*seed=*/12345);
  std::printf(
      "[ occt     ] %-28s rays=%d agree=%d grazing=%d near_edge=%d near_origin=%d "
      "unexplained=%d\n",
      name.c_str(), a.rays, a.agree, a.grazing, a.near_edge, a.near_origin, a.unexplained);
  EXPECT_GE(a.agree, 0.99 * a.rays) << name;
  EXPECT_EQ(a.unexplained, 0) << name << a.unexplained_examples;
  ::testing::Test::RecordProperty(name + "_disagreements", a.rays - a.agree);
}

TEST(RayCasterOcctAgreementTest, PrimitivesAgreeWithIntCurvesFace) {
  const std::vector<std::pair<std::string, TopoDS_Shape>> shapes = {
      {"box", MakeBox()},       {"pocket_box", MakePocketBox()}, {"tube", MakeTube()},
      {"shelled_box", MakeShelledBox()}, {"sphere", MakeSphere()}};
  for (const auto& [name, shape] : shapes) {
    Built b = BuildAll(shape);
    ASSERT_NE(b.caster, nullptr) << name;
    ExpectAgreement(name, *b.model, *b.caster, 500);
  }
}

std::string ReadCorpusFile(const std::string& file) {
  const std::string path = std::string(SHELLSEG_SOURCE_DIR) + "/../shared/corpus/real/" + file;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

TEST(RayCasterOcctAgreementTest, RealPartsAgreeWithIntCurvesFace) {
  for (const std::string file :
       {"fw16-external-enclosure-freecad.step", "freya-sensor-endcap-bottom-freecad.step"}) {
    const std::string bytes = ReadCorpusFile(file);
    ASSERT_FALSE(bytes.empty()) << "corpus file missing: " << file;
    absl::StatusOr<LoadedStep> loaded = LoadStep(bytes);
    ASSERT_TRUE(loaded.ok()) << file << ": " << loaded.status();
    ASSERT_FALSE(loaded->parts.empty()) << file;
    Built b = BuildAll(loaded->parts[0].shape);
    ASSERT_NE(b.caster, nullptr) << file;
    ExpectAgreement(file, *b.model, *b.caster, 500);
  }
}

// The scene is built with Embree's Morton builder (RTC_BUILD_QUALITY_LOW). An earlier
// run with it once saw OCCT's BRepMesh throw "initParameters : invalid parameter
// value" afterwards on the same thread, suspected to be floating-point control state
// left by Embree: the rounding, flush-to-zero, denormals-are-zero and exception-mask
// bits of MXCSR and the x87 control word must be what they were before the build and
// the queries, and a fresh shape must mesh afterwards exactly as before any Embree call.
TEST(RayCasterTest, BuildAndQueriesLeaveFloatingPointStateAndMeshingIntact) {
  const std::string bytes = ReadCorpusFile("freya-sensor-endcap-bottom-freecad.step");
  ASSERT_FALSE(bytes.empty()) << "corpus file missing";
  absl::StatusOr<LoadedStep> loaded = LoadStep(bytes);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  ASSERT_FALSE(loaded->parts.empty());
  // What OCCT's own read + mesh baseline does with a solid (tests/bench/occt_baseline.cc).
  auto mesh_fresh_copy = [] {
    const TopoDS_Shape fresh = MakeShelledBox();
    Bnd_Box box;
    BRepBndLib::Add(fresh, box, /*useTriangulation=*/false);
    const Params params;
    BRepMesh_IncrementalMesh mesher(fresh, params.linear_deflection_rel * std::sqrt(box.SquareExtent()),
                                    /*isRelative=*/false,
                                    params.angular_deflection_deg * M_PI / 180.0,
                                    /*isInParallel=*/false);
    int triangles = 0;
    for (TopExp_Explorer ex(fresh, TopAbs_FACE); ex.More(); ex.Next()) {
      TopLoc_Location location;
      const Handle(Poly_Triangulation) t = BRep_Tool::Triangulation(TopoDS::Face(ex.Current()), location);
      if (!t.IsNull()) triangles += t->NbTriangles();
    }
    return triangles;
  };
  int triangles_before = 0;
  ASSERT_NO_THROW(triangles_before = mesh_fresh_copy());
  ASSERT_GT(triangles_before, 0);
#if defined(__x86_64__) || defined(__i386__)
  constexpr unsigned kMxcsrControlBits = 0xFFC0;  // bits 0-5 are sticky status flags
  const unsigned mxcsr_before = _mm_getcsr() & kMxcsrControlBits;
  unsigned short x87_before = 0;
  asm volatile("fnstcw %0" : "=m"(x87_before));
#endif
  for (int round = 0; round < 3; ++round) {
    Built b = BuildAll(loaded->parts[0].shape);
    ASSERT_NE(b.caster, nullptr);
    const std::vector<Ray> rays = RandomRays(*b.model, 500, 11 + round);
    std::vector<RayHit> hits(rays.size());
    b.caster->FirstHits(rays, absl::MakeSpan(hits));
    EXPECT_GT(std::count_if(hits.begin(), hits.end(), [](const RayHit& h) { return h.hit(); }), 0);
#if defined(__x86_64__) || defined(__i386__)
    EXPECT_EQ(_mm_getcsr() & kMxcsrControlBits, mxcsr_before) << "round " << round;
    unsigned short x87_after = 0;
    asm volatile("fnstcw %0" : "=m"(x87_after));
    EXPECT_EQ(x87_after, x87_before) << "round " << round;
#endif
    int triangles_after = 0;
    EXPECT_NO_THROW(triangles_after = mesh_fresh_copy()) << "round " << round;
    EXPECT_EQ(triangles_after, triangles_before) << "round " << round;
  }
}

// ---------------------------------------------------------------------------------
// Batch, concurrency, counters, bad input.

TEST(RayCasterTest, BatchResultsEqualSingleRayResults) {
  Built b = BuildAll(MakeTube());
  ASSERT_NE(b.caster, nullptr);
  const std::vector<Ray> rays = RandomRays(*b.model, 1000, 7);
  std::vector<RayHit> first(rays.size());
  std::unique_ptr<bool[]> any(new bool[rays.size()]);
  b.caster->FirstHits(rays, absl::MakeSpan(first));
  b.caster->AnyHits(rays, absl::MakeSpan(any.get(), rays.size()));
  int hits = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    const RayHit single = b.caster->FirstHit(rays[i]);
    EXPECT_EQ(first[i].face, single.face) << i;
    EXPECT_EQ(first[i].distance, single.distance) << i;
    EXPECT_EQ(any[i], b.caster->AnyHit(rays[i])) << i;
    EXPECT_EQ(any[i], single.hit()) << i;
    hits += single.hit();
  }
  // The mix must exercise both outcomes.
  EXPECT_GT(hits, 100);
  EXPECT_LT(hits, static_cast<int>(rays.size()) - 100);
}

TEST(RayCasterTest, AllHitsAgreesWithFirstHit) {
  Built b = BuildAll(MakeShelledBox());
  ASSERT_NE(b.caster, nullptr);
  for (const Ray& ray : RandomRays(*b.model, 500, 99)) {
    const std::vector<RayHit> all = b.caster->AllHits(ray);
    const RayHit first = b.caster->FirstHit(ray);
    ASSERT_EQ(all.empty(), !first.hit());
    if (all.empty()) continue;
    EXPECT_NEAR(all[0].distance, first.distance, 1e-5);
    for (size_t i = 1; i < all.size(); ++i) {
      EXPECT_GE(all[i].distance - all[i - 1].distance, b.caster->tessellation_tolerance());
    }
  }
}

TEST(RayCasterTest, ConcurrentQueriesMatchSerialAndAreCounted) {
  Built b = BuildAll(MakeShelledBox());
  ASSERT_NE(b.caster, nullptr);
  const std::vector<Ray> rays = RandomRays(*b.model, 2000, 3);
  std::vector<RayHit> serial(rays.size());
  b.caster->FirstHits(rays, absl::MakeSpan(serial));
  const size_t before = b.caster->ray_count();
  constexpr int kThreads = 4;
  std::vector<std::vector<RayHit>> parallel(kThreads, std::vector<RayHit>(rays.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (size_t i = 0; i < rays.size(); ++i) parallel[t][i] = b.caster->FirstHit(rays[i]);
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(b.caster->ray_count() - before, kThreads * rays.size());
  for (int t = 0; t < kThreads; ++t) {
    for (size_t i = 0; i < rays.size(); ++i) {
      ASSERT_EQ(parallel[t][i].face, serial[i].face);
      ASSERT_EQ(parallel[t][i].distance, serial[i].distance);
    }
  }
}

TEST(RayCasterTest, TolerancesScaleWithPartSize) {
  Built b = BuildAll(MakeBox());
  ASSERT_NE(b.caster, nullptr);
  const double diagonal = b.model->Diagonal();
  EXPECT_NEAR(b.caster->tessellation_tolerance(), Params{}.linear_deflection_rel * diagonal,
              1e-9 * diagonal);
  EXPECT_NEAR(b.caster->self_skip(), 4 * b.caster->tessellation_tolerance(), 1e-6);
  EXPECT_GT(b.caster->start_offset(), 1e-6 * diagonal * 0.99);
  EXPECT_LT(b.caster->start_offset(), b.caster->self_skip());
}

// A model whose only face is a zero-area polygon: Model::Build succeeds, BRepMesh makes
// no triangle, and RayCaster::Build says so instead of building an empty scene.
TEST(RayCasterTest, ModelWithoutTrianglesIsRejectedAtBuild) {
  BRepBuilderAPI_MakePolygon degenerate(gp_Pnt(0, 0, 0), gp_Pnt(10, 0, 0), gp_Pnt(20, 0, 0),
                                        /*Close=*/Standard_True);
  BRepBuilderAPI_MakeFace face(gp_Pln(), degenerate.Wire());
  ASSERT_TRUE(face.IsDone());
  absl::StatusOr<std::unique_ptr<Model>> model = Model::Build(face.Shape(), Params{});
  ASSERT_TRUE(model.ok()) << model.status();
  ASSERT_EQ((*model)->mesh().TriangleCount(), 0u);
  const absl::StatusOr<std::unique_ptr<RayCaster>> caster = RayCaster::Build(**model);
  ASSERT_FALSE(caster.ok());
  EXPECT_EQ(caster.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(caster.status().message()), ::testing::HasSubstr("no triangles"));
}

TEST(RayCasterTest, EmptyMeshIsRejectedAtBuild) {
  const absl::StatusOr<std::unique_ptr<RayCaster>> empty = RayCaster::Build(Mesh{}, 0.1);
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(empty.status().message()), ::testing::HasSubstr("no triangles"));
}

TEST(RayCasterTest, InconsistentMeshesAreRejectedAtBuild) {
  Mesh one;
  one.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  one.indices = {0, 1, 2};
  one.triangle_face = {0};
  EXPECT_TRUE(RayCaster::Build(one, 0.01).ok());

  Mesh bad_index = one;
  bad_index.indices[2] = 3;
  Mesh missing_indices = one;
  missing_indices.indices.pop_back();
  Mesh negative_face = one;
  negative_face.triangle_face[0] = -1;
  Mesh nan_vertex = one;
  nan_vertex.positions[4] = std::nanf("");
  Mesh flat = one;
  flat.positions = {1, 1, 1, 1, 1, 1, 1, 1, 1};
  for (const Mesh& mesh : {bad_index, missing_indices, negative_face, nan_vertex, flat}) {
    EXPECT_EQ(RayCaster::Build(mesh, 0.01).status().code(),
              absl::StatusCode::kInvalidArgument);
  }
  EXPECT_EQ(RayCaster::Build(one, 0).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(RayCaster::Build(one, std::nan("")).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace shellseg
