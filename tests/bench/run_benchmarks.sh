#!/usr/bin/env bash
# Runs every benchmark of issue 5 and writes docs/BENCHMARKS.md, docs/bench/*.csv and
# docs/bench/time_vs_faces.png.
#
#   tests/bench/run_benchmarks.sh [BUILD_DIR]      (default: build)
#
# Environment: BENCH_REPS (Google Benchmark repetitions, default 3; medians are
# reported), BENCH_CORE (the core shellseg-bench is pinned to, default 1),
# BENCH_ROUNDS (service rounds per worker count, default 3), BENCH_SKIP_BUILD=1,
# BENCH_OUT (raw output directory, default BUILD_DIR/bench-out), BENCH_SUITE_ARGS
# (extra shellseg-bench flags, e.g. "--sets=grid" for a quick check).
#
# Steps: build the bench targets and the server; shellseg-bench pinned to one core
# (stages, Embree vs OCCT rays, end to end vs OCCT read+mesh); one job's peak memory in
# a fresh process; shellseg-server on a free loopback port with 1 and then 2 workers
# (latency, throughput, the workers' VmHWM), stopped by PID; the report.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$(realpath -m "${1:-${repo}/build}")"
reps="${BENCH_REPS:-3}"
core="${BENCH_CORE:-1}"
rounds="${BENCH_ROUNDS:-3}"
out="$(realpath -m "${BENCH_OUT:-${build}/bench-out}")"
mkdir -p "${out}"
server_pid=""

stop_server() {
  if [[ -n "${server_pid}" ]] && kill -0 "${server_pid}" 2>/dev/null; then
    kill -TERM "${server_pid}" 2>/dev/null || true
    for _ in $(seq 1 100); do
      kill -0 "${server_pid}" 2>/dev/null || break
      sleep 0.1
    done
    kill -KILL "${server_pid}" 2>/dev/null || true
    wait "${server_pid}" 2>/dev/null || true
  fi
  server_pid=""
}
trap stop_server EXIT

if [[ "${BENCH_SKIP_BUILD:-0}" != 1 ]]; then
  cmake -S "${repo}" -B "${build}" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "${build}" -j2 --target shellseg-bench shellseg-bench-job \
    shellseg-bench-service shellseg-server
fi
bench="${build}/tests/bench/shellseg-bench"
job="${build}/tests/bench/shellseg-bench-job"
client="${build}/tests/bench/shellseg-bench-service"
server="${build}/server/shellseg-server"
corpus="${repo}/../shared/corpus/real"

# --- the machine -------------------------------------------------------------------
{
  echo "{"
  echo "  \"nproc\": $(nproc),"
  echo "  \"cpu_model\": \"$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')\","
  echo "  \"cpu_mhz\": \"$(grep -m1 'cpu MHz' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')\","
  echo "  \"mem_total_kb\": $(awk '/MemTotal/ {print $2}' /proc/meminfo),"
  echo "  \"kernel\": \"$(uname -r)\","
  echo "  \"load_before\": \"$(cut -d' ' -f1-3 /proc/loadavg)\","
  echo "  \"date\": \"$(date -u +%Y-%m-%dT%H:%M:%SZ)\","
  echo "  \"commit\": \"$(git -C "${repo}" rev-parse --short HEAD)\","
  echo "  \"reps\": ${reps}, \"core\": ${core}, \"rounds\": ${rounds}"
  echo "}"
} >"${out}/machine.json"

# --- Google Benchmark suite, pinned to one core ----------------------------------------
echo "== shellseg-bench (pinned to core ${core}, ${reps} repetitions)" >&2
taskset -c "${core}" "${bench}" --corpus_dir="${corpus}" --write_parts="${out}/parts" \
  --benchmark_repetitions="${reps}" --benchmark_min_time=0.2 \
  --benchmark_display_aggregates_only=true \
  --benchmark_out="${out}/bench.json" --benchmark_out_format=json ${BENCH_SUITE_ARGS:-} \
  >"${out}/bench.txt"
echo "load_after_suite $(cut -d' ' -f1-3 /proc/loadavg)" >"${out}/load.txt"

# --- peak memory of one job in a fresh process --------------------------------------------
echo "== peak memory" >&2
: >"${out}/memory.jsonl"
for f in "${out}/parts/grid-1000.step" "${out}/parts/grid-2000.step" \
         "${corpus}/endgame-trackball-bottom-onshape.step" \
         "${corpus}/ploopy-adept-trackball-rev3-solidworks.step"; do
  [[ -f "${f}" ]] && taskset -c "${core}" "${job}" "${f}" >>"${out}/memory.jsonl"
done

