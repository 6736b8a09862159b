// shellseg-bench: Google Benchmark suite of the recognizer (issue 5).
//
//   Stages/<set>/<part>[#solid]   Recognize() of one solid after load, per-stage ms as
//                                 counters (topology ... groups, paper Fig. 4 order);
//   Rays/<set>/<part>[#solid]     the same batch of face-sample rays through Embree
//                                 (RayCaster::FirstHits) and OCCT's exact
//                                 IntCurvesFace_ShapeIntersector, timed in the same
//                                 iteration: counter `speedup` = OCCT / Embree per ray;
//   EndToEnd/<set>/<part>         bytes -> LoadStep -> Recognize every solid, against
//                                 OCCT's own STEP read + BRepMesh of the same bytes in
//                                 the same iteration: counter `ratio` = ours / OCCT.
//
// Our flags (before the Google Benchmark ones):
//   --sets=grid,gen,real      which parts (tests/bench/bench_parts.h)
//   --grid_faces=50,...,2000  target face counts of the grid trays
//   --corpus_dir=DIR          real corpus (default <source>/../shared/corpus/real)
//   --min_solid_faces=20      solids of real files with fewer faces (screws, pins) are
//                             left out of Stages and Rays (EndToEnd reads them anyway)
//   --max_rays=1000           rays per part in Rays
//   --write_parts=DIR         also write the grid and gen parts as DIR/<set>-<name>.step
//                             (for the service and memory runs of run_benchmarks.sh)
// tests/bench/run_benchmarks.sh runs it pinned to one core and writes docs/BENCHMARKS.md.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <BRepTools.hxx>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"
#include "absl/strings/str_split.h"
#include "benchmark/benchmark.h"
#include "core/face_rays.h"
#include "core/model.h"
#include "core/params.h"
#include "core/ray_caster.h"
#include "core/recognition.h"
#include "core/step_loader.h"
#include "tests/bench/bench_parts.h"
#include "tests/bench/occt_baseline.h"

