#!/usr/bin/env bash
# The pixel kernels' speed table: each row's colourconv benchmark at the best
# SIMD target and at Highway's fallback, beside its baseline measured in the
# same run of the benchmark binary (lcms2, OpenColorIO, memcpy of the same
# bytes, ImageMagick's operation time), as medians of N repetitions.
#
#   bash scripts/kernel-table.sh [--runs N] [--binary PATH] [--only REGEX]
#
# Ratios are "how many times the baseline's speed": baseline time over
# colourconv's time, or for the rows against memcpy, colourconv's bytes per
# second (read plus written) over memcpy's. RGB888 → RGB565 writes 2 bytes
# a pixel for the 3 it reads, so it has both: bytes per second against
# memcpy's 3 + 3, and time against memcpy of the source image. One thread
# throughout. Needs a
# release build with benchmarks (cmake --preset release; the binary is
# build/release/tests/bench/colourconv_bench).
set -euo pipefail

runs=5
binary=build/release/tests/bench/colourconv_bench
only=.
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --binary) binary=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "kernel-table: unknown argument '$1'; expected --runs N, --binary PATH or --only REGEX" >&2; exit 2 ;;
  esac
done
if [ ! -x "$binary" ]; then
  echo "kernel-table: no benchmark binary at $binary; build with cmake --preset release && cmake --build build/release" >&2
  exit 1
fi

# label | metric (time: baseline time ÷ ours; bytes: our bytes/s ÷ baseline's) |
# colourconv at the best target | at the fallback ("-": one path only) | baseline | need
rows=$(cat <<'EOF'
8-bit sRGB → 8-bit Adobe RGB|time|convert_8bit/sRGB_to_AdobeRGB|convert_8bit/sRGB_to_AdobeRGB_scalar|lcms2_8bit/sRGB_to_AdobeRGB|≥ 8×
8-bit sRGB → 8-bit Display P3|time|convert_8bit/sRGB_to_DisplayP3|convert_8bit/sRGB_to_DisplayP3_scalar|lcms2_8bit/sRGB_to_DisplayP3|≥ 8×
8-bit sRGB → 8-bit Rec.2020|time|convert_8bit/sRGB_to_Rec2020|convert_8bit/sRGB_to_Rec2020_scalar|lcms2_8bit/sRGB_to_Rec2020|≥ 8×
8-bit Display P3 → 8-bit sRGB|time|convert_8bit/DisplayP3_to_sRGB|convert_8bit/DisplayP3_to_sRGB_scalar|lcms2_8bit/DisplayP3_to_sRGB|—
16-bit sRGB → 16-bit Adobe RGB|time|convert_16bit/sRGB_to_AdobeRGB|convert_16bit/sRGB_to_AdobeRGB_scalar|BM_lcms2_16bit_sRGB_to_AdobeRGB|≥ 4×
8-bit sRGB → float CIELAB D50|time|BM_colourconv_sRGB8_to_Lab_float|-|BM_lcms2_sRGB8_to_Lab_float|≥ 30×
float sRGB → XYZ|time|BM_colourconv_sRGB_float_to_XYZ|-|BM_OCIO_sRGB_float_to_XYZ|≥ 5×
float linear RGB → XYZ (matrix)|time|BM_colourconv_linear_float_to_XYZ|-|BM_OCIO_matrix_float_to_XYZ|≥ 3×
RGB888 → BGR888|bytes|convert_benchmark/RGB888_to_BGR888|convert_benchmark/RGB888_to_BGR888_scalar|BM_memcpy/3|≥ 0.95×
RGBA8888 → BGRA8888|bytes|convert_benchmark/RGBA8888_to_BGRA8888|convert_benchmark/RGBA8888_to_BGRA8888_scalar|BM_memcpy/4|≥ 0.95×
RGB888 → RGB565|bytes|convert_benchmark/RGB888_to_RGB565|convert_benchmark/RGB888_to_RGB565_scalar|BM_memcpy/3|≥ 0.95×
RGB888 → RGB565 (time against memcpy of the source)|time|convert_benchmark/RGB888_to_RGB565|convert_benchmark/RGB888_to_RGB565_scalar|BM_memcpy/3|≥ 0.95×
src-over RGBA8888 onto RGBA8888, 4096²|bytes|src_over/RGBA8888/4096|src_over/RGBA8888_scalar/4096|BM_memcpy_background/4096|≥ 0.3×
Floyd–Steinberg to 16 colours, 2048²|time|BM_floyd_steinberg_palette16/encoded:0/real_time|-|BM_imagemagick_floyd_steinberg_palette16/iterations:3/manual_time|≥ 10×
ordered 8×8, 2048²|time|BM_bayer8_rgb/real_time|BM_bayer8_rgb_scalar/real_time|BM_imagemagick_ordered_o8x8/iterations:3/manual_time|≥ 20×
EOF
)
rows=$(printf '%s\n' "$rows" | grep -E -- "$only" || true)
[ -n "$rows" ] || { echo "kernel-table: no row matches '$only'" >&2; exit 2; }

