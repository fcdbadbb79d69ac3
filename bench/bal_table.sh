#!/usr/bin/env bash
# Runs iso_bal with the iso backend (dense Schur, 2 threads) and the Ceres backend (DENSE_SCHUR,
# 1 thread, Ceres' fastest setting here) on every BAL file of the data folder and prints the
# per-iteration times and their ratio as a Markdown table.
# usage: bench/bal_table.sh [BUILD_DIR] [DATA_DIR] [ITERATIONS]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build/solve}"
data="${2:-$here/../../shared/data/bal}"
iters="${3:-10}"
exe="$build/examples/solve/iso_bal"
[[ -x "$exe" ]] || { echo "bal_table.sh: $exe not built (target iso_bal)" >&2; exit 1; }
field() { sed -E "s/.*\"$1\": ([^,}]*).*/\1/" <<<"$2" | tr -d '"'; }
echo "| problem | iso ms/it (2 thr) | Ceres ms/it (1 thr) | Ceres / iso | iso final cost | Ceres final cost |"
echo "|---|---:|---:|---:|---:|---:|"
for f in "$data"/*.txt; do
  [[ "$(basename "$f")" == SOURCES.txt ]] && continue
  iso=$("$exe" "$f" --backend iso --linear dense-schur --threads 2 --max-iterations "$iters" --json | tail -n 1)
  cer=$("$exe" "$f" --backend ceres --linear dense-schur --threads 1 --max-iterations "$iters" --json | tail -n 1)
  ti=$(field seconds_per_iteration "$iso"); tc=$(field seconds_per_iteration "$cer")
  awk -v n="$(basename "$f" .txt)" -v ti="$ti" -v tc="$tc" -v ci="$(field final_cost "$iso")" -v cc="$(field final_cost "$cer")" \
    'BEGIN { printf "| %s | %.1f | %.1f | %.2f | %.6e | %.6e |\n", n, 1e3*ti, 1e3*tc, (ti > 0 ? tc/ti : 0), ci, cc }'
done
