#include "tests/bench/bench_parts.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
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

// Tray dimensions, mm. The cell pitch leaves 4 mm or more between features so no two
// tools touch (the general fuse then only cuts each tool against the bottom).
constexpr double kWall = 2.0;
constexpr double kHeight = 30.0;
constexpr double kPitch = 12.0;
constexpr double kBossRadius = 3.5, kBossHeight = 8.0, kBossHoleRadius = 1.5;
constexpr double kHoleRadius = 2.0;
constexpr double kRibLength = 8.0, kRibWidth = 1.6, kRibHeight = 6.0;
// Faces of the plain tray (5 outer, 5 inner, the rim) and per feature cycle.
constexpr int kTrayFaces = 11;
constexpr double kFacesPerCell = 3.0;  // (3 + 1 + 5) / 3

TopoDS_Shape Cylinder(double x, double y, double z0, double z1, double r) {
  return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, z0), gp_Dir(0, 0, 1)), r, z1 - z0).Shape();
}

}  // namespace

absl::StatusOr<std::string> MakeGridTrayStep(int target_faces) {
  if (target_faces < 20) {
    return absl::InvalidArgumentError(absl::StrCat("grid tray needs >= 20 faces, got ",
                                                   target_faces));
  }
  const int cells = static_cast<int>(std::lround((target_faces - kTrayFaces) / kFacesPerCell));
  // A 3:2 plan, like most housings.
  const int cols = std::max(1, static_cast<int>(std::ceil(std::sqrt(cells * 1.5))));
  const int rows = (cells + cols - 1) / cols;
  const double lx = cols * kPitch, ly = rows * kPitch;
  try {
    const TopoDS_Shape outer =
        BRepPrimAPI_MakeBox(gp_Pnt(-kWall, -kWall, 0), lx + 2 * kWall, ly + 2 * kWall, kHeight)
            .Shape();
    const TopoDS_Shape cavity =
        BRepPrimAPI_MakeBox(gp_Pnt(0, 0, kWall), lx, ly, kHeight).Shape();
    BRepAlgoAPI_Cut tray(outer, cavity);
    if (!tray.IsDone()) return absl::InternalError("grid tray: cavity cut failed");

    // Features sink half the wall into the bottom so the fuse merges them with it.
    TopTools_ListOfShape added, removed;
    for (int c = 0; c < cells; ++c) {
      const double x = (c % cols + 0.5) * kPitch, y = (c / cols + 0.5) * kPitch;
      const double sunk = kWall / 2;
      switch (c % 3) {
        case 0:  // hollow boss, its hole through the bottom
          added.Append(Cylinder(x, y, sunk, kWall + kBossHeight, kBossRadius));
          removed.Append(Cylinder(x, y, -1, kWall + kBossHeight + 1, kBossHoleRadius));
          break;
        case 1:  // through hole
          removed.Append(Cylinder(x, y, -1, kWall + 1, kHoleRadius));
          break;
        default: {  // rib, alternating along X and Y
          const bool along_x = (c / 3) % 2 == 0;
          const double dx = along_x ? kRibLength : kRibWidth;
          const double dy = along_x ? kRibWidth : kRibLength;
          added.Append(BRepPrimAPI_MakeBox(gp_Pnt(x - dx / 2, y - dy / 2, sunk), dx, dy,
                                           kWall + kRibHeight - sunk)
                           .Shape());
        }
      }
    }
    TopoDS_Shape shape = tray.Shape();
    if (!added.IsEmpty()) {
      BRepAlgoAPI_Fuse fuse;
      TopTools_ListOfShape arguments;
      arguments.Append(shape);
      fuse.SetArguments(arguments);
      fuse.SetTools(added);
      fuse.Build();
      if (!fuse.IsDone()) return absl::InternalError("grid tray: feature fuse failed");
      fuse.SimplifyResult();  // merge the coplanar bottom pieces back into one face
      shape = fuse.Shape();
    }
    if (!removed.IsEmpty()) {
      BRepAlgoAPI_Cut cut;
      TopTools_ListOfShape arguments;
      arguments.Append(shape);
      cut.SetArguments(arguments);
      cut.SetTools(removed);
      cut.Build();
      if (!cut.IsDone()) return absl::InternalError("grid tray: hole cut failed");
      cut.SimplifyResult();
      shape = cut.Shape();
    }
    return WriteStep(shape);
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
