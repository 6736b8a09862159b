#include "tests/bench/bench_parts.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <Standard_Failure.hxx>
#include <TopTools_ListOfShape.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pnt.hxx>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "core/step_loader.h"
#ifdef SHELLSEG_BENCH_HAS_GEN
#include "tests/gen/generator.h"
#endif

namespace shellseg::bench {
namespace {

// Tray dimensions, mm.
constexpr double kWall = 2.0;
constexpr double kHeight = 24.0;
constexpr double kPitch = 14.0;
constexpr double kRibThickness = 1.2;
constexpr double kBossRadius = 3.0, kBossHeight = 8.0;
constexpr double kBossHoleRadius = 1.5, kBossHoleDepth = 6.0;
constexpr double kHoleRadius = 1.2;
// Faces per cell: its bottom, the boss (side, top, hole wall, hole bottom), the
// cross-rib segment (top, two sides) and a through hole in every fourth cell; plus
// per row the two sides of its long rib and 11 faces of the bare tray.
constexpr double kFacesPerCell = 8.25;
constexpr int kTrayFaces = 11;

TopoDS_Shape Cylinder(double x, double y, double z0, double z1, double r) {
  return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, z0), gp_Dir(0, 0, 1)), r, z1 - z0).Shape();
}

TopoDS_Shape Box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Shape();
}

// One general fuse (or cut) of `shape` with every tool at once, then the coplanar
// pieces merged back (UnifySameDomain), so a 2000-face part builds in seconds.
absl::StatusOr<TopoDS_Shape> Combine(const TopoDS_Shape& shape, const TopTools_ListOfShape& tools,
                                     bool fuse) {
  if (tools.IsEmpty()) return shape;
  TopTools_ListOfShape arguments;
  arguments.Append(shape);
  std::unique_ptr<BRepAlgoAPI_BooleanOperation> op;
  if (fuse) {
    op = std::make_unique<BRepAlgoAPI_Fuse>();
  } else {
    op = std::make_unique<BRepAlgoAPI_Cut>();
  }
  op->SetArguments(arguments);
  op->SetTools(tools);
  op->Build();
  if (!op->IsDone()) return absl::InternalError(fuse ? "grid tray: fuse failed" : "grid tray: cut failed");
  op->SimplifyResult();
  return op->Shape();
}

}  // namespace

