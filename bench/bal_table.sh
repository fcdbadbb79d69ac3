#!/usr/bin/env bash
# Runs iso_bal with the iso backend (LM, dense Schur) and the Ceres backend (LM, DENSE_SCHUR) on
# every BAL file of the data folder, both with 1 thread and both with 2 threads, and prints the
# per-iteration times and their ratios as a Markdown table (same problem, same iteration count,
# same run).
# usage: bench/bal_table.sh [BUILD_DIR] [DATA_DIR] [ITERATIONS]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build/dev}"
data="${2:-$here/../../shared/data/bal}"
iters="${3:-10}"
exe="$build/examples/solve/iso_bal"
[[ -x "$exe" ]] || { echo "bal_table.sh: $exe not built (target iso_bal)" >&2; exit 1; }
field() { sed -E "s/.*\"$1\": ([^,}]*).*/\1/" <<<"$2" | tr -d '"'; }
run() { "$exe" "$1" --backend "$2" --linear dense-schur --threads "$3" --max-iterations "$iters" --json | tail -n 1; }
echo "| problem | iso ms/it 1 thr | Ceres ms/it 1 thr | Ceres / iso | iso ms/it 2 thr | Ceres ms/it 2 thr | Ceres / iso | iso final cost | Ceres final cost |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|"
for f in "$data"/*.txt; do
  [[ "$(basename "$f")" == SOURCES.txt ]] && continue
  i1=$(run "$f" iso 1); c1=$(run "$f" ceres 1); i2=$(run "$f" iso 2); c2=$(run "$f" ceres 2)
  awk -v n="$(basename "$f" .txt)" -v a="$(field seconds_per_iteration "$i1")" -v b="$(field seconds_per_iteration "$c1")" \
      -v c="$(field seconds_per_iteration "$i2")" -v d="$(field seconds_per_iteration "$c2")" \
      -v ci="$(field final_cost "$i1")" -v cc="$(field final_cost "$c1")" \
    'BEGIN { printf "| %s | %.1f | %.1f | %.2f | %.1f | %.1f | %.2f | %.6e | %.6e |\n", n, 1e3*a, 1e3*b, (a > 0 ? b/a : 0), 1e3*c, 1e3*d, (c > 0 ? d/c : 0), ci, cc }'
done
