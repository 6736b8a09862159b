// FaceSampler on meshed faces of OCCT solids, from the face's own triangles: the primary
// sample at the area centroid of a plane that holds it, the spread's samples on the face
// with its outward normal, area shares that add up to the face, and the same samples
// whatever the sampler chose before (its scratch is kept between faces).
#include "core/face_sampling.h"

#include <cmath>
#include <limits>
#include <vector>

#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include "core/surface_fit.h"
#include "gtest/gtest.h"

namespace shellseg {
namespace {

// The face's triangles as the model build hands them to the sampler, with the area
// centroid of the face set in *info.
std::vector<SampleCandidate> Candidates(const TopoDS_Face& face, FaceInfo* info) {
  std::vector<SampleCandidate> out;
  TopLoc_Location loc;
  const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
  if (tri.IsNull()) return out;
  double area = 0;
  Vec3 weighted;
  for (int t = 1; t <= tri->NbTriangles(); ++t) {
    int a, b, c;
    tri->Triangle(t).Get(a, b, c);
    const gp_Pnt pa = tri->Node(a).Transformed(loc), pb = tri->Node(b).Transformed(loc),
                 pc = tri->Node(c).Transformed(loc);
    SampleCandidate s;
    s.a = {pa.X(), pa.Y(), pa.Z()};
    s.b = {pb.X(), pb.Y(), pb.Z()};
    s.c = {pc.X(), pc.Y(), pc.Z()};
    s.point = (s.a + s.b + s.c) * (1.0 / 3.0);
    s.area = 0.5 * (s.b - s.a).Cross(s.c - s.a).Norm();
    const gp_Pnt2d ua = tri->UVNode(a), ub = tri->UVNode(b), uc = tri->UVNode(c);
    s.u = (ua.X() + ub.X() + uc.X()) / 3.0;
    s.v = (ua.Y() + ub.Y() + uc.Y()) / 3.0;
    s.ua = ua.X(), s.va = ua.Y(), s.ub = ub.X(), s.vb = ub.Y(), s.uc = uc.X(), s.vc = uc.Y();
    s.has_corner_uv = true;
    area += s.area;
    weighted = weighted + s.point * s.area;
    out.push_back(s);
  }
  info->area = area;
  info->centroid = weighted * (1.0 / area);
  return out;
}

std::vector<TopoDS_Face> MeshedFaces(const TopoDS_Shape& shape) {
  BRepMesh_IncrementalMesh mesh(shape, 0.05, false, 0.3, false);
  std::vector<TopoDS_Face> faces;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
    faces.push_back(TopoDS::Face(ex.Current()));
  }
  return faces;
}

TEST(FaceSamplingTest, SamplesLieOnTheFaceAndShareItsArea) {
  // A plate with a round hole (planes with and without an inner loop, a cylinder).
  const TopoDS_Shape plate = BRepPrimAPI_MakeBox(60, 40, 5).Shape();
  const TopoDS_Shape hole = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(20, 20, -1), gp_Dir(0, 0, 1)),
                                                     6, 7).Shape();
  const TopoDS_Shape part = BRepAlgoAPI_Cut(plate, hole).Shape();
  const double diagonal = std::sqrt(60.0 * 60 + 40 * 40 + 5 * 5);
  constexpr int kWant = 8;
  FaceSampler sampler(kWant, diagonal);
  int with_centroid = 0;
  for (const TopoDS_Face& face : MeshedFaces(part)) {
    FaceInfo info;
    std::vector<SampleCandidate> cands = Candidates(face, &info);
    ASSERT_FALSE(cands.empty());
    const BRepAdaptor_Surface surf(face, false);
    sampler.Choose(face, surf, absl::MakeSpan(cands), &info);
    ASSERT_FALSE(info.samples.empty());
    EXPECT_LE(info.samples.size(), static_cast<size_t>(kWant));
    // Every face here is large against the spread's smallest step: all samples taken.
    EXPECT_EQ(info.samples.size(), static_cast<size_t>(kWant));
    EXPECT_EQ(info.samples[0].point.x, info.primary.point.x);
    double weights = 0;
    for (const FaceSample& s : info.samples) {
      weights += s.weight;
      EXPECT_GT(s.weight, 0);
      EXPECT_NEAR(s.normal.Norm(), 1.0, 1e-12);
      EXPECT_NEAR(s.theta_deg, AngleDeg(s.normal, Vec3{0, 0, 1}), 1e-9);
      // On the part's surface: within the plate's box, and off the hole's bore by at
      // most the mesh deflection.
      EXPECT_GE(s.point.x, -1e-9);
      EXPECT_LE(s.point.x, 60 + 1e-9);
      EXPECT_GE(s.point.y, -1e-9);
      EXPECT_LE(s.point.y, 40 + 1e-9);
      EXPECT_GE(s.point.z, -1e-9);
      EXPECT_LE(s.point.z, 5 + 1e-9);
      const double r = std::hypot(s.point.x - 20, s.point.y - 20);
      EXPECT_GE(r, 6 - 0.05);
      if (surf.GetType() == GeomAbs_Cylinder) {
        EXPECT_NEAR(r, 6, 1e-9);  // parameters evaluated on the surface itself
        // Outward from the material: into the hole, towards the axis.
        EXPECT_LT(s.normal.x * (s.point.x - 20) + s.normal.y * (s.point.y - 20), 0);
      }
    }
    EXPECT_NEAR(weights, 1.0, 1e-9);
    // A plane that holds its centroid is sampled there.
    if (surf.GetType() == GeomAbs_Plane && std::hypot(info.centroid.x - 20,
                                                      info.centroid.y - 20) > 6) {
      EXPECT_NEAR((info.primary.point - info.centroid).Norm(), 0, 1e-9);
      ++with_centroid;
    }
  }
  EXPECT_GT(with_centroid, 0);  // the four sides
}

TEST(FaceSamplingTest, ScratchKeptBetweenFacesDoesNotChangeTheSamples) {
  const TopoDS_Shape plate = BRepPrimAPI_MakeBox(60, 40, 5).Shape();
  const TopoDS_Shape hole = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(20, 20, -1), gp_Dir(0, 0, 1)),
                                                     6, 7).Shape();
  const std::vector<TopoDS_Face> faces = MeshedFaces(BRepAlgoAPI_Cut(plate, hole).Shape());
  FaceSampler shared(6, 72.3);
  for (size_t k = faces.size(); k-- > 0;) {  // the other order than below
    FaceInfo info;
    std::vector<SampleCandidate> cands = Candidates(faces[k], &info);
    shared.Choose(faces[k], BRepAdaptor_Surface(faces[k], false), absl::MakeSpan(cands), &info);
  }
  for (const TopoDS_Face& face : faces) {
    FaceInfo a, b;
    std::vector<SampleCandidate> ca = Candidates(face, &a), cb = Candidates(face, &b);
    const BRepAdaptor_Surface surf(face, false);
    shared.Choose(face, surf, absl::MakeSpan(ca), &a);
    FaceSampler fresh(6, 72.3);
    fresh.Choose(face, surf, absl::MakeSpan(cb), &b);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    for (size_t i = 0; i < a.samples.size(); ++i) {
      EXPECT_EQ(a.samples[i].point.x, b.samples[i].point.x);
      EXPECT_EQ(a.samples[i].point.y, b.samples[i].point.y);
      EXPECT_EQ(a.samples[i].point.z, b.samples[i].point.z);
      EXPECT_EQ(a.samples[i].weight, b.samples[i].weight);
    }
  }
}

}  // namespace
}  // namespace shellseg