# --- the service on loopback -------------------------------------------------------------
# Starts shellseg-server with $1 workers on a free port; sets server_pid and port.
source "$(dirname "${BASH_SOURCE[0]}")/server_lib.sh"
start_server() { start_server_on_free_port "${server}" "$1" "${out}/server-$1.log"; }

# VmHWM (kB) of each worker process of the running server.
worker_hwm() {
  local children
  children="$(pgrep -P "${server_pid}" || true)"
  for c in ${children}; do
    awk '/VmHWM/ {print $2}' "/proc/${c}/status" 2>/dev/null || true
  done | paste -sd, -
}

# "utime stime" jiffies of a process, and the busy and total jiffies of the whole machine
# (all vCPUs; idle and iowait are not busy), as tests/bench/cpu_per_call.sh reads them.
proc_cpu() { awk '{print $14 + $15}' "/proc/$1/stat" 2>/dev/null || echo 0; }
machine_busy() { awk '/^cpu / {print $2 + $3 + $4 + $7 + $8 + $9, $2 + $3 + $4 + $5 + $6 + $7 + $8 + $9}' /proc/stat; }
tick="$(getconf CLK_TCK)"

echo "== service" >&2
service_part="${out}/parts/grid-500.step"
latency_parts=("${out}/parts/grid-1000.step" "${corpus}/framework-fl13-top-cover-creo.step")
: >"${out}/service.jsonl"
for round in $(seq 1 "${rounds}"); do
  for workers in 1 2; do
    start_server "${workers}"
    # The round's CPU, per process, and what the rest of the machine ran meanwhile (L,
    # vCPUs: busy jiffies minus ours over the wall jiffies of one vCPU). Two workers
    # can only double one if nothing else wants the second vCPU (analysis.md, pass 12).
    worker_pids="$(pgrep -P "${server_pid}" | paste -sd' ' - || true)"
    front0="$(proc_cpu "${server_pid}")"
    workers0=0
    for p in ${worker_pids}; do workers0=$((workers0 + $(proc_cpu "${p}"))); done
    read -r busy0 all0 <<<"$(machine_busy)"
    # Twice as many calls in flight as workers, so a worker never waits for an upload.
    result="$(/usr/bin/time -f "%U %S" -o "${out}/client.time" \
      "${client}" --server="127.0.0.1:${port}" --calls=$((6 * workers)) \
      --concurrency=$((2 * workers)) --warmup=1 "${service_part}")"
    read -r busy1 all1 <<<"$(machine_busy)"
    front1="$(proc_cpu "${server_pid}")"
    workers1=0
    for p in ${worker_pids}; do workers1=$((workers1 + $(proc_cpu "${p}"))); done
    # Per call of every call run (the timed ones and one warm-up per client thread), ms.
    cpu="$(awk -v n=$((6 * workers + 2 * workers)) -v t="${tick}" -v v="$(nproc)" \
      -v f=$((front1 - front0)) -v w=$((workers1 - workers0)) -v b=$((busy1 - busy0)) \
      -v a=$((all1 - all0)) -v c="$(awk '{print $1 + $2}' "${out}/client.time")" \
      'BEGIN {printf "\"others_vcpus\": %.3f, \"cpu_ms_per_call\": {\"workers\": %.1f, \"front\": %.1f, \"client\": %.1f}",
              (b - f - w - c * t) / (a / v), 1000 * w / t / n, 1000 * f / t / n, 1000 * c / n}')"
    echo "{\"kind\": \"throughput\", \"workers\": ${workers}, \"round\": ${round}, \"result\": ${result}, \"worker_vmhwm_kb\": [$(worker_hwm)], ${cpu}}" >>"${out}/service.jsonl"
    if [[ "${workers}" == 1 && "${round}" == 1 ]]; then
      for p in "${latency_parts[@]}"; do
        result="$("${client}" --server="127.0.0.1:${port}" --calls=5 --concurrency=1 \
          --warmup=1 "${p}")"
        echo "{\"kind\": \"latency\", \"workers\": 1, \"result\": ${result}, \"worker_vmhwm_kb\": [$(worker_hwm)]}" >>"${out}/service.jsonl"
      done
    fi
    stop_server
  done
done
echo "load_after_service $(cut -d' ' -f1-3 /proc/loadavg)" >>"${out}/load.txt"

# --- the report ---------------------------------------------------------------------------
command_line="tests/bench/run_benchmarks.sh $(realpath --relative-to="${repo}" "${build}")"
python3 "${repo}/tests/bench/make_report.py" --out_dir="${out}" --repo="${repo}" \
  --command="${command_line}"
gnuplot -e "datadir='${repo}/docs/bench'" "${repo}/tests/bench/plot.gp"
echo "wrote ${repo}/docs/BENCHMARKS.md and ${repo}/docs/bench/" >&2
