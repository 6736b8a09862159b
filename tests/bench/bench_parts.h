// The parts the benchmarks run on, as STEP bytes (every benchmark starts from bytes,
// as the service does):
//   grid:  a scalable thin-shell tray built here, one shape family from 50 to 2000
//          faces, so time against face count is measured on like parts;
//   gen:   variant 0 of every labeled-part family (tests/gen/generator.h);
//   real:  every STEP file of the real corpus (../shared/corpus/real/).
#ifndef SHELLSEG_TESTS_BENCH_BENCH_PARTS_H_
#define SHELLSEG_TESTS_BENCH_BENCH_PARTS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace shellseg::bench {

struct BenchFile {
  std::string name;  // "<set>/<name>", the benchmark argument
  std::string set;   // "grid", "gen" or "real"
  std::string step;  // the file's bytes
};

// An open tray (outer box minus cavity, wall 2 mm, opening +Z) whose cavity is split
// into rows by full-height long ribs and into cells by half-height cross ribs; each
// cell carries a boss with a blind hole and every fourth cell a through hole. About
// 11 + 8.75 x cells faces, no face with more than a few dozen loops; the cell count is
// chosen for `target_faces` (>= 20). One general fuse and one cut build it.
absl::StatusOr<std::string> MakeGridTrayStep(int target_faces);

// The grid trays for each target, in order. Internal error if modelling fails.
absl::StatusOr<std::vector<BenchFile>> GridFiles(const std::vector<int>& target_faces);

// Variant 0 (seed 1) of every family in gen::FamilyNames(); a family that fails to
// build is skipped with a message on stderr (the generator has its own tests).
std::vector<BenchFile> GenFiles();

// Every *.step / *.stp file in `dir`, sorted by name. NotFound if `dir` is unreadable.
absl::StatusOr<std::vector<BenchFile>> CorpusFiles(const std::string& dir);

}  // namespace shellseg::bench

#endif  // SHELLSEG_TESTS_BENCH_BENCH_PARTS_H_
