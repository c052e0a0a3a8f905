#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Turns the JSON of bench/embedding_bench.cpp into a markdown table and three SVG figures like the thesis'
# Fig. 5.8 (time), 5.9 (iterations = rootings) and 5.10 (energy), plus the fitted exponent b of SET's time
# ~ (|M1|·|M2|)^b over the grid. Times are CPU times (the machine may be shared; wall time is in the table too).
#
#   scripts/embedding_figures.sh OUT_DIR embedding.json [more.json ...]
#
# Uses the median aggregate of each benchmark when repetitions were run, otherwise its single run.
# Needs jq and gnuplot (Debian: jq, gnuplot-nox).
set -euo pipefail

if [[ $# -lt 2 ]]; then
  echo "usage: $0 OUT_DIR BENCH.json [BENCH.json ...]" >&2
  exit 2
fi
out=$1
shift
mkdir -p "$out"
rows="$out/embedding_rows.tsv"

# One row per benchmark: alg kind m1 m2 ts cpu_ms wall_ms answer rootings messages energy
jq -r '
  .benchmarks
  | (map(select(.aggregate_name == "median")) | map(.run_name)) as $with_median
  | .[]
  | select((.aggregate_name == "median") or ((.run_type // "iteration") == "iteration" and ((.run_name // .name) as $r | ($with_median | index($r)) == null)))
  | (.run_name // .name) as $n
  | ($n | split("/")) as $p
  | [$p[1], $p[2], (.m1 | floor), (.m2 | floor), (.ts | floor), .cpu_time, .real_time, (.label // "?"),
     (.rootings | floor), (.messages | floor), .energy]
  | @tsv' "$@" | sort -t$'\t' -k2,2 -k4,4n -k3,3n -k1,1 -k5,5n > "$rows"

# The fitted exponent of SET over the yes pairs: least squares of log time = a + b log(|M1|·|M2|).
exponent=$(awk -F'\t' '$1 == "set" && $2 == "yes" && $6 > 0 {
    x = log($3 * $4); y = log($6); n++; sx += x; sy += y; sxx += x * x; sxy += x * y }
  END { if (n < 2) print "n/a"; else printf "%.3f", (n * sxy - sx * sy) / (n * sxx - sx * sx) }' "$rows")

# The table: per pair, SET's time and every other variant's time as a ratio to SET, with rootings.
table="$out/embedding_table.md"
{
  echo "SET's CPU time grows as (|M1|·|M2|)^$exponent over the yes pairs of the grid."
  echo
  echo "FSET is Algorithm 6 (\`fset\`); FSET-u is the earlier reading (\`fset-uniform\`, a uniform sample of S2's roots)."
  echo
  echo "| pairs | \|M1\| | \|M2\| | answer | SET ms | naive ×SET | FSET 5 % ×SET | FSET 10 % | FSET 15 % | FSET 20 % | FSET-u 10 % | ranked ×SET | rootings naive / FSET 10 % / FSET-u 10 % / ranked | energy SET / naive / FSET 10 % / FSET-u 10 % |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  awk -F'\t' '
    { key = $2 "\t" $3 "\t" $4; keys[key] = 1
      name = ($1 == "fset" || $1 == "fset-uniform") ? $1 $5 : $1
      cpu[key, name] = $6; ans[key, name] = $8; root[key, name] = $9; en[key, name] = $11 }
    function ratio(k, n) {
      if (!((k, n) in cpu)) return "–"
      s = sprintf("%.1f", cpu[k, n] / cpu[k, "set"])
      return ans[k, n] == "undecided" ? "≥" s " (limit)" : s
    }
    END {
      for (k in keys) {
        split(k, f, "\t")
        printf "| %s | %d | %d | %s | %.1f | %s | %s | %s | %s | %s | %s | %s | %s / %s / %s / %s | %.0f / %.0f / %.0f / %.0f |\n",
          f[1], f[2], f[3], ans[k, "set"], cpu[k, "set"], ratio(k, "set-naive"), ratio(k, "fset5"), ratio(k, "fset10"),
          ratio(k, "fset15"), ratio(k, "fset20"), ratio(k, "fset-uniform10"), ratio(k, "fset-ranked"), root[k, "set-naive"],
          root[k, "fset10"], root[k, "fset-uniform10"], root[k, "fset-ranked"], en[k, "set"], en[k, "set-naive"],
          en[k, "fset10"], en[k, "fset-uniform10"]
      }
    }' "$rows" | sort -t'|' -k2,2r -k4,4n -k3,3n
  # The thesis' claims for FSET against SET (its SET roots S2 once per candidate root, our naive SET), §5.3.3:
  # ≥ 30 % fewer iterations, 10–37 % faster, up to 68 % less energy. Ours: the change of the totals over the yes
  # pairs that both decided (sum over pairs of the variant / sum of naive SET − 1), per Ts, for both readings of
  # FSET, beside ranked FSET and two-pass SET.
  echo
  echo "| change against naive SET, yes pairs, totals | iterations (rootings) | CPU time | energy |"
  echo "|---|---|---|---|"
  echo "| thesis, FSET (§5.3.3, Fig. 5.8–5.10) | −30 % or better | −10 % to −37 % | down to −68 % |"
  awk -F'\t' '
    $2 == "yes" && $8 != "undecided" { key = $3 "," $4; name = ($1 == "fset" || $1 == "fset-uniform") ? $1 $5 : $1
                 have[key, name] = 1; cpu[key, name] = $6; root[key, name] = $9; en[key, name] = $11; keys[key] = 1 }
    function row(label, n,   k, c, ri, rn, ti, tn, ei, en_) {
      c = 0; ri = rn = ti = tn = ei = en_ = 0
      for (k in keys) if ((k, n) in have && (k, "set-naive") in have) {
        c++; ri += root[k, n]; rn += root[k, "set-naive"]; ti += cpu[k, n]; tn += cpu[k, "set-naive"]
        ei += en[k, n]; en_ += en[k, "set-naive"] }
      if (c == 0 || rn == 0 || tn == 0 || en_ == 0) { printf "| %s | – | – | – |\n", label; return }
      printf "| %s (%d pairs) | %+.0f %% | %+.0f %% | %+.0f %% |\n", label, c, 100 * (ri / rn - 1), 100 * (ti / tn - 1),
        100 * (ei / en_ - 1)
    }
    END {
      for (t = 5; t <= 20; t += 5) row("ours, FSET Algorithm 6, Ts " t " %", "fset" t)
      for (t = 5; t <= 20; t += 5) row("ours, FSET uniform roots, Ts " t " %", "fset-uniform" t)
      row("ours, ranked FSET", "fset-ranked")
      row("ours, two-pass SET", "set")
    }' "$rows"
} > "$table"

# Figure data: yes pairs in grid order, one column per variant.
dat="$out/embedding_yes.dat"
awk -F'\t' '
  $2 == "yes" { key = $3 "," $4; if (!(key in seen)) { seen[key] = 1; order[++n] = key }
               name = ($1 == "fset" || $1 == "fset-uniform") ? $1 $5 : $1; cpu[key, name] = $6; root[key, name] = $9; en[key, name] = $11 }
  function v(a, k, m) { return ((k, m) in a) ? a[k, m] : "NaN" }
  END {
    print "# pair set_cpu naive_cpu fset5_cpu fset10_cpu fset15_cpu fset20_cpu ranked_cpu set_it naive_it fset10_it ranked_it set_en naive_en fset10_en ranked_en uniform10_cpu uniform10_it uniform10_en"
    for (i = 1; i <= n; ++i) { k = order[i]
      print "\"(" k ")\"", v(cpu, k, "set"), v(cpu, k, "set-naive"), v(cpu, k, "fset5"), v(cpu, k, "fset10"),
        v(cpu, k, "fset15"), v(cpu, k, "fset20"), v(cpu, k, "fset-ranked"), v(root, k, "set"), v(root, k, "set-naive"),
        v(root, k, "fset10"), v(root, k, "fset-ranked"), v(en, k, "set"), v(en, k, "set-naive"), v(en, k, "fset10"),
        v(en, k, "fset-ranked"), v(cpu, k, "fset-uniform10"), v(root, k, "fset-uniform10"), v(en, k, "fset-uniform10") }
  }' "$rows" > "$dat"

plot() {  # file title ylabel columns...
  local file=$1 title=$2 ylabel=$3
  shift 3
  local spec=""
  for c in "$@"; do spec+="'$dat' using ${c%%:*}:xtic(1) with linespoints title '${c#*:}', "; done
  gnuplot <<GP
set terminal svg size 900,480 dynamic font "sans,11"
set output '$out/$file'
set title '$title'
set xlabel '(|M1|, |M2|), yes-instances by construction'
set ylabel '$ylabel'
set logscale y
set grid ytics
set key top left
set xtics rotate by -40
set datafile missing 'NaN'
plot ${spec%, }
GP
}
plot embedding_time.svg "Processing time (cf. Fig. 5.8)" "CPU ms (log)" \
  "2:SET (two-pass)" "3:naive SET" "4:FSET Ts 5 %" "5:FSET Ts 10 %" "7:FSET Ts 20 %" "17:FSET uniform roots, Ts 10 %" "8:FSET ranked"
plot embedding_iterations.svg "Iterations = rootings of S2 (cf. Fig. 5.9)" "rootings (log)" \
  "9:SET (two-pass)" "10:naive SET" "11:FSET Ts 10 %" "18:FSET uniform roots, Ts 10 %" "12:FSET ranked"
plot embedding_energy.svg "Energy, 0.2 per message + 0.8 per embedded module (cf. Fig. 5.10)" "energy units (log)" \
  "13:SET (two-pass)" "14:naive SET" "15:FSET Ts 10 %" "19:FSET uniform roots, Ts 10 %" "16:FSET ranked"

echo "exponent b = $exponent"
echo "wrote $table, $out/embedding_time.svg, $out/embedding_iterations.svg, $out/embedding_energy.svg"
