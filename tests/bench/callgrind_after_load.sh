#!/bin/bash
# Instructions per "recognition after load" run (issue 5), by phase, with callgrind:
# immune to other load on the machine, so two builds can be compared at any time.
#
#   tests/bench/callgrind_after_load.sh BENCH_BINARY OUT_PREFIX [after-load args...]
#   e.g. tests/bench/callgrind_after_load.sh ../build-perf/tests/bench/shellseg-bench-after-load \
#          /tmp/cg.trackball /work/shared/corpus/real/endgame-trackball-bottom-onshape.step
#        (or --grid=1000 for the generated part)
#
# Collects inside shellseg::Recognize only, for two recognitions of each part
# (shellseg-bench-after-load --reps=1: the first one meshes, the second keeps the mesh),
# and prints per run: everything minus BRepMesh_IncrementalMesh ("after load"), and the
# inclusive instructions of the phases (topology and the exact box = the model build minus
# edges, face geometry and meshing). Give it one part at a time: the counts are summed
# over every part recognised. OUT_PREFIX gets the raw callgrind file and its inclusive
# listing. Takes ~5-10 minutes per 1000-face part (STEP read runs under valgrind too).
set -euo pipefail
if [[ $# -lt 3 ]]; then
  echo "usage: $0 BENCH_BINARY OUT_PREFIX [after-load args...]" >&2
  exit 2
fi
bin=$1
out=$2
shift 2
valgrind --tool=callgrind --callgrind-out-file="$out" --toggle-collect='shellseg::Recognize*' \
  "$bin" --reps=1 "$@" > /dev/null 2> "$out.err"
callgrind_annotate --inclusive=yes --threshold=100 "$out" 2> /dev/null > "$out.incl"
python3 - "$out.incl" <<'EOF'
import re
import sys

RUNS = 2  # --reps=1: one meshing recognition and one more
inclusive = {}
for line in open(sys.argv[1]):
    m = re.match(r'\s*([\d,]+) \(.*?\)\s+\S*?:(.*)', line)
    if m:
        inclusive.setdefault(m.group(2), int(m.group(1).replace(',', '')) / RUNS)


def of(prefix):
    return next((v for k, v in inclusive.items() if k.startswith(prefix)), 0.0)


total = of('shellseg::(anonymous namespace)::RunStages')
oriented = of('shellseg::BuildOrientedModel')
build = of('shellseg::ModelBuilder::Run()')
mesh = of('BRepMesh_IncrementalMesh::BRepMesh_IncrementalMesh')
edges = of('shellseg::ModelBuilder::BuildEdges')
face_geometry = of('shellseg::ModelBuilder::BuildFaceGeometryAndMesh')
separation = of('shellseg::SeparateInnerOuter')
rows = [
    ('after load', total - mesh),
    ('  topology + exact box', build - mesh - edges - face_geometry),
    ('  edges', edges),
    ('  face geometry', face_geometry),
    ('  opening direction', of('shellseg::ChooseOpeningDirection')),
    ('  bvh', of('shellseg::RayCaster::Build(shellseg::Model')),
    ('  separation', separation),
    ('  fillets, holes, other stages', total - oriented - separation),
    ('(rtcIntersect1, all callers)', of('rtcIntersect1')),
]
for name, value in rows:
    print('%-30s %8.1fe6' % (name, value / 1e6))
EOF
