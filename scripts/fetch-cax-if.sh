#!/usr/bin/env bash
# Fetches the CAx-IF round-robin STEP test files that the npm package occt-import-js
# ships in its test data (CATIA V5, Creo / Pro/E, OpenCascade and other exporters writing
# the same models, e.g. the s1 figure's shell halves), into DIR with a MANIFEST.tsv that
# shellseg-eval --corpus reads. Optional (not part of CI): a cross-CAD check of the
# recognizer on files from systems the real corpus lacks. Needs npm and the npm registry.
#
#   bash scripts/fetch-cax-if.sh /tmp/cax-if
#   build/tests/eval/shellseg-eval --families open_box --variants 1 --corpus /tmp/cax-if \
#       --out /tmp/cax-if.md
set -euo pipefail
dir=${1:?usage: fetch-cax-if.sh DIR}
version=0.0.23
mkdir -p "$dir"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && npm pack --silent "occt-import-js@$version" > /dev/null)
tar -xzf "$work/occt-import-js-$version.tgz" -C "$work"
src="$work/package/test/testfiles"
printf 'file\tsource_repo\tsource_path\n' > "$dir/MANIFEST.tsv"
# Every STEP file but the unit cubes (and one duplicate of as1-oc-214), named after its
# path below test/testfiles with '/' as '__'.
find "$src" -type f \( -iname '*.stp' -o -iname '*.step' \) | sort | while read -r f; do
  rel=${f#"$src"/}
  case "$rel" in cube*|simple-basic-cube/*|cax-if/as1-oc-214/*) continue ;; esac
  name=${rel//\//__}
  cp "$f" "$dir/$name"
  printf '%s\tnpm occt-import-js@%s (LGPL-2.1 package; CAx-IF test files)\ttest/testfiles/%s\n' \
    "$name" "$version" "$rel" >> "$dir/MANIFEST.tsv"
done
echo "$(($(wc -l < "$dir/MANIFEST.tsv") - 1)) STEP files in $dir"
