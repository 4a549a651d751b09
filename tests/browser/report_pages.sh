#!/usr/bin/env bash
# The report pages as a user makes them: records of analyze (the pushrod corner: a rocker and a
# coil-over), synthesize, optimize and pareto (the paper's case), each turned into a page by
# `suspopt report` with the page it was built with, then opened in headless Chromium
# (report_page_test.mjs). Usage: report_pages.sh SUSPOPT EXAMPLES_DIR NODE NODE_MODULES CHROMIUM
set -euo pipefail
suspopt=$1 examples=$2 node=$3 modules=$4 chromium=$5
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
paper="$examples/paper_3link_rear.yaml"
"$suspopt" analyze "$examples/pushrod_front.yaml" --quiet --out "$work/analyze.json"
"$suspopt" synthesize "$paper" --quiet --report "$work/synthesize.json"
"$suspopt" optimize "$paper" --solver ceres --quiet --report "$work/optimize.json"
"$suspopt" pareto "$paper" --population 8 --generations 2 --seed 3 --polish none --quiet \
  --out "$work/front"
pages=()
for record in analyze synthesize optimize front/pareto; do
  page="$work/$(basename "$record").html"
  "$suspopt" report "$work/$record.json" --html "$page" --quiet
  pages+=("$page")
done
"$node" "$here/report_page_test.mjs" "$modules" "$chromium" "${pages[@]}"