namespace shellseg::bench {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// CPU time of the whole process (every thread, Embree's TBB workers too), ms. On a
// shared machine wall time includes waiting for a core; run pinned to one core, the
// process CPU time is the time the job actually ran.
double ProcessCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

struct Options {
  std::vector<std::string> sets = {"grid", "gen", "real"};
  std::vector<int> grid_faces = {50, 100, 200, 500, 1000, 2000};
  std::string corpus_dir = std::string(SHELLSEG_SOURCE_DIR) + "/../shared/corpus/real";
  int min_solid_faces = 20;
  int max_rays = 1000;
  std::string write_parts;
};

// A benchmark file read once; Stages and Rays reuse its solids (BRepTools::Clean
// drops the previous run's triangulation so every run tessellates afresh).
struct LoadedFile {
  BenchFile file;
  LoadedStep loaded;
  int faces = 0;
};

// ---------------------------------------------------------------------------------

void BM_Stages(benchmark::State& state, Part* part) {
  const Params params;
  std::map<std::string, double> stage_ms;
  double tessellation_ms = 0, total_ms = 0, cpu_ms = 0, wall_ms = 0;
  int64_t runs = 0;
  for (auto _ : state) {
    state.PauseTiming();
    BRepTools::Clean(part->shape);
    state.ResumeTiming();
    const double cpu0 = ProcessCpuMs();
    const auto t0 = Clock::now();
    absl::StatusOr<Recognition> result = Recognize(*part, params);
    cpu_ms += ProcessCpuMs() - cpu0;
    wall_ms += MsSince(t0);
    if (!result.ok()) {
      state.SkipWithError(std::string(result.status().message()).c_str());
      return;
    }
    for (const StageTiming& t : result->timings) {
      stage_ms[t.stage] += t.ms;
      total_ms += t.ms;
      if (t.stage == "tessellation") tessellation_ms += t.ms;
    }
    ++runs;
  }
  if (runs == 0) return;
  for (const auto& [stage, ms] : stage_ms) state.counters[stage + "_ms"] = ms / runs;
  state.counters["faces"] = part->face_count;
  state.counters["total_ms"] = total_ms / runs;
  // The issue's "recognition after load": everything but STEP read and tessellation.
  state.counters["after_load_ms"] = (total_ms - tessellation_ms) / runs;
  // Share of the wall time the process was on a core (1 on an idle machine); stage
  // times x cpu_share estimate what they would be without other load.
  state.counters["cpu_ms"] = cpu_ms / runs;
  state.counters["cpu_share"] = wall_ms > 0 ? std::min(1.0, cpu_ms / wall_ms) : 1.0;
}

// Rays the recognizer actually asks: from every face sample along its normal, +Z, -Z
// and the axis nearest the normal (4.1-4.4), thinned evenly to at most `max_rays`.
std::vector<Ray> SampleRays(const Model& model, int max_rays) {
  std::vector<Ray> rays;
  for (int f = 0; f < model.FaceCount(); ++f) {
    for (const FaceSample& s : model.face(f).samples) {
      const RayDir axis = ClosestAxis(s.normal);
      for (const Vec3& d : {s.normal, Vec3{0, 0, 1}, Vec3{0, 0, -1}, AxisVector(axis)}) {
        rays.push_back(Ray{s.point, d, f});
      }
    }
  }
  if (static_cast<int>(rays.size()) <= max_rays) return rays;
  std::vector<Ray> thinned;
  const double stride = static_cast<double>(rays.size()) / max_rays;
  for (int i = 0; i < max_rays; ++i) thinned.push_back(rays[static_cast<size_t>(i * stride)]);
  return thinned;
}

void BM_Rays(benchmark::State& state, Part* part, int max_rays) {
  const Params params;
  BRepTools::Clean(part->shape);
  absl::StatusOr<std::unique_ptr<Model>> model = Model::Build(part->shape, params);
  if (!model.ok()) {
    state.SkipWithError(std::string(model.status().message()).c_str());
    return;
  }
  auto t0 = Clock::now();
  absl::StatusOr<std::unique_ptr<RayCaster>> caster = RayCaster::Build(**model);
  const double bvh_ms = MsSince(t0);
  if (!caster.ok()) {
    state.SkipWithError(std::string(caster.status().message()).c_str());
    return;
  }
  const std::vector<Ray> rays = SampleRays(**model, max_rays);
  t0 = Clock::now();
  absl::StatusOr<std::unique_ptr<OcctFirstHit>> occt_or = OcctFirstHit::Create(**model, **caster);
  const double occt_load_ms = MsSince(t0);
  if (!occt_or.ok()) {
    state.SkipWithError(std::string(occt_or.status().message()).c_str());
    return;
  }
  OcctFirstHit& occt = **occt_or;

  // Embree is repeated so its share of the iteration is timed well above clock noise.
  constexpr int kEmbreeRepeats = 20;
  std::vector<RayHit> embree_hits(rays.size()), occt_hits(rays.size());
  double embree_s = 0, occt_s = 0;
  int64_t iterations = 0;
  for (auto _ : state) {
    t0 = Clock::now();
    for (int r = 0; r < kEmbreeRepeats; ++r) {
      (*caster)->FirstHits(rays, absl::MakeSpan(embree_hits));
      benchmark::DoNotOptimize(embree_hits.data());
    }
    embree_s += MsSince(t0) / 1000 / kEmbreeRepeats;
    t0 = Clock::now();
    for (size_t i = 0; i < rays.size(); ++i) occt_hits[i] = occt(rays[i]);
    occt_s += MsSince(t0) / 1000;
    ++iterations;
  }
  if (iterations == 0 || rays.empty()) return;
  int agree = 0;
  for (size_t i = 0; i < rays.size(); ++i) agree += embree_hits[i].face == occt_hits[i].face;
  const double per_ray = 1.0 / (static_cast<double>(rays.size()) * iterations);
  state.counters["faces"] = part->face_count;
  state.counters["rays"] = static_cast<double>(rays.size());
  state.counters["triangles"] = static_cast<double>((*model)->mesh().TriangleCount());
  state.counters["embree_us_per_ray"] = embree_s * 1e6 * per_ray;
  state.counters["occt_us_per_ray"] = occt_s * 1e6 * per_ray;
  state.counters["speedup"] = occt_s / embree_s;
  state.counters["same_face_share"] = static_cast<double>(agree) / rays.size();
  state.counters["bvh_build_ms"] = bvh_ms;
  state.counters["occt_load_ms"] = occt_load_ms;
  state.counters["occt_failed_rays"] = static_cast<double>(occt.failed_rays()) / iterations;
}

void BM_EndToEnd(benchmark::State& state, const LoadedFile* file) {
  const Params params;
  double ours_ms = 0, read_ms = 0, occt_ms = 0, occt_read_ms = 0, occt_mesh_ms = 0;
  double ours_cpu_ms = 0, occt_cpu_ms = 0;
  int64_t runs = 0;
  for (auto _ : state) {
    // Alternate which side goes first so neither always runs on a warm cache.
    for (int half = 0; half < 2; ++half) {
      if ((half == 0) == (runs % 2 == 0)) {
        const double cpu0 = ProcessCpuMs();
        const auto t0 = Clock::now();
        absl::StatusOr<LoadedStep> loaded = LoadStep(file->file.step);
        if (!loaded.ok()) {
          state.SkipWithError(std::string(loaded.status().message()).c_str());
          return;
        }
        for (const Part& part : loaded->parts) {
          absl::StatusOr<Recognition> result = Recognize(part, params);
          if (!result.ok()) {
            state.SkipWithError(std::string(result.status().message()).c_str());
            return;
          }
          benchmark::DoNotOptimize(result->faces.data());
        }
        ours_ms += MsSince(t0);
        ours_cpu_ms += ProcessCpuMs() - cpu0;
        read_ms += loaded->read_ms + loaded->transfer_ms;
      } else {
        const double cpu0 = ProcessCpuMs();
        absl::StatusOr<OcctReadAndMeshTimes> occt = OcctReadAndMesh(file->file.step, params);
        occt_cpu_ms += ProcessCpuMs() - cpu0;
        if (!occt.ok()) {
          state.SkipWithError(std::string(occt.status().message()).c_str());
          return;
        }
        occt_ms += occt->total_ms();
        occt_read_ms += occt->read_ms;
        occt_mesh_ms += occt->mesh_ms;
      }
    }
    ++runs;
  }
  if (runs == 0) return;
  state.counters["faces"] = file->faces;
  state.counters["solids"] = static_cast<double>(file->loaded.parts.size());
  state.counters["bytes"] = static_cast<double>(file->file.step.size());
  state.counters["ours_ms"] = ours_ms / runs;
  state.counters["step_read_ms"] = read_ms / runs;
  state.counters["occt_ms"] = occt_ms / runs;
  state.counters["occt_read_ms"] = occt_read_ms / runs;
  state.counters["occt_mesh_ms"] = occt_mesh_ms / runs;
  state.counters["ratio"] = ours_ms / occt_ms;
  state.counters["ours_cpu_ms"] = ours_cpu_ms / runs;
  state.counters["occt_cpu_ms"] = occt_cpu_ms / runs;
  state.counters["ratio_cpu"] = ours_cpu_ms / occt_cpu_ms;
}

// ---------------------------------------------------------------------------------

bool TakeFlag(const std::string& arg, const std::string& name, std::string* value) {
  const std::string prefix = "--" + name + "=";
  if (arg.rfind(prefix, 0) != 0) return false;
  *value = arg.substr(prefix.size());
  return true;
}

// Removes our flags from argv (Google Benchmark rejects flags it does not know).
bool ParseOptions(int* argc, char** argv, Options* options) {
  int kept = 1;
  for (int i = 1; i < *argc; ++i) {
    const std::string arg = argv[i];
    std::string value;
    if (TakeFlag(arg, "sets", &value)) {
      options->sets = absl::StrSplit(value, ',', absl::SkipEmpty());
    } else if (TakeFlag(arg, "grid_faces", &value)) {
      options->grid_faces.clear();
      for (absl::string_view v : absl::StrSplit(value, ',', absl::SkipEmpty())) {
        int n = 0;
        if (!absl::SimpleAtoi(v, &n) || n < 20) {
          std::cerr << "shellseg-bench: --grid_faces wants integers >= 20, got " << v << "\n";
          return false;
        }
        options->grid_faces.push_back(n);
      }
    } else if (TakeFlag(arg, "corpus_dir", &value)) {
      options->corpus_dir = value;
    } else if (TakeFlag(arg, "min_solid_faces", &value)) {
      if (!absl::SimpleAtoi(value, &options->min_solid_faces)) return false;
    } else if (TakeFlag(arg, "max_rays", &value)) {
      if (!absl::SimpleAtoi(value, &options->max_rays) || options->max_rays < 1) return false;
    } else if (TakeFlag(arg, "write_parts", &value)) {
      options->write_parts = value;
    } else {
      argv[kept++] = argv[i];
    }
  }
  *argc = kept;
  return true;
}

bool Wants(const Options& options, const std::string& set) {
  return std::find(options.sets.begin(), options.sets.end(), set) != options.sets.end();
}

int Main(int argc, char** argv) {
  Options options;
  if (!ParseOptions(&argc, argv, &options)) return 2;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;

  std::vector<BenchFile> files;
  if (Wants(options, "grid")) {
    absl::StatusOr<std::vector<BenchFile>> grid = GridFiles(options.grid_faces);
    if (!grid.ok()) {
      std::cerr << "shellseg-bench: " << grid.status() << "\n";
      return 1;
    }
    for (BenchFile& f : *grid) files.push_back(std::move(f));
  }
  if (Wants(options, "gen")) {
    for (BenchFile& f : GenFiles()) files.push_back(std::move(f));
  }
  if (Wants(options, "real")) {
    absl::StatusOr<std::vector<BenchFile>> real = CorpusFiles(options.corpus_dir);
    if (!real.ok()) {
      std::cerr << "shellseg-bench: " << real.status() << "\n";
      return 1;
    }
    for (BenchFile& f : *real) files.push_back(std::move(f));
  }
  if (!options.write_parts.empty()) {
    std::filesystem::create_directories(options.write_parts);
    for (const BenchFile& f : files) {
      if (f.set == "real") continue;  // already files
      const std::string path = absl::StrCat(options.write_parts, "/",
                                            absl::StrReplaceAll(f.name, {{"/", "-"}}), ".step");
      std::ofstream(path, std::ios::binary) << f.step;
    }
  }

  // Loaded once here; the benchmarks hold pointers into this vector until exit.
  std::vector<std::unique_ptr<LoadedFile>> loaded_files;
  for (BenchFile& f : files) {
    absl::StatusOr<LoadedStep> loaded = LoadStep(f.step);
    if (!loaded.ok()) {
      std::cerr << "shellseg-bench: skipping " << f.name << ": " << loaded.status() << "\n";
      continue;
    }
    auto lf = std::make_unique<LoadedFile>();
    lf->file = std::move(f);
    lf->loaded = *std::move(loaded);
    for (const Part& p : lf->loaded.parts) lf->faces += p.face_count;
    loaded_files.push_back(std::move(lf));
  }

  for (const auto& lf : loaded_files) {
    const bool several = lf->loaded.parts.size() > 1;
    for (Part& part : lf->loaded.parts) {
      if (lf->file.set == "real" && part.face_count < options.min_solid_faces) continue;
      const std::string name =
          several ? absl::StrCat(lf->file.name, "#", part.solid_index) : lf->file.name;
      benchmark::RegisterBenchmark(("Stages/" + name).c_str(), BM_Stages, &part)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
      benchmark::RegisterBenchmark(("Rays/" + name).c_str(), BM_Rays, &part, options.max_rays)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
  for (const auto& lf : loaded_files) {
    benchmark::RegisterBenchmark(("EndToEnd/" + lf->file.name).c_str(), BM_EndToEnd, lf.get())
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace
}  // namespace shellseg::bench

int main(int argc, char** argv) { return shellseg::bench::Main(argc, argv); }