// Why compartments: a flat bottom carrying every feature would be one face with
// hundreds of inner loops, which no real housing has and which makes OCCT's own
// mesher (BRepMesh's Delaunay circle filter) and STEP healing superlinear. Tall long
// ribs split the cavity into rows and low cross ribs split rows into cells, so each
// face has a bounded number of loops, as in real ribbed housings.
absl::StatusOr<std::string> MakeGridTrayStep(int target_faces) {
  if (target_faces < 20) {
    return absl::InvalidArgumentError(absl::StrCat("grid tray needs >= 20 faces, got ",
                                                   target_faces));
  }
  const int cells = std::max(
      1, static_cast<int>(std::lround((target_faces - kTrayFaces) / (kFacesPerCell + 0.5))));
  const int rows = std::max(1, static_cast<int>(std::lround(std::sqrt(cells / 1.5))));
  const int cols = std::max(1, (cells + rows - 1) / rows);
  const double lx = cols * kPitch, ly = rows * kPitch;
  const double half_rib = kRibThickness / 2, sunk = kWall / 2;
  try {
    TopoDS_Shape shape;
    {
      BRepAlgoAPI_Cut tray(Box(-kWall, -kWall, 0, lx + kWall, ly + kWall, kHeight),
                           Box(0, 0, kWall, lx, ly, kHeight + 1));
      if (!tray.IsDone()) return absl::InternalError("grid tray: cavity cut failed");
      shape = tray.Shape();
    }
    TopTools_ListOfShape added, removed;
    // Long ribs, full height (their tops join the rim), into the walls at both ends.
    for (int r = 1; r < rows; ++r) {
      const double y = r * kPitch;
      added.Append(Box(-sunk, y - half_rib, sunk, lx + sunk, y + half_rib, kHeight));
    }
    int cell = 0;
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c, ++cell) {
        const double x = (c + 0.5) * kPitch, y = (r + 0.5) * kPitch;
        // Half-height cross rib on the cell's +X side, between the long ribs.
        if (c + 1 < cols) {
          const double xr = (c + 1) * kPitch;
          added.Append(Box(xr - half_rib, r * kPitch - half_rib + (r == 0 ? -sunk : 0), sunk,
                           xr + half_rib, (r + 1) * kPitch + half_rib + (r + 1 == rows ? sunk : 0),
                           kHeight / 2));
        }
        // Boss with a blind hole.
        const double boss_top = kWall + kBossHeight;
        added.Append(Cylinder(x, y, sunk, boss_top, kBossRadius));
        removed.Append(Cylinder(x, y, boss_top - kBossHoleDepth, boss_top + 1, kBossHoleRadius));
        // A through hole in the cell's corner in every fourth cell.
        if (cell % 4 == 3) {
          removed.Append(Cylinder(x - kPitch / 4 - 0.5, y - kPitch / 4 - 0.5, -1, kWall + 1,
                                  kHoleRadius));
        }
      }
    }
    absl::StatusOr<TopoDS_Shape> fused = Combine(shape, added, /*fuse=*/true);
    if (!fused.ok()) return fused.status();
    absl::StatusOr<TopoDS_Shape> cut = Combine(*fused, removed, /*fuse=*/false);
    if (!cut.ok()) return cut.status();
    return WriteStep(*cut);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("grid tray: OCCT failure: ", e.GetMessageString()));
  }
}

absl::StatusOr<std::vector<BenchFile>> GridFiles(const std::vector<int>& target_faces) {
  std::vector<BenchFile> files;
  for (int target : target_faces) {
    absl::StatusOr<std::string> step = MakeGridTrayStep(target);
    if (!step.ok()) return step.status();
    files.push_back({absl::StrCat("grid/", target), "grid", *std::move(step)});
  }
  return files;
}

std::vector<BenchFile> GenFiles() {
  std::vector<BenchFile> files;
#ifdef SHELLSEG_BENCH_HAS_GEN
  for (const std::string& family : gen::FamilyNames()) {
    absl::StatusOr<gen::LabeledPart> part = gen::Generate(family, 0, 1);
    if (!part.ok()) {
      std::cerr << "shellseg-bench: skipping gen family " << family << ": " << part.status()
                << "\n";
      continue;
    }
    files.push_back({absl::StrCat("gen/", family), "gen", std::move(part->step)});
  }
#else
  std::cerr << "shellseg-bench: built without the generator (SHELLSEG_SKIP_GEN), no gen parts\n";
#endif
  return files;
}

absl::StatusOr<std::vector<BenchFile>> CorpusFiles(const std::string& dir) {
  std::error_code error;
  std::filesystem::directory_iterator it(dir, error);
  if (error) {
    return absl::NotFoundError(absl::StrCat("cannot list corpus ", dir, ": ", error.message()));
  }
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : it) {
    const std::string ext = absl::AsciiStrToLower(entry.path().extension().string());
    if (entry.is_regular_file() && (ext == ".step" || ext == ".stp")) {
      paths.push_back(entry.path());
    }
  }
  std::sort(paths.begin(), paths.end());
  std::vector<BenchFile> files;
  for (const auto& path : paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in.is_open()) return absl::DataLossError(absl::StrCat("cannot read ", path.string()));
    std::ostringstream bytes;
    bytes << in.rdbuf();
    files.push_back({absl::StrCat("real/", path.stem().string()), "real", bytes.str()});
  }
  return files;
}

}  // namespace shellseg::bench
