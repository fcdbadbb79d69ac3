#!/usr/bin/env bash
# The scale table: simulates the nadir block of the scale scenario (iso_simulate --scenario block,
# simulation::block_preset) for each size and adjusts it with iso_adjust, with the project's
# backend (auto, as iso_simulate writes it) and each backend of -B, for each thread count of -n,
# each run under /usr/bin/time (wall seconds, peak RSS) and a timeout. Writes the Markdown table
# OUT.md and the plot OUT.svg (time and peak memory against images); the text after the line
# "<!-- notes -->" of an existing OUT.md is kept. iso_adjust has no Ceres backend (the Ceres
# comparison of an aerial block is bench/aerial_bench.cpp, FW1 size).
#
# usage: bench/scale_table.sh [-b BUILD_DIR] [-t TIMEOUT_S] [-w WORK_DIR] [-o OUT] [-n "1 2"] [-B "lm-schur-dense"] [SIZE ...]
#   SIZE      number of images N (the block is S strips x K images, S the divisor of N nearest to
#             sqrt(N / 2) from below, K = N / S) or S x K written SxK; default 500 1000 2000 5000
#   -b        build directory with examples/simulation/iso_simulate and examples/adjust/iso_adjust
#             (default build/dev of this tree)
#   -t        timeout per iso_adjust run in seconds (default 600); a run over it is "timeout"
#   -w        work directory for the projects and reports (default a fresh one under /tmp, removed
#             at the end unless -w is given)
#   -o        output prefix (default docs/scale of this tree: docs/scale.md, docs/scale.svg)
#   -n        thread counts (iso_adjust --threads), default "1 2"
#   -B        backends besides the project's (auto), default "lm-schur-dense" ("" for none)
#   -r        render only: the table and the plot from the rows.tsv (+ rows.tsv.meta) that a run
#             left in its work directory (-w), e.g. to merge runs: cat a/rows.tsv b/rows.tsv
# Everything is in functions called from the last line, so editing the script while it runs does
# not break the running instance.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$here/../build/dev"
timeout_s=600
work=""
out="$here/../docs/scale"
render_only=""
thread_list="1 2"
extra_backends="lm-schur-dense"
while getopts "b:t:w:o:r:n:B:h" opt; do
  case "$opt" in
    n) thread_list="$OPTARG" ;;
    B) extra_backends="$OPTARG" ;;
    r) render_only="$OPTARG" ;;
    b) build="$OPTARG" ;;
    t) timeout_s="$OPTARG" ;;
    w) work="$OPTARG" ;;
    o) out="$OPTARG" ;;
    h) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "scale_table.sh: unknown option (see -h)" >&2; exit 1 ;;
  esac
