// shellseg-bench-after-load: the issue-5 "recognition after load" figure of a few parts,
// quickly and with CPU time per stage, for profiling work on one stage at a time.
//
//   shellseg-bench-after-load [--reps=N] [--rays] [--grid=FACES]... [--results=OUT]
//                             [FILE.step]...
//
// Each solid (>= 20 faces) is recognised once to mesh it, then N times more with its
// triangulation kept (BRepMesh may still re-mesh; tessellation is not part of the
// figure). Per stage it prints the minimum over the runs of the stage's wall time and of
// its CPU-scaled time (wall x the run's cpu share: process CPU time, every thread, over
// the run's wall time), as run_benchmarks.sh does on a machine shared with other load.
// --rays adds the Embree part alone in thread CPU time (immune to other load): the
// scene build, and the recognizer's kind of rays (every face sample along its normal,
// +Z, -Z and its nearest axis) traced through it, minimum over the runs. Run it pinned to
// one core (`taskset -c 1`) as run_benchmarks.sh does; the full suite is shellseg-bench.
// --results=OUT writes every part's full answer (per-face type, side, fillet, hole and
// group, the part's types, parting line, groups, holes, opening direction) to OUT, one
// block per part, so that a speed-only change can be shown to leave results unchanged
// with `diff` of two runs (the runs recognise each part N + 1 times; the last is written,
// after checking that every run of the part gave the same answer).
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "core/face_rays.h"
#include "core/face_type.h"
#include "core/model.h"
#include "core/params.h"
#include "core/ray_caster.h"
#include "core/recognition.h"
#include "core/step_loader.h"
#include "tests/bench/bench_parts.h"

