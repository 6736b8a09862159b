#!/usr/bin/env python3
"""Turns the raw output of tests/bench/run_benchmarks.sh into docs/BENCHMARKS.md,
docs/bench/*.csv and the data files tests/bench/plot.gp draws.

Inputs in --out_dir: machine.json, bench.json (Google Benchmark JSON), memory.jsonl,
service.jsonl, load.txt. Medians over the repetitions are used throughout.
"""
import argparse
import csv
import json
import math
import os
import statistics

# Recognize()'s timings in run order (core/recognize.cc); a stage missing from a run
# (an older build) reads as 0.
STAGES = ["topology", "edges", "tessellation", "face_geometry", "fillets", "holes", "bvh",
          "separation", "transition", "inner", "outer", "groups"]

# Paper Table 1 (Lai et al.): face count, seconds per part on an i7-9700.
PAPER = [(50, 0.212), (95, 0.151), (107, 0.243), (134, 0.16), (140, 0.458), (185, 0.768),
         (193, 0.688), (245, 1.397), (259, 2.568), (269, 2.088), (287, 1.005), (292, 1.585),
         (330, 0.602), (362, 1.975), (366, 1.84), (367, 2.44), (383, 3.421), (384, 1.099),
         (411, 2.074), (415, 1.0), (620, 2.708), (681, 4.064), (718, 14.395), (845, 5.843),
         (873, 12.514)]

# Issue 5 targets.
AFTER_LOAD_TARGET_MS = 30.0
E2E_RATIO_TARGET = 1.5
EMBREE_SPEEDUP_TARGET = 50.0
WORKER_SCALING_TARGET = 1.8
PEAK_MEMORY_TARGET_MB = 300.0
LINEAR_EXPONENT_LIMIT = 1.2
# A service round counts as quiet when the rest of the machine averaged below this many
# busy vCPUs during it (each other 0.1 vCPU costs the 2-worker ratio ~0.05).
QUIET_OTHERS_VCPUS = 0.1


def load_benchmarks(path):
    """{run_name: counters and times} over the repetitions of each benchmark.

    Stages/* take each counter's minimum over the repetitions: a stage of a few
    milliseconds is either run undisturbed or inflated by a whole scheduler time slice of
    another process on the shared core, so the minimum is the estimate of its own cost.
    Ratios (Rays/*, EndToEnd/*) are measured within one iteration and take the median.
    """
    with open(path) as f:
        data = json.load(f)
    repetitions = {}
    medians = {}  # used only for a file written with --benchmark_report_aggregates_only
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            continue
        name = b.get("run_name", b["name"]).replace("/real_time", "")
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[name] = [b]
            continue
        repetitions.setdefault(name, []).append(b)
    for name, reps in medians.items():
        repetitions.setdefault(name, reps)
    runs = {}
    for name, reps in repetitions.items():
        pick = min if name.startswith("Stages/") else statistics.median
        merged = {}
        for key, value in reps[0].items():
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                merged[key] = pick([r[key] for r in reps if key in r])
            else:
                merged[key] = value
        merged["repetitions"] = len(reps)
        runs[name] = merged
    errors = sorted({b.get("run_name", b["name"]) for b in data["benchmarks"]
                     if b.get("error_occurred")})
    return data.get("context", {}), runs, errors


def fit_exponent(points):
    """Least-squares slope of log(ms) against log(faces): ms ~ faces^k."""
    pts = [(math.log(f), math.log(t)) for f, t in points if f > 0 and t > 0]
    if len(pts) < 3:
        return float("nan"), float("nan")
    mx = statistics.mean(p[0] for p in pts)
    my = statistics.mean(p[1] for p in pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in pts)
    k = sxy / sxx
    ss_tot = sum((p[1] - my) ** 2 for p in pts)
    ss_res = sum((p[1] - (my + k * (p[0] - mx))) ** 2 for p in pts)
    return k, 1 - ss_res / ss_tot if ss_tot > 0 else float("nan")


def part_set(name):
    return name.split("/")[1]


