#!/usr/bin/env bash
# Whether two recognition jobs running at once slow each other down, outside the server:
# N jobs of `shellseg-bench-job FILE` (a fresh process each, as a worker runs one) pinned
# to vCPU 0 alone, then to vCPU 1 alone, then on both vCPUs at once, with the CPU time per
# job of each loop (perf stat task-clock; this VM exposes no hardware counters) and the
# jobs' own wall times. Jobs share nothing but the hardware, so a paired loop that needs
# more CPU time per job than the same vCPU alone measures contention in the hardware
# (shared last-level cache, memory), not in our code (tests/bench/analysis.md, pass 4).
#
#   tests/bench/pair_jobs.sh BUILD_DIR FILE.step [N=6]
set -euo pipefail
build="$(realpath "${1:?usage: pair_jobs.sh BUILD_DIR FILE.step [N]}")"
part="$(realpath "${2:?usage: pair_jobs.sh BUILD_DIR FILE.step [N]}")"
n="${3:-6}"
job="${build}/tests/bench/shellseg-bench-job"
[[ -x "${job}" ]] || { echo "pair_jobs.sh: ${job} not built" >&2; exit 1; }
command -v perf >/dev/null || { echo "pair_jobs.sh: needs perf (linux-perf)" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "${tmp}"' EXIT

# Runs the loop on vCPU $1, writing ${tmp}/$2.stat and ${tmp}/$2.jobs.
loop_on() {
  perf stat -x, -e task-clock -o "${tmp}/$2.stat" -- taskset -c "$1" \
    bash -c 'for _ in $(seq "$2"); do "$0" "$1" || exit 1; done' "${job}" "${part}" "${n}" \
    >"${tmp}/$2.jobs"
}

report() {
  local ms walls
  ms="$(awk -F, '/task-clock/ {printf "%.0f", $1 / '"${n}"'}' "${tmp}/$1.stat")"
  walls="$(grep -o '"wall_ms": [0-9.]*' "${tmp}/$1.jobs" | awk '{print $2}' | sort -n |
    paste -sd' ')"
  echo "$1: ${ms} ms CPU per job; job wall ms (sorted): ${walls}"
}

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
loop_on 0 alone-vcpu0 && report alone-vcpu0
loop_on 1 alone-vcpu1 && report alone-vcpu1
loop_on 0 paired-vcpu0 &
pid0=$!
loop_on 1 paired-vcpu1
wait "${pid0}"
report paired-vcpu0
report paired-vcpu1
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
