// What a face's surface is, read from its geometry: its kind (a plane or cylinder that
// the file wrote as a B-spline is still one), the axis and radius of a fitted cylinder,
// and the outward normal at a parameter point.
#ifndef SHELLSEG_CORE_SURFACE_FIT_H_
#define SHELLSEG_CORE_SURFACE_FIT_H_

#include "core/geom.h"

class BRepAdaptor_Surface;
class gp_Ax1;
class gp_Pnt;

namespace shellseg {

enum class SurfaceKind {
  kPlane, kCylinder, kCone, kSphere, kTorus, kBSpline, kBezier,
  kRevolution, kExtrusion, kOffset, kOther
};
const char* SurfaceKindName(SurfaceKind k);

// A general-form surface that is a piece of a circular cylinder, by its geometry: on a
// cylinder every normal is perpendicular to the axis and every point lies at the
// radius from it along its normal. A 5 x 5 grid over the face's parameter range is
// fitted (least squares for the axis point and the radius in the plane across the
// axis) and accepted when every sample is within `tol`.
bool FitCylinder(const BRepAdaptor_Surface& surf, double tol, gp_Ax1* axis, double* radius);

// The kind of a face's surface by its geometry where the file's type hides it:
// exporters that write every surface as a B-spline (NURBS-only systems, IGES round
// trips) turn planes, cylinders, cones, spheres and tori into B-spline patches, and the
// rules that ask for a plane or an axis (pieces of one wall, SameSurfaceFaces; holes;
// fillet radii; tangent-edge convexity, 4.3.1 (1)) must still see one. Planes:
// GeomLib_IsPlanarSurface (a B-spline's poles against a plane within `tol`); cylinders:
// FitCylinder; cones, spheres and tori: FitRevolved. *axis, *radius and *major_radius
// are set only for the last four, as for the native surface (cone: the radius at the
// axis point; torus: minor radius, major radius about the axis point).
SurfaceKind KindOfGeometry(const BRepAdaptor_Surface& surf, double tol, gp_Ax1* axis,
                           double* radius, double* major_radius);

// A general-form surface that is a piece of a cone, sphere or torus, by its geometry:
// every normal line of a surface of revolution meets the axis, so the axis is the line
// that meets all of a 5 x 5 grid's normal lines (the null vector of their Plücker
// coordinates); about it the profile is a line (cone) or a circle (torus, a sphere when
// its centre lies on the axis), every sample within `tol` of it. Cylinders and planes
// are FitCylinder's and GeomLib_IsPlanarSurface's; they are rejected here.
bool FitRevolved(const BRepAdaptor_Surface& surf, double tol, SurfaceKind* kind, gp_Ax1* axis,
                 double* radius, double* major_radius);

// A surface of revolution whose profile is a circle in a plane through the axis is a
// torus (a sphere when the circle is centred on the axis); a line in such a plane is a
// cylinder (parallel to the axis) or a cone. Exporters and modellers that revolve a
// profile (BRepPrimAPI_MakeRevol, some CAD systems) write a rolled bead or a blend this
// way, and the rules that read a torus's axis and tube (tangent-edge convexity, 4.3.1;
// fillet radii) must see the same as for a Geom_ToroidalSurface. On success sets *kind,
// *axis (torus / sphere centre, cone: the foot of the profile's point), *radius (minor /
// sphere / cylinder radius, cone: radius at the axis origin) and *major_radius (torus).
bool RevolutionAsAnalytic(const BRepAdaptor_Surface& surf, double tol, SurfaceKind* kind,
                          gp_Ax1* axis, double* radius, double* major_radius);

// Outward unit normal of a face at (u, v): the surface normal, flipped for a
// REVERSED face so it points out of the material. Returns false where undefined.
bool OutwardNormal(const BRepAdaptor_Surface& surf, bool reversed, double u, double v,
                   gp_Pnt* p, Vec3* n);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_SURFACE_FIT_H_