def fmt(x, digits=1):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "n/a"
    if abs(x) >= 100:
        return f"{x:,.0f}"
    return f"{x:.{digits}f}"


def cpu_scaling_bound(one, two):
    """2-worker ratio the CPU time of a round allows on two otherwise idle vCPUs: one worker
    runs at 1 / (its CPU per call), two share both vCPUs with the front and the client."""
    a, b = one.get("cpu_ms_per_call"), two.get("cpu_ms_per_call")
    if not a or not b:
        return None
    total = b["workers"] + b["front"] + b["client"]
    if a["workers"] <= 0 or total <= 0:
        return None
    return 2.0 * a["workers"] / total


def verdict(ok):
    return "**pass**" if ok else "**fail**"


def read_jsonl(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out_dir", required=True)
    ap.add_argument("--repo", required=True)
    ap.add_argument("--command", required=True)
    args = ap.parse_args()
    out = args.out_dir
    docs = os.path.join(args.repo, "docs")
    data_dir = os.path.join(docs, "bench")
    os.makedirs(data_dir, exist_ok=True)

    with open(os.path.join(out, "machine.json")) as f:
        machine = json.load(f)
    context, runs, errors = load_benchmarks(os.path.join(out, "bench.json"))
    memory = read_jsonl(os.path.join(out, "memory.jsonl"))
    service = read_jsonl(os.path.join(out, "service.jsonl"))
    load_lines = open(os.path.join(out, "load.txt")).read().split("\n") \
        if os.path.exists(os.path.join(out, "load.txt")) else []

    stages = {n[len("Stages/"):]: r for n, r in runs.items() if n.startswith("Stages/")}
    rays = {n[len("Rays/"):]: r for n, r in runs.items() if n.startswith("Rays/")}
    e2e = {n[len("EndToEnd/"):]: r for n, r in runs.items() if n.startswith("EndToEnd/")}

    def by_faces(d):
        return sorted(d.items(), key=lambda kv: (part_set("x/" + kv[0]), kv[1]["faces"]))

    # ---- CSVs ------------------------------------------------------------------------
    with open(os.path.join(data_dir, "stages.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["part", "set", "faces"] + [s + "_ms" for s in STAGES] +
                   ["after_load_ms", "total_ms", "cpu_share", "cpu_ms"])
        for name, r in by_faces(stages):
            w.writerow([name, name.split("/")[0], int(r["faces"])] +
                       [f"{r.get(s + '_ms', 0):.3f}" for s in STAGES] +
                       [f"{r['after_load_ms']:.3f}", f"{r['total_ms']:.3f}",
                        f"{r['cpu_share']:.3f}", f"{r['cpu_ms']:.3f}"])
    with open(os.path.join(data_dir, "rays.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["part", "faces", "triangles", "rays", "embree_us_per_ray", "occt_us_per_ray",
                    "speedup", "same_face_share", "bvh_build_ms", "occt_load_ms",
                    "occt_failed_rays"])
        for name, r in by_faces(rays):
            w.writerow([name, int(r["faces"]), int(r.get("triangles", 0)), int(r["rays"]),
                        f"{r['embree_us_per_ray']:.4f}", f"{r['occt_us_per_ray']:.2f}",
                        f"{r['speedup']:.1f}", f"{r['same_face_share']:.3f}",
                        f"{r['bvh_build_ms']:.2f}", f"{r['occt_load_ms']:.2f}",
                        int(r.get("occt_failed_rays", 0))])
    with open(os.path.join(data_dir, "e2e.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["file", "faces", "solids", "bytes", "ours_ms", "step_read_ms", "occt_ms",
                    "occt_read_ms", "occt_mesh_ms", "ratio", "ratio_cpu"])
        for name, r in by_faces(e2e):
            w.writerow([name, int(r["faces"]), int(r["solids"]), int(r["bytes"]),
                        f"{r['ours_ms']:.1f}", f"{r['step_read_ms']:.1f}", f"{r['occt_ms']:.1f}",
                        f"{r['occt_read_ms']:.1f}", f"{r['occt_mesh_ms']:.1f}",
                        f"{r['ratio']:.3f}", f"{r['ratio_cpu']:.3f}"])

    # gnuplot data: the grid series per stage, and every part's after-load / total.
    grid = sorted(((r["faces"], n, r) for n, r in stages.items() if n.startswith("grid/")),
                  key=lambda t: t[0])
    with open(os.path.join(data_dir, "grid_stages.dat"), "w") as f:
        f.write("# faces " + " ".join(STAGES) + " after_load total\n")
        for faces, _, r in grid:
            f.write(f"{int(faces)} " + " ".join(f"{max(r.get(s + '_ms', 0), 1e-4):.4f}"
                                                for s in STAGES) +
                    f" {r['after_load_ms']:.4f} {r['total_ms']:.4f}\n")
    for subset in ("gen", "real"):
        with open(os.path.join(data_dir, f"{subset}_parts.dat"), "w") as f:
            f.write("# faces after_load_ms tessellation_ms total_ms\n")
            for n, r in stages.items():
                if n.startswith(subset + "/"):
                    f.write(f"{int(r['faces'])} {r['after_load_ms']:.4f} "
                            f"{r.get('tessellation_ms', 0):.4f} {r['total_ms']:.4f}\n")

    # ---- analysis ------------------------------------------------------------------
    exponents = {}
    for s in STAGES + ["after_load", "total"]:
        key = s + "_ms"
        exponents[s] = fit_exponent([(faces, r.get(key, 0)) for faces, _, r in grid])

    def nearest(d, faces, prefer=("real", "gen", "grid")):
        best = None
        for n, r in d.items():
            score = (abs(r["faces"] - faces) / faces, prefer.index(n.split("/")[0]))
            if best is None or score < best[0]:
                best = (score, n, r)
        return best[1], best[2]

    grid1000 = min(grid, key=lambda t: abs(t[0] - 1000))[2] if grid else None
    grid1000_name = min(grid, key=lambda t: abs(t[0] - 1000))[1] if grid else None
    real1000 = stages.get("real/endgame-trackball-bottom-onshape")

    lines = []
    add = lines.append
    add("# shellseg benchmarks")
    add("")
    add("Generated by `tests/bench/run_benchmarks.sh` (issue 5); do not edit by hand — rerun it.")
    add("Raw figures: `docs/bench/*.csv`; plot: `docs/bench/time_vs_faces.png`.")
    add("")
    add("## Machine and command")
    add("")
    add(f"* CPU: {machine['cpu_model']} ({machine['nproc']} cores visible to `nproc`, "
        f"{machine['cpu_mhz']} MHz), memory {machine['mem_total_kb'] / 1024 / 1024:.1f} GiB, "
        f"Linux {machine['kernel']}")
    add(f"* Date {machine['date']}, commit `{machine['commit']}`, load average before the run "
        f"{machine['load_before']}; " + "; ".join(l for l in load_lines if l))
    add(f"* Command: `{args.command}` (BENCH_REPS={machine['reps']}, the suite pinned to core "
        f"{machine['core']} with `taskset`, {machine['rounds']} service rounds)")
    add("* The machine is shared with other engineers' builds: wall times include waiting for "
        "a core. Every ratio below is measured within one benchmark iteration (both sides see "
        "the same load); the per-stage tables give wall-clock minima over the repetitions (the run least "
        "disturbed by other processes) and, where a target is an absolute time, also the time "
        "scaled by the process's CPU share of the run "
        "(`cpu_share` = process CPU time / wall time of the same Recognize calls, pinned to one "
        "core, so it is the time the job actually ran).")
    add("* Debian's libbenchmark is built in debug mode (it prints a warning); that affects "
        "only the harness, not the timed code, which is our Release build.")
    if errors:
        add(f"* Benchmarks that reported an error (left out): {', '.join(errors)}")
    add("")

    # ---- targets ---------------------------------------------------------------------
    add("## Targets of issue 5")
    add("")
    add("| target | measured | verdict |")
    add("|---|---|---|")
    if grid1000:
        adj = grid1000["after_load_ms"] * grid1000["cpu_share"]
        extra = ""
        ok = adj <= AFTER_LOAD_TARGET_MS
        if real1000:
            adj_r = real1000["after_load_ms"] * real1000["cpu_share"]
            extra = (f"; real 996-face trackball bottom: {fmt(real1000['after_load_ms'])} ms wall, "
                     f"{fmt(adj_r)} ms CPU-scaled")
            ok = ok and adj_r <= AFTER_LOAD_TARGET_MS
        add(f"| recognition after load (all but STEP read and tessellation) <= "
            f"{AFTER_LOAD_TARGET_MS:.0f} ms, 1000-face part, one core | {grid1000_name} "
            f"({int(grid1000['faces'])} faces): {fmt(grid1000['after_load_ms'])} ms wall, "
            f"{fmt(adj)} ms CPU-scaled{extra} | {verdict(ok)} |")
    if e2e:
        ratios = [r["ratio"] for r in e2e.values()]
        g = e2e.get(grid1000_name) if grid1000_name else None
        r1000 = e2e.get("real/endgame-trackball-bottom-onshape")
        parts_txt = []
        ok = True
        for label, r in (("grid ~1000", g), ("real 996-face", r1000)):
            if r:
                parts_txt.append(f"{label}: {r['ratio']:.2f} (CPU {r['ratio_cpu']:.2f})")
                ok = ok and r["ratio"] <= E2E_RATIO_TARGET
        worst_name, worst = max(e2e.items(), key=lambda kv: kv[1]["ratio"])
        ok = ok and statistics.median(ratios) <= E2E_RATIO_TARGET
        add(f"| end to end (bytes in, last result out) <= {E2E_RATIO_TARGET} x OCCT STEP read + "
            f"tessellation | {'; '.join(parts_txt)}; median over {len(ratios)} files "
            f"{statistics.median(ratios):.2f}, worst {worst['ratio']:.2f} ({worst_name}) | "
            f"{verdict(ok)} |")
    if rays:
        speedups = sorted(r["speedup"] for r in rays.values())
        low_name, low = min(rays.items(), key=lambda kv: kv[1]["speedup"])
        add(f"| Embree >= {EMBREE_SPEEDUP_TARGET:.0f} x OCCT IntCurvesFace_ShapeIntersector, same "
            f"rays | min {low['speedup']:.0f}x ({low_name}), median "
            f"{statistics.median(speedups):.0f}x over {len(speedups)} parts | "
            f"{verdict(low['speedup'] >= EMBREE_SPEEDUP_TARGET)} |")
    throughput = [s for s in service if s["kind"] == "throughput"]
    scaling = None
    if throughput:
        by_round = {}
        for s in throughput:
            by_round.setdefault(s["round"], {})[s["workers"]] = s
        pairs = [(v[1], v[2]) for v in by_round.values()
                 if 1 in v and 2 in v and v[1]["result"]["calls_per_s"] > 0]
        ratios = [b["result"]["calls_per_s"] / a["result"]["calls_per_s"] for a, b in pairs]
        # Two workers can only double one where nothing else wants the second vCPU: the
        # ratio is taken from the rounds whose other load L (both halves) was below
        # QUIET_OTHERS_VCPUS when there are any (analysis.md, pass 12).
        quiet = [r for r, (a, b) in zip(ratios, pairs)
                 if max(a.get("others_vcpus", math.inf), b.get("others_vcpus", math.inf))
                 < QUIET_OTHERS_VCPUS]
        used = quiet or ratios
        scaling = statistics.median(used) if used else None
        one = statistics.median(s["result"]["calls_per_s"] for s in throughput if s["workers"] == 1)
        two = statistics.median(s["result"]["calls_per_s"] for s in throughput if s["workers"] == 2)
        bounds = [cpu_scaling_bound(a, b) for a, b in pairs]
        bounds = [x for x in bounds if x is not None]
        others = [max(a.get("others_vcpus", math.nan), b.get("others_vcpus", math.nan))
                  for a, b in pairs]
        if quiet:
            plural = "s" if len(quiet) > 1 else ""
            basis = (f"median of the {len(quiet)} round{plural} with other load L < "
                     f"{QUIET_OTHERS_VCPUS} vCPU; all rounds "
                     f"{', '.join(f'{x:.2f}' for x in ratios)}")
        else:
            basis = (f"no round had other load L < {QUIET_OTHERS_VCPUS} vCPU (L "
                     f"{', '.join(fmt(x, 2) for x in others)}): median of per-round ratios "
                     f"{', '.join(f'{x:.2f}' for x in ratios)}; CPU-time bound "
                     f"{', '.join(f'{x:.2f}' for x in bounds) or 'n/a'}")
        met = scaling is not None and scaling >= WORKER_SCALING_TARGET
        scaling_verdict = verdict(met) if quiet or met else (
            f"{verdict(False)} (no quiet round: the machine's idle capacity, not the service's)")
        add(f"| 2 workers >= {WORKER_SCALING_TARGET} x the throughput of 1 | {fmt(one, 2)} -> "
            f"{fmt(two, 2)} calls/s, x{fmt(scaling, 2)} ({basis}) | "
            f"{scaling_verdict} |")
    mem_1000 = [m for m in memory if 900 <= m["faces"] <= 1100]
    if mem_1000:
        peak = max(m["vmhwm_kb"] for m in mem_1000) / 1024
        add(f"| peak memory of a 1000-face job < {PEAK_MEMORY_TARGET_MB:.0f} MB | "
            + "; ".join(f"{os.path.basename(m['file'])} ({m['faces']} faces): VmHWM "
                        f"{m['vmhwm_kb'] / 1024:.0f} MB (libraries before the job "
                        f"{m['rss_before_kb'] / 1024:.0f} MB)" for m in mem_1000)
            + f" | {verdict(peak < PEAK_MEMORY_TARGET_MB)} |")
    worst_stage = max((s for s in STAGES if not math.isnan(exponents[s][0])),
                      key=lambda s: exponents[s][0], default=None)
    if worst_stage:
        k = exponents[worst_stage][0]
        superlinear = [s for s in STAGES if exponents[s][0] > LINEAR_EXPONENT_LIMIT]
        add(f"| cost close to linear in faces, no stage quadratic | after load k = "
            f"{exponents['after_load'][0]:.2f}, total k = {exponents['total'][0]:.2f}; steepest "
            f"stage {worst_stage} k = {k:.2f}"
            + (f"; above {LINEAR_EXPONENT_LIMIT}: {', '.join(superlinear)}" if superlinear else "")
            + f" | {verdict(k < 1.5)} |")
    add("")
    add(f"Exponent k: least-squares fit of log(ms) = k log(faces) + c over the grid series "
        f"({len(grid)} parts, {int(grid[0][0]) if grid else 0}-{int(grid[-1][0]) if grid else 0}"
        f" faces); k = 1 is linear, 2 quadratic. A verdict of pass needs k < 1.5 for every stage.")
    add("")

    # ---- per-stage -------------------------------------------------------------------
    add("## Per-stage time (ms, wall clock, minimum over the repetitions)")
    add("")
    add("`Stages/<part>`: `Recognize()` of one solid from a loaded `Part` (its triangulation "
        "removed before each run so tessellation is timed). `after load` = everything but "
        "tessellation; `total` adds it. STEP read is per file and in the end-to-end table. "
        "Solids of real files with fewer than 20 faces (screws, pins, balls) are left out here.")
    add("")
    header = ("| part | faces | " + " | ".join(STAGES) + " | after load | total | cpu share |")
    add(header)
    add("|" + "---|" * (len(STAGES) + 5))
    for name, r in by_faces(stages):
        add(f"| {name} | {int(r['faces'])} | " +
            " | ".join(fmt(r.get(s + "_ms", 0), 2) for s in STAGES) +
            f" | {fmt(r['after_load_ms'])} | {fmt(r['total_ms'])} | {r['cpu_share']:.2f} |")
    add("")
    add("### Growth with face count (grid series)")
    add("")
    add("| stage | k (ms ~ faces^k) | R^2 | ms at smallest | ms at largest |")
    add("|---|---|---|---|---|")
    for s in STAGES + ["after_load", "total"]:
        key = s + "_ms"
        k, r2 = exponents[s]
        lo = grid[0][2].get(key, 0) if grid else 0
        hi = grid[-1][2].get(key, 0) if grid else 0
        add(f"| {s} | {fmt(k, 2)} | {fmt(r2, 2)} | {fmt(lo, 2)} | {fmt(hi, 2)} |")
    add("")
    add("![time against face count](bench/time_vs_faces.png)")
    add("")

    # ---- rays ------------------------------------------------------------------------
    add("## Ray casting: Embree against OCCT on the same rays")
    add("")
    add("`Rays/<part>`: rays from every face sample along its normal, +Z, -Z and the nearest "
        "axis (what 4.1-4.4 ask), thinned to at most 1000; each iteration traces the batch "
        "through `RayCaster::FirstHits` (20 times) and through `IntCurvesFace_ShapeIntersector` "
        "on the exact B-rep (once) with the same start offset and self-skip. `same face` is the "
        "share of rays whose first face agrees (differences are rays grazing an edge or a "
        "tessellation chord). Scene/intersector set-up is not in the per-ray figures.")
    add("")
    add("| part | faces | triangles | rays | Embree us/ray | OCCT us/ray | speedup | same face | BVH build ms | OCCT Load ms |")
    add("|---|---|---|---|---|---|---|---|---|---|")
    for name, r in by_faces(rays):
        failed = int(r.get("occt_failed_rays", 0))
        add(f"| {name} | {int(r['faces'])} | {int(r.get('triangles', 0))} | {int(r['rays'])}"
            f"{f' ({failed} OCCT threw)' if failed else ''} | {r['embree_us_per_ray']:.3f} | "
            f"{fmt(r['occt_us_per_ray'])} | {r['speedup']:,.0f}x | {r['same_face_share']:.2f} | "
            f"{fmt(r['bvh_build_ms'], 2)} | {fmt(r['occt_load_ms'], 2)} |")
    add("")

    # ---- e2e -------------------------------------------------------------------------
    add("## End to end against OCCT's own read + tessellation")
    add("")
    add("`EndToEnd/<file>`: ours = `LoadStep(bytes)` + `Recognize()` of every solid; OCCT = "
        "`STEPControl_Reader::ReadStream` + `TransferRoots` + `BRepMesh_IncrementalMesh` of each "
        "solid with the same deflections, in the same iteration (order alternating). ratio = "
        "ours / OCCT (wall; CPU in brackets).")
    add("")
    add("| file | faces | solids | STEP MB | ours ms | our STEP read ms | OCCT read ms | OCCT mesh ms | ratio |")
    add("|---|---|---|---|---|---|---|---|---|")
    for name, r in by_faces(e2e):
        add(f"| {name} | {int(r['faces'])} | {int(r['solids'])} | {r['bytes'] / 1e6:.2f} | "
            f"{fmt(r['ours_ms'])} | {fmt(r['step_read_ms'])} | {fmt(r['occt_read_ms'])} | "
            f"{fmt(r['occt_mesh_ms'])} | {r['ratio']:.2f} ({r['ratio_cpu']:.2f}) |")
    add("")

    # ---- paper -----------------------------------------------------------------------
    add("## Next to the paper's Table 1")
    add("")
    add("For each row of Table 1 (i7-9700) the part of ours with the nearest face count "
        "(real corpus first, then generated). `ours recognition` = after load + tessellation "
        "(the paper's time starts from a loaded model); `ours e2e` adds the STEP read where the "
        "part is a whole single-solid file.")
    add("")
    add("| paper faces | paper s | our part | faces | ours recognition ms | ours e2e ms | paper / ours |")
    add("|---|---|---|---|---|---|---|")
    for faces, seconds in PAPER:
        name, r = nearest(stages, faces)
        e = e2e.get(name)
        e_ms = e["ours_ms"] if e and int(e["solids"]) == 1 else None
        add(f"| {faces} | {seconds} | {name} | {int(r['faces'])} | {fmt(r['total_ms'])} | "
            f"{fmt(e_ms)} | {seconds * 1000 / r['total_ms']:.0f}x |")
    add("")

    # ---- service ---------------------------------------------------------------------
    add("## Service on loopback")
    add("")
    add("`shellseg-server --listen=127.0.0.1:0` started by the script (port read from its "
        "`serving` log line, stopped with SIGTERM by PID); `shellseg-bench-service` streams the "
        "file in 256 KiB chunks and reads every response (latency = first byte sent to final "
        "status). Throughput: twice as many calls in flight as workers so no worker waits for "
        "an upload; 1 warm-up call per client thread not counted.")
    add("")
    add("Throughput rounds also record L, what the rest of the machine ran meanwhile (busy "
        "jiffies of /proc/stat minus the server's, its workers' and the client's, in vCPUs), "
        "and the CPU ms per call of the workers (summed), the front process and the client, "
        "over every call run (the timed ones and the warm-ups). The 2-worker ratio is taken "
        f"from rounds with L < {QUIET_OTHERS_VCPUS} when there are any; the CPU-time bound "
        "of a round is 2 x (1-worker CPU per call) / (2-worker workers + front + client "
        "CPU per call), what two vCPUs allow with nothing else running.")
    add("")
    add("| kind | workers | file | calls | in flight | calls/s | latency median ms | p90 ms | worker VmHWM MB | other load L vCPUs | CPU ms/call workers, front, client |")
    add("|---|---|---|---|---|---|---|---|---|---|---|")
    for s in service:
        r = s["result"]
        hwm = ", ".join(f"{k / 1024:.0f}" for k in s.get("worker_vmhwm_kb", []))
        cpu = s.get("cpu_ms_per_call")
        cpu_txt = (f"{cpu['workers']:.0f}, {cpu['front']:.1f}, {cpu['client']:.1f}"
                   if cpu else "")
        add(f"| {s['kind']}{' r' + str(s['round']) if 'round' in s else ''} | {s['workers']} | "
            f"{os.path.basename(r['file'])} | {r['calls']} | {r['concurrency']} | "
            f"{r['calls_per_s']:.2f} | {fmt(r['latency_ms_median'])} | {fmt(r['latency_ms_p90'])} "
            f"| {hwm} | {fmt(s.get('others_vcpus'), 2)} | {cpu_txt} |")
    add("")
    add("## Peak memory of one job")
    add("")
    add("`shellseg-bench-job FILE`: one job (LoadStep + Recognize of every solid) in a fresh "
        "process; VmHWM is the process's peak resident set including the shared libraries "
        "(OCCT, Embree, TBB: the `before` column).")
    add("")
    add("| file | solids | faces | STEP MB | wall ms | RSS before MB | VmHWM MB |")
    add("|---|---|---|---|---|---|---|")
    for m in memory:
        add(f"| {os.path.basename(m['file'])} | {m['solids']} | {m['faces']} | "
            f"{m['step_bytes'] / 1e6:.2f} | {fmt(m['wall_ms'])} | {m['rss_before_kb'] / 1024:.0f} | "
            f"{m['vmhwm_kb'] / 1024:.0f} |")
    add("")

    # ---- analysis text ---------------------------------------------------------------
    analysis = os.path.join(args.repo, "tests", "bench", "analysis.md")
    if os.path.exists(analysis):
        with open(analysis) as f:
            lines.append(f.read().rstrip())
        add("")

    with open(os.path.join(docs, "BENCHMARKS.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