names=$(printf '%s\n' "$rows" | awk -F'|' '{ print $3; if ($4 != "-") print $4; print $5 }' | sort -u)
filter="^($(printf '%s\n' "$names" | sed 's/[][().*+?^$]/\\&/g' | paste -sd'|'))\$"
csv=$(mktemp)
log=$(mktemp)
trap 'rm -f "$csv" "$log"' EXIT
if ! "$binary" --benchmark_filter="$filter" --benchmark_repetitions="$runs" \
  --benchmark_report_aggregates_only=true --benchmark_format=console --benchmark_color=false \
  >"$csv" 2>"$log"; then
  cat "$log" >&2
  echo "kernel-table: the benchmark binary failed" >&2
  exit 1
fi

awk -F"|" -v csv="$csv" -v runs="$runs" '
  BEGIN {
    # Console lines "NAME_median  TIME UNIT  CPU UNIT  ITERATIONS  bytes_per_second=12.3G/s …"
    # (the CSV reporter refuses runs whose counters differ): real time in ms
    # and bytes per second. With one repetition there are no aggregates.
    mult["k"] = 1e3; mult["M"] = 1e6; mult["G"] = 1e9; mult["T"] = 1e12
    while ((getline line < csv) > 0) {
      n = split(line, f, /[ \t]+/)
      if (n < 4 || f[3] !~ /^(ns|us|ms|s)$/) continue
      name = f[1]
      if (runs > 1) { if (name !~ /_median$/) continue; sub(/_median$/, "", name) }
      scale = f[3] == "ns" ? 1e-6 : f[3] == "us" ? 1e-3 : f[3] == "s" ? 1e3 : 1
      ms[name] = f[2] * scale
      for (i = 4; i <= n; ++i)
        if (f[i] ~ /^bytes_per_second=/) {
          v = f[i]; sub(/^bytes_per_second=/, "", v); sub(/\/s$/, "", v)
          u = substr(v, length(v), 1)
          bps[name] = (u in mult) ? substr(v, 1, length(v) - 1) * mult[u] : v + 0
        }
    }
    printf "| work | colourconv (best) | colourconv (fallback) | baseline | ratio best | ratio fallback | need |\n"
    printf "|---|---|---|---|---|---|---|\n"
  }
  function ratio(metric, ours, base) {
    if (!(ours in ms) || !(base in ms)) return "?"
    if (metric == "bytes") return (bps[base] > 0 ? sprintf("%.2f×", bps[ours] / bps[base]) : "?")
    return sprintf("%.2f×", ms[base] / ms[ours])
  }
  function show(name) { return (name in ms) ? sprintf("%.2f ms", ms[name]) : "?" }
  {
    label = $1; metric = $2; best = $3; fallback = $4; base = $5; need = $6
    printf "| %s | %s | %s | %s %s | %s | %s | %s |\n", label, show(best),
      fallback == "-" ? "—" : show(fallback), base, show(base), ratio(metric, best, base),
      fallback == "-" ? "—" : ratio(metric, fallback, base), need
  }
  END { printf "\nMedians of %d repetitions, one thread.\n", runs }
' <<<"$rows"