done
shift $((OPTIND - 1))
sizes=("$@")
[[ ${#sizes[@]} -gt 0 ]] || sizes=(500 1000 2000 5000)
[[ "$timeout_s" =~ ^[0-9]+$ && "$timeout_s" -gt 0 ]] || { echo "scale_table.sh: -t: '$timeout_s' is not a positive number of seconds" >&2; exit 1; }
# measure: simulates and adjusts every size, writes $rows (one line per run) and $rows.meta
measure() {
  : >"$rows"
  local load_before load_after
  simulate="$build/examples/simulation/iso_simulate"
  adjust="$build/examples/adjust/iso_adjust"
  for exe in "$simulate" "$adjust"; do
    [[ -x "$exe" ]] || { echo "scale_table.sh: $exe not built (targets iso_simulate iso_adjust)" >&2; exit 1; }
  done
  [[ -x /usr/bin/time ]] || { echo "scale_table.sh: /usr/bin/time is missing (GNU time)" >&2; exit 1; }

  # The dimensions iso_adjust offers.
  help="$("$adjust" --help)"
  backends=(default)
  dims_note="Backends: the project's (auto)"
  for b in $extra_backends; do
    grep -q -- "$b" <<<"$help" || { echo "scale_table.sh: -B: backend '$b' is not compiled into iso_adjust" >&2; exit 1; }
    backends+=("$b"); dims_note+=", --backend $b"
  done
  grep -q -- "--threads" <<<"$help" || { echo "scale_table.sh: iso_adjust has no --threads option" >&2; exit 1; }
  for t in $thread_list; do [[ "$t" =~ ^[0-9]+$ && "$t" -ge 1 ]] || { echo "scale_table.sh: -n: '$t' is not a thread count" >&2; exit 1; }; done
  dims_note+="; threads: $thread_list (iso_adjust --threads)"

  # N -> "S K"
  shape() {
    local n="$1"
    if [[ "$n" =~ ^([0-9]+)x([0-9]+)$ ]]; then echo "${BASH_REMATCH[1]} ${BASH_REMATCH[2]}"; return; fi
    [[ "$n" =~ ^[0-9]+$ && "$n" -ge 6 ]] || { echo "scale_table.sh: size '$n' is neither a number of images >= 6 nor SxK" >&2; exit 1; }
    local s; s=$(awk -v n="$n" 'BEGIN { s = int(sqrt(n / 2) + 0.5); if (s < 2) s = 2; print s }')
    local t
    for ((t = s; t >= 2; --t)); do
      if ((n % t == 0 && n / t >= 3)); then echo "$t $((n / t))"; return; fi
    done
    echo "$s $(((n + s / 2) / s))"
  }
  # value of a top-level numeric/string JSON key (first occurrence)
  jkey() { python3 -c 'import json,sys; v=json.load(open(sys.argv[1])).get(sys.argv[2]); print("" if v is None else v)' "$1" "$2"; }

  # images S K backend status total_s rss_mb read_s solve_s after_solve_s unknowns observations iterations sigma0 sim_s sim_mb cpu_s points image_obs
  load_before=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo "?")
  for n in "${sizes[@]}"; do
    read -r S K < <(shape "$n")
    images=$((S * K))
    proj="$work/block_${S}x${K}"
    rm -rf "$proj"
    /usr/bin/time -f "%e %M" -o "$work/sim.time" "$simulate" --scenario block --strips "$S" --images-per-strip "$K" \
      --out "$proj" >"$work/sim.log" 2>&1 || { echo "scale_table.sh: iso_simulate ${S}x${K} failed:" >&2; cat "$work/sim.log" >&2; exit 1; }
    read -r sim_s sim_kb <"$work/sim.time"
    sim_mb=$(awk -v k="$sim_kb" 'BEGIN { printf "%.0f", k / 1024 }')
    points=$(sed -nE 's/.* ([0-9]+) points, ([0-9]+) image observations.*/\1/p' "$work/sim.log" | head -n 1)
    image_obs=$(sed -nE 's/.* ([0-9]+) points, ([0-9]+) image observations.*/\2/p' "$work/sim.log" | head -n 1)
    echo "scale_table.sh: ${S} x ${K} = $images images simulated in $sim_s s ($sim_mb MB): $(head -n 1 "$work/sim.log" | sed 's/^iso_simulate: //')" >&2
    for b in "${backends[@]}"; do
     for nt in $thread_list; do
      args=("$proj/project.json" --json "$work/report.json" --quiet --threads "$nt")
      [[ "$b" == default ]] || args+=(--backend "$b")
      rm -f "$work/report.json"
      set +e
      /usr/bin/time -f "%e %M %U %S" -o "$work/adjust.time" timeout "$timeout_s" "$adjust" "${args[@]}" >"$work/adjust.out" 2>"$work/adjust.err"
      rc=$?
      set -e
      read -r total_s rss_kb user_s sys_s < <(tail -n 1 "$work/adjust.time")
      cpu_s=$(awk -v u="$user_s" -v s="$sys_s" 'BEGIN { printf "%.2f", u + s }')
      rss_mb=$(awk -v k="$rss_kb" 'BEGIN { printf "%.0f", k / 1024 }')
      # stderr of iso_adjust: "[1/5] read ... (X s)", iteration lines "(Y s)" since the start of the
      # solver, "sigma0 ..., (Z s)" after orient() (seconds since the program start)
      read_s=$(sed -nE 's/^\[1\/5\] read .*\(([0-9.]+) s\)$/\1/p' "$work/adjust.err" | tail -n 1)
      solve_s=$(sed -nE 's/^ +iteration .*\(([0-9.]+) s\)$/\1/p' "$work/adjust.err" | tail -n 1)
      orient_end=$(sed -nE 's/^ +sigma0 .*\(([0-9.]+) s\)$/\1/p' "$work/adjust.err" | tail -n 1)
      after=""
      [[ -n "$orient_end" && -n "$solve_s" && -n "$read_s" ]] && after=$(awk -v z="$orient_end" -v y="$solve_s" -v x="$read_s" 'BEGIN { printf "%.2f", z - x - y }')
      if [[ $rc -eq 124 ]]; then status="timeout (${timeout_s} s)"
      elif [[ $rc -ne 0 ]]; then status="failed (exit $rc: $(grep -m 1 'iso_adjust:' "$work/adjust.err" | cut -c1-80 || true))"
      else status="ok"; fi
      unknowns="" observations="" iterations="" sigma0="" j_solve="" j_stoch=""
      if [[ -s "$work/report.json" ]]; then
        unknowns=$(jkey "$work/report.json" num_unknowns); observations=$(jkey "$work/report.json" num_observations)
        iterations=$(jkey "$work/report.json" iterations); sigma0=$(jkey "$work/report.json" sigma0)
        j_solve=$(jkey "$work/report.json" seconds_solve); j_stoch=$(jkey "$work/report.json" seconds_stochastic)
      fi
      name="$b"; [[ "$b" == default ]] && name="$(sed -nE 's/.*backend ([a-z-]+),.*/\1/p' "$work/sim.log" | head -n 1) (project)"
      printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$images" "$S" "$K" "$name" "$status" "$total_s" \
        "$rss_mb" "$read_s" "$solve_s" "$after" "$unknowns" "$observations" "$iterations" "$sigma0" "$sim_s" "$sim_mb" "$cpu_s" "$points" "$image_obs" \
        "$nt" "$j_solve" "$j_stoch" >>"$rows"
      echo "scale_table.sh:   $name, $nt thread(s): $status, $total_s s ($cpu_s s CPU), $rss_mb MB (solve $j_solve s, stochastic $j_stoch s)" >&2
     done
    done
  done
  load_after=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo "?")
  printf '%s\n' "$(nproc)" "$load_before" "$load_after" "$dims_note" "$timeout_s" "$(date -u +%Y-%m-%d)" \
    "$(git -C "$here/.." rev-parse --short HEAD 2>/dev/null || echo "?")" >"$rows.meta"
}

# render: docs/scale.md (the text after "<!-- notes -->" of an existing file is kept) and the SVG from $rows
render() {
  local md notes cpu mem commit meta=()
  [[ -s "$rows" ]] || { echo "scale_table.sh: no rows in '$rows'" >&2; exit 1; }
  [[ -f "$rows.meta" ]] && mapfile -t meta <"$rows.meta"
  md="$out.md"
  notes=""
  [[ -f "$md" ]] && notes="$(awk 'f; /^<!-- notes -->$/ { f = 1 }' "$md")"
  cpu="$(sed -nE 's/^model name[^:]*: //p' /proc/cpuinfo 2>/dev/null | head -n 1)"
  mem="$(awk '/MemTotal/ { printf "%.0f GB", $2 / 1048576 }' /proc/meminfo 2>/dev/null)"
  commit="${meta[6]:-?}"  # of the measured run
  {
    echo "# Scale: the simulated block from 500 to 5000 images"
    echo
    echo "Written by \`bench/scale_table.sh\` (run it again to refresh; the notes at the end are kept)."
    echo "Block: \`iso_simulate --scenario block --strips S --images-per-strip K\` (\`simulation::block_preset\`:"
    echo "thesis camera at 120 m, 80 % / 60 % overlap, GNSS/IMU on every image, 4 corner GCPs, about 180 tie"
    echo "points per image), adjusted by \`iso_adjust PROJECT --json F --quiet\` (method"
    echo "iso_full_aerial_control with a-posteriori covariances, as iso_simulate writes the project)."
    echo
    echo "Machine: ${meta[0]:-?} cores ($cpu), $mem; commit $commit; ${meta[5]:-?}; load average before ${meta[1]:-?},"
    echo "after ${meta[2]:-?}. ${meta[3]:-}. Timeout ${meta[4]:-?} s per run."
    echo
    echo "Columns: *total* is the wall time of iso_adjust (\`/usr/bin/time\` %e: read, checks, adjustment,"
    echo "covariances, report), *CPU* its user + system time (the machine is shared: wall time grows with the"
    echo "load, CPU time much less), *solve* and *stochastic* the JSON report's \`seconds_solve\` (building the"
    echo "problem, the datum check, the iterations) and \`seconds_stochastic\` (redundancy numbers and the"
    echo "covariances of every EO, point and named parameter), *total / solve* their ratio with the whole run,"
    echo "*peak RSS* \`%M\` of iso_adjust."
    echo "*points / image obs.* and *simulate* (seconds, peak RSS) are iso_simulate's: the project it wrote, and"
  echo "its time and memory; *unknowns* and *observations* (scalar) are iso_adjust's JSON report."
    echo
    echo "| images | S x K | points / image obs. | unknowns | observations | backend | threads | status | iterations | sigma0 | total s | CPU s | solve s | stochastic s | total / solve | peak RSS MB | simulate s / MB |"
    echo "|---:|---|---:|---:|---:|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    awk -F'\t' '{ printf "| %s | %s x %s | %s / %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s / %s |\n", $1, $2, $3, $18, $19, ($11 == "" ? "-" : $11), ($12 == "" ? "-" : $12), $4, ($20 == "" ? "1" : $20), $5, ($13 == "" ? "-" : $13), ($14 == "" ? "-" : sprintf("%.3f", $14)), $6, $17, ($21 == "" ? "-" : sprintf("%.2f", $21)), ($22 == "" ? "-" : sprintf("%.2f", $22)), (($21 == "" || $21 == 0) ? "-" : sprintf("%.1f", $6 / $21)), $7, $15, $16 }' "$rows"
    echo
    echo "![time and peak memory against the number of images]($(basename "$out").svg)"
    echo
    echo "<!-- notes -->"
    if [[ -n "$notes" ]]; then echo "$notes"; fi
  } >"$md.tmp"
  mv "$md.tmp" "$md"

    # SVG: two panels, wall time (s) and peak RSS (MB) against images, one line per backend
  python3 - "$rows" "$out.svg" <<'PY'
import sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l.strip()]
series = {}
for r in rows:
    key = r[3] + (", %s thr" % r[19] if len(r) > 19 and r[19] else "")
    series.setdefault(key, []).append((int(r[0]), float(r[5]), float(r[6]), r[4] == "ok"))
colors = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"]
W, H, M = 900, 380, 60
pw = (W - 3 * M) / 2
def nice(v):
    if v <= 0: return 1.0
    import math
    e = 10 ** math.floor(math.log10(v)); f = v / e
    return (1 if f <= 1 else 2 if f <= 2 else 5 if f <= 5 else 10) * e
xs = [p[0] for s in series.values() for p in s]
xmax = nice(max(xs) if xs else 1)
out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="12">' % (W, H),
       '<rect width="100%" height="100%" fill="white"/>']
