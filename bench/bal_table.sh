#!/usr/bin/env bash
# Runs iso_bal with the iso backend (LM, dense Schur) and the Ceres backend (LM, DENSE_SCHUR) on
# every BAL file of the data folder, both with 1 thread and both with 2 threads, and prints the
# per-iteration times and their ratios as a Markdown table (same problem, same iteration count,
# same run). Each configuration runs REPEAT times, interleaved, and the fastest run counts (the
# machine is shared); the load average before and after is printed below the table.
# usage: bench/bal_table.sh [BUILD_DIR] [DATA_DIR] [ITERATIONS] [REPEAT]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build/dev}"
data="${2:-$here/../../shared/data/bal}"
iters="${3:-10}"
repeat="${4:-3}"
exe="$build/examples/solve/iso_bal"
[[ -x "$exe" ]] || { echo "bal_table.sh: $exe not built (target iso_bal)" >&2; exit 1; }
field() { sed -E "s/.*\"$1\": ([^,}]*).*/\1/" <<<"$2" | tr -d '"'; }
run() { "$exe" "$1" --backend "$2" --linear dense-schur --threads "$3" --max-iterations "$iters" --json | tail -n 1; }
# fastest of `repeat` runs: prints the JSON line of the run with the smallest seconds_per_iteration
best() {
  local line best_line="" best_t=""
  for ((k = 0; k < repeat; ++k)); do
    line=$(run "$1" "$2" "$3")
    local t; t=$(field seconds_per_iteration "$line")
    if [[ -z "$best_t" ]] || awk -v a="$t" -v b="$best_t" 'BEGIN { exit !(a < b) }'; then best_t=$t; best_line=$line; fi
  done
  echo "$best_line"
}
load_before=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo "?")
echo "| problem | iso ms/it 1 thr | Ceres ms/it 1 thr | Ceres / iso | iso ms/it 2 thr | Ceres ms/it 2 thr | Ceres / iso | iso final cost | Ceres final cost |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|"
for f in "$data"/*.txt; do
  [[ "$(basename "$f")" == SOURCES.txt ]] && continue
  i1=$(best "$f" iso 1); c1=$(best "$f" ceres 1); i2=$(best "$f" iso 2); c2=$(best "$f" ceres 2)
  awk -v n="$(basename "$f" .txt)" -v a="$(field seconds_per_iteration "$i1")" -v b="$(field seconds_per_iteration "$c1")" \
      -v c="$(field seconds_per_iteration "$i2")" -v d="$(field seconds_per_iteration "$c2")" \
      -v ci="$(field final_cost "$i1")" -v cc="$(field final_cost "$c1")" \
    'BEGIN { printf "| %s | %.1f | %.1f | %.2f | %.1f | %.1f | %.2f | %.6e | %.6e |\n", n, 1e3*a, 1e3*b, (a > 0 ? b/a : 0), 1e3*c, 1e3*d, (c > 0 ? d/c : 0), ci, cc }'
done
echo
echo "fastest of $repeat runs, $iters iterations (seconds_total / iterations, set-up included); load average before: $load_before, after: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo "?")"
