// OCCT points and vectors as Vec3, for the model layer's files (geom.h stays free of OCCT).
#ifndef SHELLSEG_CORE_OCCT_VEC_H_
#define SHELLSEG_CORE_OCCT_VEC_H_

#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>
#include <gp_XYZ.hxx>

#include "core/geom.h"

namespace shellseg {

inline Vec3 ToVec(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }
inline Vec3 ToVec(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
inline Vec3 ToVec(const gp_Dir& d) { return {d.X(), d.Y(), d.Z()}; }
inline Vec3 ToVec(const gp_Vec& d) { return {d.X(), d.Y(), d.Z()}; }

}  // namespace shellseg

#endif  // SHELLSEG_CORE_OCCT_VEC_H_
