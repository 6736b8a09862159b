// The face/edge database of one solid (paper section 3, "preliminary functions"):
// per-face geometry and adjacency, per-edge continuity and convexity, and the
// tessellation the ray caster is built from. Built once per part, immutable after,
// shared by const reference with every stage.
#ifndef SHELLSEG_CORE_MODEL_H_
#define SHELLSEG_CORE_MODEL_H_

#include <cstdint>
#include <memory>
#include <vector>

#include <TopoDS_Edge.hxx>
#include <gp_Trsf.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Wire.hxx>

#include "absl/status/statusor.h"
#include "core/geom.h"
#include "core/params.h"
#include "core/surface_fit.h"

namespace shellseg {

enum class Continuity { kG0, kG1, kG2 };
enum class EdgeConvexity { kConvex, kConcave, kSmooth };

// A point on a face with the outward unit normal there.
struct FaceSample {
  Vec3 point;
  Vec3 normal;
  double theta_deg = 0;  // angle between normal and +Z
  double weight = 0;     // share of the face's area this sample stands for
};

struct FaceInfo {
  SurfaceKind surface = SurfaceKind::kOther;
  double area = 0;
  Vec3 centroid;        // area centroid; may lie off a curved or non-convex face
  // The face's representative sample: the centroid itself when it lies on the face,
  // else the nearest interior point. Normal respects TopAbs_REVERSED.
  FaceSample primary;
  // Up to Params::samples_per_face points spread over the face, `primary` first.
  std::vector<FaceSample> samples;
  Box3 box;
  std::vector<int> edges;                     // every edge of the face, no repeats
  std::vector<int> outer_loop;                // edges of the outer wire
  std::vector<std::vector<int>> inner_loops;  // edges of each inner wire
  std::vector<int> adjacent;                  // faces sharing an edge, sorted, no self
  std::vector<int> vertices;                  // vertex indices
  // Analytic data (cylinder/cone/sphere/torus): axis and radius; torus: minor radius
  // in `radius`, major in `major_radius`. Used by fillet and hole recognition.
  bool has_axis = false;
  Vec3 axis_origin, axis_dir;
  double radius = 0, major_radius = 0;
  // Extreme principal curvature magnitudes at `primary` (1/mm).
  double min_curvature = 0, max_curvature = 0;
  // The face's parameter bounds, BRepTools::UVBounds (what BRepAdaptor_Surface(face,
  // true) restricts the surface to), kept from the exact part box, which computes them
  // for every face that is not a plane with edges; they do not change when the model is
  // turned (the pcurves do not move). has_uv_bounds is false where none were computed.
  bool has_uv_bounds = false;
  double u_min = 0, u_max = 0, v_min = 0, v_max = 0;
};

struct EdgeInfo {
  int face0 = -1, face1 = -1;  // face1 = -1: free edge; face0 == face1: seam
  int vertex0 = -1, vertex1 = -1;
  double length = 0;
  Vec3 midpoint;
  Continuity continuity = Continuity::kG0;
  EdgeConvexity convexity = EdgeConvexity::kSmooth;
  // Largest angle between the two faces' normals over the samples, degrees
  // (0 = tangent, 90 = a right-angle corner).
  double normal_angle_deg = 0;
  bool is_seam = false;
  bool is_degenerate = false;

  int Other(int f) const { return f == face0 ? face1 : face0; }
};

// The tessellation: triangles mapped to their face index.
struct Mesh {
  std::vector<float> positions;       // xyz per vertex
  std::vector<std::uint32_t> indices; // 3 per triangle
  std::vector<int> triangle_face;     // face index per triangle
  size_t TriangleCount() const { return triangle_face.size(); }
};

class Model {
 public:
  // Builds the databases and the tessellation of `shape` (one solid, mm). Meshes
  // `shape` in place (BRepMesh stores triangles in it): never build two Models of
  // the same shape concurrently. OCCT failures become a Status.
  static absl::StatusOr<std::unique_ptr<Model>> Build(const TopoDS_Shape& shape,
                                                      const Params& params);

  int FaceCount() const { return static_cast<int>(faces_.size()); }
  int EdgeCount() const { return static_cast<int>(edges_.size()); }
  int VertexCount() const { return static_cast<int>(vertex_faces_.size()); }
  const FaceInfo& face(int i) const { return faces_[i]; }
  const EdgeInfo& edge(int i) const { return edges_[i]; }
  const std::vector<FaceInfo>& faces() const { return faces_; }
  const std::vector<EdgeInfo>& edges() const { return edges_; }
  const std::vector<int>& VertexFaces(int v) const { return vertex_faces_[v]; }
  // Vertex position.
  const Vec3& vertex(int v) const { return vertex_points_[v]; }
  // Edges shared by faces a and b (empty if not adjacent).
  std::vector<int> EdgesBetween(int a, int b) const;
  // Faces touching face f at a vertex or an edge, sorted, no self.
  std::vector<int> VertexNeighbours(int f) const;

  // A copy of this model turned rigidly by `rotation` (a rotation about the origin):
  // the shape, faces and edges Moved() (same TShapes, so the face index contract holds),
  // every point, normal, axis and the mesh rotated, boxes taken from the rotated mesh.
  // It stands for Build() on the turned shape without redoing the topology, edge and
  // face passes (the automatic opening direction turns the part after measuring it).
  std::unique_ptr<Model> Rotated(const gp_Trsf& rotation) const;

  const Box3& box() const { return box_; }
  double Diagonal() const { return box_.Diagonal(); }
  const Mesh& mesh() const { return mesh_; }

  const TopoDS_Shape& shape() const { return shape_; }
  const TopoDS_Face& occ_face(int i) const { return occ_faces_[i]; }
  const TopoDS_Edge& occ_edge(int i) const { return occ_edges_[i]; }

  // Build phase timings, ms: maps and loops, edge convexity/continuity, tessellation,
  // per-face geometry (areas, samples, normals) with the mesh copied out.
  double topology_ms = 0, edges_ms = 0, mesh_ms = 0, face_geometry_ms = 0;

 private:
  Model() = default;
  friend class ModelBuilder;

  TopoDS_Shape shape_;
  std::vector<TopoDS_Face> occ_faces_;
  std::vector<TopoDS_Edge> occ_edges_;
  std::vector<FaceInfo> faces_;
  std::vector<EdgeInfo> edges_;
  std::vector<std::vector<int>> vertex_faces_;
  std::vector<Vec3> vertex_points_;
  Box3 box_;
  Mesh mesh_;
};

}  // namespace shellseg

#endif  // SHELLSEG_CORE_MODEL_H_