for panel, (col, title, unit) in enumerate([(1, "wall time of iso_adjust", "s"), (2, "peak RSS of iso_adjust", "MB")]):
    x0 = M + panel * (pw + M); y0 = H - M; ph = H - 2 * M
    ys = [p[col] for s in series.values() for p in s]
    ymax = nice(max(ys) if ys else 1)
    X = lambda v: x0 + pw * v / xmax
    Y = lambda v: y0 - ph * v / ymax
    out.append('<text x="%.1f" y="%d" text-anchor="middle" font-size="14">%s (%s)</text>' % (x0 + pw / 2, M - 25, title, unit))
    out.append('<rect x="%.1f" y="%.1f" width="%.1f" height="%.1f" fill="none" stroke="black"/>' % (x0, y0 - ph, pw, ph))
    for k in range(6):
        xv = xmax * k / 5; yv = ymax * k / 5
        out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="#ddd"/>' % (X(xv), y0, X(xv), y0 - ph))
        out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="#ddd"/>' % (x0, Y(yv), x0 + pw, Y(yv)))
        out.append('<text x="%.1f" y="%.1f" text-anchor="middle">%g</text>' % (X(xv), y0 + 16, xv))
        out.append('<text x="%.1f" y="%.1f" text-anchor="end">%g</text>' % (x0 - 5, Y(yv) + 4, yv))
    out.append('<text x="%.1f" y="%d" text-anchor="middle">images</text>' % (x0 + pw / 2, H - 20))
    for i, (name, pts) in enumerate(sorted(series.items())):
        c = colors[i % len(colors)]
        pts = sorted(pts)
        out.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>' % (c, " ".join("%.1f,%.1f" % (X(p[0]), Y(p[col])) for p in pts)))
        for p in pts:  # filled: ok; open: timeout or failure (the value is then where it stopped)
            out.append('<circle cx="%.1f" cy="%.1f" r="4" stroke="%s" fill="%s"/>' % (X(p[0]), Y(p[col]), c, c if p[3] else "white"))
        out.append('<text x="%.1f" y="%.1f" fill="%s">%s</text>' % (x0 + 10, y0 - ph + 18 + 16 * i, c, name))
out.append('<text x="%d" y="%d" font-size="11" fill="#555">open circles: timeout or failure</text>' % (M, H - 5))
out.append("</svg>")
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
  echo "scale_table.sh: wrote $md and $out.svg" >&2
}

if [[ -n "$render_only" ]]; then
  rows="$render_only"
  render
  exit 0
fi
keep_work=1
if [[ -z "$work" ]]; then work="$(mktemp -d /tmp/iso_scale.XXXXXX)"; keep_work=0; fi
mkdir -p "$work"
rows="$work/rows.tsv"
measure
render
[[ $keep_work -eq 1 ]] || rm -rf "$work"
