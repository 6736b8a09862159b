// Faceted B-reps: parts whose faces are the triangles of a mesh, as STL-to-STEP converters
// and some mesh modellers export them. The paper's method reads B-rep faces (a fillet is one
// blend face, paper 3; a wall is one face or a few pieces of one surface, 4.3); on a faceted
// part a fillet is a strip of small planes meeting at small convex angles, so it is not
// recognized as a fillet by core/fillets.h and the inner walls it carries are not grown
// from the rim (4.3.1). The recognizer reads such strips back as fillets on a faceted part
// (core/faceted_blends.h), types every face, and says so in a warning.
#ifndef SHELLSEG_CORE_FACETED_H_
#define SHELLSEG_CORE_FACETED_H_

#include <optional>
#include <string>

#include "core/model.h"

namespace shellseg {

struct FacetedReport {
  int faces = 0;
  int planar_triangles = 0;  // plane faces bounded by one wire of three edges
  bool faceted = false;
};

// A part is faceted when at least half of its faces, and at least 100 of them, are planar
// triangles: B-rep modellers do not split faces into triangles, so no CAD part of real
// features comes near (the real corpus's highest share is far below; tests/core/faceted_test).
FacetedReport DetectFaceted(const Model& model);

// The warning for a faceted part, or nothing.
std::optional<std::string> FacetedWarning(const FacetedReport& report);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_FACETED_H_