namespace shellseg::bench {
namespace {

double ThreadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

// Scene build and ray time of the part's model, thread CPU ms (min over `reps`).
void TimeRays(const Part& part, const Params& params, int reps) {
  absl::StatusOr<std::unique_ptr<Model>> model = Model::Build(part.shape, params);
  if (!model.ok()) {
    std::cerr << model.status() << "\n";
    return;
  }
  std::vector<Ray> rays;
  for (int f = 0; f < (*model)->FaceCount(); ++f) {
    for (const FaceSample& s : (*model)->face(f).samples) {
      for (const Vec3& d : {s.normal, Vec3{0, 0, 1}, Vec3{0, 0, -1},
                            AxisVector(ClosestAxis(s.normal))}) {
        rays.push_back(Ray{s.point, d, f});
      }
    }
  }
  std::vector<RayHit> hits(rays.size());
  double best_build = std::numeric_limits<double>::max();
  double best_trace = best_build;
  int hit_count = 0;
  for (int r = 0; r < reps; ++r) {
    const double t0 = ThreadCpuMs();
    absl::StatusOr<std::unique_ptr<RayCaster>> caster = RayCaster::Build(**model);
    const double t1 = ThreadCpuMs();
    if (!caster.ok()) {
      std::cerr << caster.status() << "\n";
      return;
    }
    (*caster)->FirstHits(rays, absl::MakeSpan(hits));
    const double t2 = ThreadCpuMs();
    best_build = std::min(best_build, t1 - t0);
    best_trace = std::min(best_trace, t2 - t1);
    hit_count = 0;
    for (const RayHit& h : hits) hit_count += h.hit() ? 1 : 0;
  }
  std::printf("  rays: %zu triangles, scene build %.2f ms, %zu rays %.2f ms (%.0f ns/ray, "
              "%d hit)\n",
              (*model)->mesh().TriangleCount(), best_build, rays.size(), best_trace,
              1e6 * best_trace / std::max<size_t>(1, rays.size()), hit_count);
}

// Everything a client gets back about the part's faces, as text (no timings).
std::string ResultText(const std::string& name, const Recognition& r) {
  std::string out = absl::StrFormat(
      "%s faces=%d edges=%d transition=%s bottom=%d wall=%d opening=%.6f,%.6f,%.6f auto=%d "
      "confidence=%.6f parting=%s closed=%d\n",
      name, r.face_count, r.edge_count, TransitionTypeName(r.transition),
      static_cast<int>(r.outer_bottom), static_cast<int>(r.outer_wall), r.opening_direction.x,
      r.opening_direction.y, r.opening_direction.z, r.opening_direction_auto ? 1 : 0,
      r.opening_direction_confidence, absl::StrJoin(r.parting_line, ","),
      r.parting_line_closed ? 1 : 0);
  for (const FaceResult& f : r.faces) {
    absl::StrAppendFormat(&out, "  face %d %s side=%d fillet=%d hole=%d group=%d\n", f.index,
                          FaceTypeName(f.type), static_cast<int>(f.side), f.is_fillet ? 1 : 0,
                          f.hole_id, f.protrusion_group_id);
  }
  for (const ProtrusionGroup& g : r.protrusion_groups) {
    absl::StrAppendFormat(&out, "  group %d side=%d faces=%s contour=%s\n", g.id,
                          static_cast<int>(g.side), absl::StrJoin(g.faces, ","),
                          absl::StrJoin(g.contour_edges, ","));
  }
  for (const HoleResult& h : r.holes) {
    absl::StrAppendFormat(&out, "  hole %d through=%d faces=%s across=%d\n", h.id,
                          h.through ? 1 : 0, absl::StrJoin(h.faces, ","), h.across_faces ? 1 : 0);
  }
  for (const std::string& w : r.warnings) absl::StrAppend(&out, "  warning ", w, "\n");
  return out;
}

double ProcessCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

int Run(int argc, char** argv) {
  int reps = 10;
  bool rays = false;
  std::string results_path;
  std::vector<int> grids;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    int value = 0;
    if (absl::StartsWith(arg, "--reps=") && absl::SimpleAtoi(arg.substr(7), &value) &&
        value > 0) {
      reps = value;
    } else if (arg == "--rays") {
      rays = true;
    } else if (absl::StartsWith(arg, "--results=") && arg.size() > 10) {
      results_path = arg.substr(10);
    } else if (absl::StartsWith(arg, "--grid=") && absl::SimpleAtoi(arg.substr(7), &value) &&
               value >= 20) {
      grids.push_back(value);
    } else if (!absl::StartsWith(arg, "--")) {
      paths.push_back(arg);
    } else {
      std::cerr << "usage: shellseg-bench-after-load [--reps=N] [--rays] [--grid=FACES]... "
                   "[--results=OUT] [FILE.step]...\n";
      return 2;
    }
  }
  std::vector<BenchFile> files;
  if (!grids.empty()) {
    absl::StatusOr<std::vector<BenchFile>> grid = GridFiles(grids);
    if (!grid.ok()) {
      std::cerr << grid.status() << "\n";
      return 1;
    }
    files = *std::move(grid);
  }
  for (const std::string& path : paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      std::cerr << "cannot read " << path << "\n";
      return 1;
    }
    std::ostringstream bytes;
    bytes << in.rdbuf();
    files.push_back({path, "file", bytes.str()});
  }
  std::ofstream results;
  if (!results_path.empty()) {
    results.open(results_path);
    if (!results) {
      std::cerr << "cannot write " << results_path << "\n";
      return 1;
    }
  }
  const Params params;
  for (const BenchFile& file : files) {
    absl::StatusOr<LoadedStep> loaded = LoadStep(file.step);
    if (!loaded.ok()) {
      std::cerr << file.name << ": " << loaded.status() << "\n";
      return 1;
    }
    for (const Part& part : loaded->parts) {
      if (part.face_count < 20) continue;
      const std::string part_name = absl::StrCat(file.name, "#", part.solid_index);
      absl::StatusOr<Recognition> first = Recognize(part, params);
      if (!first.ok()) {
        std::cerr << file.name << ": " << first.status() << "\n";
        return 1;
      }
      const std::string first_text = ResultText(part_name, *first);
      std::vector<std::string> order;
      std::map<std::string, double> best_wall, best_scaled;
      double best_after_load_wall = std::numeric_limits<double>::max();
      double best_after_load_scaled = std::numeric_limits<double>::max();
      for (int r = 0; r < reps; ++r) {
        const double cpu0 = ProcessCpuMs();
        const auto t0 = std::chrono::steady_clock::now();
        absl::StatusOr<Recognition> result = Recognize(part, params);
        const double cpu = ProcessCpuMs() - cpu0;
        const double wall =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        if (!result.ok()) {
          std::cerr << file.name << ": " << result.status() << "\n";
          return 1;
        }
        if (results.is_open() && ResultText(part_name, *result) != first_text) {
          std::cerr << part_name << ": run " << r + 2 << " answered differently from run 1\n";
          return 1;
        }
        const double share = wall > 0 ? std::min(1.0, cpu / wall) : 1.0;
        double after_load = 0;
        for (const StageTiming& t : result->timings) {
          if (r == 0) order.push_back(t.stage);
          auto keep_min = [&](std::map<std::string, double>* m, double v) {
            auto [it, inserted] = m->emplace(t.stage, v);
            if (!inserted) it->second = std::min(it->second, v);
          };
          keep_min(&best_wall, t.ms);
          keep_min(&best_scaled, t.ms * share);
          if (t.stage != "tessellation") after_load += t.ms;
        }
        best_after_load_wall = std::min(best_after_load_wall, after_load);
        best_after_load_scaled = std::min(best_after_load_scaled, after_load * share);
      }
      std::printf("%s#%d  %d faces  after load: min wall %.1f ms, min cpu-scaled %.1f ms\n",
                  file.name.c_str(), part.solid_index, part.face_count, best_after_load_wall,
                  best_after_load_scaled);
      std::printf("  %-18s %9s %11s\n", "stage", "wall ms", "scaled ms");
      for (const std::string& stage : order) {
        std::printf("  %-18s %9.2f %11.2f\n", stage.c_str(), best_wall[stage],
                    best_scaled[stage]);
      }
      if (results.is_open()) results << first_text;
      if (rays) TimeRays(part, params, reps);
    }
  }
  return 0;
}

}  // namespace
}  // namespace shellseg::bench

int main(int argc, char** argv) { return shellseg::bench::Run(argc, argv); }
