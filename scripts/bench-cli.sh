#!/usr/bin/env bash
# Whole-command benchmarks of the colourconv CLI against anchors (Little CMS's transicc, libvips,
# ImageMagick 6, pngquant), with the target of each job and whether it holds.
#
#   scripts/bench-cli.sh [--runs N] [--only REGEX] [--colourconv PATH] [--markdown] [--keep]
#                        [--install]
#
# Runs are interleaved (for each run, for each job, for each command: once), after one
# untimed warm-up pass, so that a noisy shared machine slows every command alike; the table
# holds medians, and ratios between commands of the same runs. Wall time is bash's
# EPOCHREALTIME around the command (microseconds), peak RSS is GNU time's %M; MB is 2^20
# bytes. The input images are made here, deterministically, in a temporary directory that
# is removed at exit (unless --keep).
set -euo pipefail
export LC_ALL=C  # EPOCHREALTIME, printf and awk with a decimal point

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
runs=5
only=''
cc="$repo/build/release/cli/colourconv"
markdown=0
keep=0
install=0

usage() {
  cat <<'EOF'
usage: scripts/bench-cli.sh [options]
  --runs N           timed runs of every command, interleaved (default 5, at least 1)
  --only REGEX       run only the jobs whose name matches (grep -E), e.g. 'quantise|fs-'
  --colourconv PATH  the binary to time (default build/release/cli/colourconv in the repo)
  --markdown         print the table as Markdown
  --keep             keep the temporary directory (inputs, outputs, logs)
  --install          as root: apt-get install the missing benchmark tools
  --list             print the job names and exit
EOF
}

jobs_all=(convert-colour png-copy composite-p3 fs-16 ordered-8x8 quantise-256
          big-p3 big-fs-16 raw-threads)
die() { echo "bench-cli: $*" >&2; exit 2; }

while (($#)); do
  case $1 in
    --runs) (($# >= 2)) || die "--runs needs a number"; runs=$2; shift 2 ;;
    --only) (($# >= 2)) || die "--only needs a pattern"; only=$2; shift 2 ;;
    --colourconv) (($# >= 2)) || die "--colourconv needs a path"; cc=$2; shift 2 ;;
    --markdown) markdown=1; shift ;;
    --keep) keep=1; shift ;;
    --install) install=1; shift ;;
    --list) printf '%s\n' "${jobs_all[@]}"; exit 0 ;;
    -h | --help) usage; exit 0 ;;
    *) usage >&2; die "unknown argument '$1'" ;;
  esac
done
[[ $runs =~ ^[1-9][0-9]*$ ]] || die "--runs: a whole number of at least 1, not '$runs'"
if ((runs < 5)); then
  echo "bench-cli: note: $runs runs; 5 or more for figures worth quoting" >&2
fi
[[ $cc == /* ]] || cc="$PWD/$cc"
[[ -x $cc ]] || die "no colourconv binary at $cc (build it: cmake --preset release && cmake --build --preset release, or pass --colourconv PATH)"

# ---- tools: benchmark-only dependencies, by Debian package ----------------------------------
# ImageMagick by Debian's own binary names when they exist, so that no wrapper on PATH is timed.
im_convert=convert im_compare=compare
command -v convert-im6.q16 >/dev/null 2>&1 && im_convert=convert-im6.q16
command -v compare-im6.q16 >/dev/null 2>&1 && im_compare=compare-im6.q16
missing=()
have() { command -v "$1" >/dev/null 2>&1; }
/usr/bin/time --version 2>&1 | grep -q GNU || missing+=(time)
have transicc || missing+=(liblcms2-utils)
have vips || missing+=(libvips-tools)
{ have "$im_convert" && have "$im_compare"; } || missing+=(imagemagick)
have pngquant || missing+=(pngquant)
have cmp || missing+=(diffutils)
if ((${#missing[@]})); then
  if ((install)) && [[ $(id -u) -eq 0 ]]; then
    echo "bench-cli: installing ${missing[*]}" >&2
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
    command -v convert-im6.q16 >/dev/null 2>&1 && im_convert=convert-im6.q16
    command -v compare-im6.q16 >/dev/null 2>&1 && im_compare=compare-im6.q16
  else
    echo "bench-cli: missing Debian packages: ${missing[*]}" >&2
    echo "  apt-get install ${missing[*]}    (or run this script as root with --install)" >&2
    exit 1
  fi
fi
im_convert=$(command -v "$im_convert")
im_compare=$(command -v "$im_compare")
time_bin=/usr/bin/time

tmp=$(mktemp -d)
cleanup() {
  if ((keep)); then echo "bench-cli: kept $tmp" >&2; else rm -rf -- "$tmp"; fi
}
trap cleanup EXIT
mkdir -p "$tmp/in" "$tmp/out" "$tmp/log"

# A copy, so that a rebuild during the run does not mix two binaries (unless the copy cannot
# run on its own, e.g. it finds shared libraries relative to its build directory).
cc_given=$cc
mkdir -p "$tmp/bin"
cp -- "$cc" "$tmp/bin/colourconv"
# The OpenImageIO module goes along, in the same place relative to the copy (../lib/colourconv/).
module=$(dirname -- "$cc")/../lib/colourconv/libcolourconv-oiio.so
if [[ -f $module ]]; then
  mkdir -p "$tmp/lib/colourconv"
  cp -- "$module" "$tmp/lib/colourconv/"
fi
if "$tmp/bin/colourconv" --help >/dev/null 2>&1 || ! "$cc" --help >/dev/null 2>&1; then
  cc=$tmp/bin/colourconv
fi

# ---- what this colourconv offers -------------------------------------------------------------
image_help=$("$cc" image --help 2>&1 || true)
has_image_option() { grep -qE -- "(^|[ ,])$1([ =,]|\$)" <<<"$image_help"; }
cc_version=$({ "$cc" --version 2>/dev/null || true; } | head -n1)
cc_version=${cc_version:-unknown}
notes=()

# ---- inputs ----------------------------------------------------------------------------------
# Photo-like: a seeded plasma fractal (smooth colour fields) with Gaussian grain, RGB8. No
# ancillary chunks: untagged, so sRGB to every tool (ImageMagick's gAMA 0.45455 + cHRM would be
# read as a pure 2.2 power law), and no time stamps, so the bytes repeat.
photo() {  # SIZE SEED FILE
  [[ -e $3 ]] && return 0
  echo "bench-cli: making $1x$1 input ${3##*/}" >&2
  "$im_convert" -seed "$2" -size "$1x$1" plasma:fractal -attenuate 0.4 +noise Gaussian \
    -strip -define png:exclude-chunk=all -depth 8 "PNG24:$3"
}
# A foreground with alpha: another plasma, opaque at the centre, clear at the corners.
foreground() {  # SIZE FILE
  [[ -e $2 ]] && return 0
  "$im_convert" -seed 11 -size "$1x$1" plasma:fractal -depth 8 \
    \( -size "$1x$1" radial-gradient:white-black \) -alpha off -compose CopyOpacity -composite \
    -strip -define png:exclude-chunk=all "PNG32:$2"
}
ega=(000000 0000aa 00aa00 00aaaa aa0000 aa00aa aa5500 aaaaaa
     555555 5555ff 55ff55 55ffff ff5555 ff55ff ffff55 ffffff)
palette_files() {  # the 16 EGA colours as a hex list (colourconv) and a 16x1 PNG (ImageMagick)
  [[ -e $tmp/in/pal.png ]] && return 0
  printf '#%s\n' "${ega[@]}" >"$tmp/in/pal.hex"
  local xc=() c
  for c in "${ega[@]}"; do xc+=("xc:#$c"); done
  "$im_convert" -size 1x1 "${xc[@]}" +append -strip "PNG24:$tmp/in/pal.png"
}

# ---- the command table -----------------------------------------------------------------------
# cmd JOB LABEL [--stdin FILE] [--out FILE] [--vs LABEL]... [--need TEXT] [--check SPEC]...
#     [--na REASON] -- ARGV...
# SPEC: wall:LABEL:K (median wall <= K x LABEL's), faster:LABEL (median wall < LABEL's),
#       rss:LABEL:K (median peak RSS <= K x LABEL's), rssmb:MB, cmp:LABEL (same output bytes).
ids=()
declare -A c_job c_argv c_show c_stdin c_out c_vs c_need c_check c_na c_fail
cmd() {
  local job=$1 label=$2 stdin=/dev/null out='' vs='' need='' check='' na=''
  shift 2
  while [[ $1 != -- ]]; do
    case $1 in
      --stdin) stdin=$2 ;;
      --out) out=$2 ;;
      --vs) vs+="$2 " ;;
      --need) need=$2 ;;
      --check) check+="$2 " ;;
      --na) na=$2 ;;
      *) die "cmd: unknown $1" ;;
    esac
    shift 2
  done
  shift
  local id="$job/$label" a show='' q
  printf -v q '%q ' "$@"
  for a in "$@"; do
    case $a in
      "$cc") a=colourconv ;;
      "$im_convert") a=convert ;;
      */*) a=${a##*/} ;;
    esac
    show+="${show:+ }$a"
  done
  ids+=("$id")
  c_job[$id]=$job c_argv[$id]=$q c_show[$id]=$show c_stdin[$id]=$stdin
  c_out[$id]=$out c_vs[$id]=$vs c_need[$id]=$need c_check[$id]=$check c_na[$id]=$na
  c_fail[$id]=''
}

o=$tmp/out i=$tmp/in
mb_big=$(awk 'BEGIN { printf "%.1f", 6144 * 6144 * 3 / 2 / 1048576 + 64 }')

job_convert_colour() {
  printf '255 0 0\n' >"$i/red.txt"
  cmd convert-colour colourconv --vs transicc --need '<= 2x transicc wall, <= 20 MB' \
    --check wall:transicc:2 --check rssmb:20 -- "$cc" convert srgb lab 1 0 0
  cmd convert-colour transicc --stdin "$i/red.txt" -- transicc '-i*sRGB' '-o*Lab' -n
}
job_png_copy() {
  photo 2048 1 "$i/p2048.png"
  cmd png-copy colourconv --out "$o/copy-cc.png" --vs vips \
    --need '<= 1x vips wall, <= 1.5x vips RSS' --check wall:vips:1 --check rss:vips:1.5 \
    -- "$cc" image "$i/p2048.png" "$o/copy-cc.png"
  cmd png-copy vips --out "$o/copy-vips.png" -- vips copy "$i/p2048.png" "$o/copy-vips.png"
  cmd png-copy imagemagick --out "$o/copy-im.png" --vs vips \
    -- "$im_convert" "$i/p2048.png" "$o/copy-im.png"
}
job_composite_p3() {
  photo 1024 2 "$i/bg1024.png"
  foreground 1024 "$i/fg1024.png"
  if [[ ! -e $i/fg1024-p3.png ]] &&
    ! "$cc" image "$i/fg1024.png" "$i/fg1024-p3.png" --to display-p3 >"$tmp/log/fg-p3.txt" 2>&1; then
    notes+=("composite-p3: could not make the Display P3 foreground: $(head -n1 "$tmp/log/fg-p3.txt")")
  fi
  local na=''
  [[ -e $i/fg1024-p3.png ]] || na='n/a (no P3 foreground)'
  cmd composite-p3 colourconv-p3 --out "$o/comp-p3.png" --vs colourconv-same --na "$na" \
    --need '<= 1.5x same-space wall' --check wall:colourconv-same:1.5 \
    -- "$cc" composite "$i/fg1024-p3.png" "$i/bg1024.png" "$o/comp-p3.png"
  cmd composite-p3 colourconv-same --out "$o/comp-same.png" --vs imagemagick \
    --need '<= 0.5x IM wall (2x faster)' --check wall:imagemagick:0.5 \
    -- "$cc" composite "$i/fg1024.png" "$i/bg1024.png" "$o/comp-same.png"
  cmd composite-p3 imagemagick --out "$o/comp-im.png" \
    -- "$im_convert" "$i/bg1024.png" "$i/fg1024.png" -composite "$o/comp-im.png"
}
job_fs_16() {
  photo 2048 1 "$i/p2048.png"
  palette_files
  cmd fs-16 colourconv --out "$o/fs-cc.png" --vs imagemagick \
    --need '<= 0.333x IM wall (3x faster)' --check wall:imagemagick:0.3333 \
    -- "$cc" image "$i/p2048.png" "$o/fs-cc.png" --dither floyd-steinberg --palette "$i/pal.hex"
  cmd fs-16 imagemagick --out "$o/fs-im.png" \
    -- "$im_convert" "$i/p2048.png" -dither FloydSteinberg -remap "$i/pal.png" "$o/fs-im.png"
}
job_ordered_8x8() {
  photo 2048 1 "$i/p2048.png"
  cmd ordered-8x8 colourconv --out "$o/bayer-cc.png" --vs imagemagick \
    --need '<= 0.5x IM wall (2x faster)' --check wall:imagemagick:0.5 \
    -- "$cc" image "$i/p2048.png" "$o/bayer-cc.png" --dither bayer8 --levels 2
  cmd ordered-8x8 imagemagick --out "$o/bayer-im.png" \
    -- "$im_convert" "$i/p2048.png" -ordered-dither o8x8,2 "$o/bayer-im.png"
}
job_quantise_256() {
  photo 1024 3 "$i/p1024.png"
  cmd quantise-256 colourconv --out "$o/q-cc.png" --vs imagemagick --vs pngquant \
    --need '<= 0.5x IM wall, < pngquant wall' --check wall:imagemagick:0.5 --check faster:pngquant \
    -- "$cc" image "$i/p1024.png" "$o/q-cc.png" --palette 256
  cmd quantise-256 imagemagick --out "$o/q-im.png" \
    -- "$im_convert" "$i/p1024.png" +dither -colors 256 "$o/q-im.png"
  cmd quantise-256 pngquant --out "$o/q-pngquant.png" \
    -- pngquant --nofs --force --output "$o/q-pngquant.png" 256 -- "$i/p1024.png"
}
job_big_p3() {
  photo 6144 4 "$i/p6144.png"
  cmd big-p3 colourconv --out "$o/big-p3.png" --need "<= $mb_big MB (pixels/2 + 64 MB)" \
    --check "rssmb:$mb_big" -- "$cc" image "$i/p6144.png" "$o/big-p3.png" --to display-p3
}
job_big_fs_16() {
  photo 6144 4 "$i/p6144.png"
  palette_files
  cmd big-fs-16 colourconv --out "$o/big-fs.png" --need "<= $mb_big MB (pixels/2 + 64 MB)" \
    --check "rssmb:$mb_big" \
    -- "$cc" image "$i/p6144.png" "$o/big-fs.png" --dither floyd-steinberg --palette "$i/pal.hex"
}
job_raw_threads() {
  photo 4096 5 "$i/p4096.png"
  [[ -e $i/p4096.raw ]] || "$im_convert" "$i/p4096.png" -depth 8 "rgb:$i/p4096.raw"
  local raw=(--raw --width 4096 --height 4096 --in-format RGB888 --to display-p3 --format RGB888)
  local na=''
  if ! has_image_option --threads; then
    na='n/a (needs --threads)'
    notes+=("raw-threads: this colourconv has no --threads option (image --help); the row without it is today's figure")
  fi
  cmd raw-threads colourconv-t2 --out "$o/raw-t2.raw" --vs colourconv-t1 --na "$na" \
    --need '<= 0.625x t1 wall (1.6x), same bytes' --check wall:colourconv-t1:0.625 \
    --check cmp:colourconv-t1 \
    -- "$cc" image "$i/p4096.raw" "$o/raw-t2.raw" "${raw[@]}" --threads 2
  cmd raw-threads colourconv-t1 --out "$o/raw-t1.raw" --na "$na" \
    -- "$cc" image "$i/p4096.raw" "$o/raw-t1.raw" "${raw[@]}" --threads 1
  cmd raw-threads colourconv-default --out "$o/raw-default.raw" --vs colourconv-t1 \
    -- "$cc" image "$i/p4096.raw" "$o/raw-default.raw" "${raw[@]}"
}

selected=()
for j in "${jobs_all[@]}"; do
  if [[ -z $only ]] || grep -qE -- "$only" <<<"$j"; then selected+=("$j"); fi
done
((${#selected[@]})) || die "--only '$only' matches no job (${jobs_all[*]})"
for j in "${selected[@]}"; do "job_${j//-/_}"; done

# ---- running ---------------------------------------------------------------------------------
# run_one ID: one run; appends the wall time (us) and peak RSS (KiB) to the ID's files, or
# records the failure (the command is not run again).
key() { printf '%s' "${1//\//__}"; }
run_one() {
  local id=$1 k t0 t1 rc=0
  local -a argv
  k=$(key "$id")
  eval "argv=(${c_argv[$id]})"
  [[ -n ${c_out[$id]} ]] && rm -f -- "${c_out[$id]}"
  t0=$EPOCHREALTIME
  "$time_bin" -f '%M' -o "$tmp/log/$k.rss" -- "${argv[@]}" <"${c_stdin[$id]}" \
    >"$tmp/log/$k.stdout" 2>"$tmp/log/$k.stderr" || rc=$?
  t1=$EPOCHREALTIME
  if ((rc != 0)); then
    local msg
    msg=$(grep -v "^Command exited" "$tmp/log/$k.stderr" | head -n1 | cut -c1-70 || true)
    c_fail[$id]="failed (exit $rc${msg:+: $msg})"
    return 0
  fi
  ((${2:-1})) || return 0  # the warm-up is not counted
  echo $((${t1/./} - ${t0/./})) >>"$tmp/log/$k.wall"
  tail -n1 "$tmp/log/$k.rss" >>"$tmp/log/$k.kib"
}
runnable() { [[ -z ${c_na[$1]} && -z ${c_fail[$1]} ]]; }

total=$((runs + 1))
for ((r = 0; r <= runs; r++)); do
  echo "bench-cli: run $((r + 1))/$total$( ((r)) || echo ' (warm-up, not counted)')" >&2
  for id in "${ids[@]}"; do
    runnable "$id" || continue
    run_one "$id" "$r"
  done
done

# ---- medians, ratios, targets ----------------------------------------------------------------
median() { sort -g "$1" | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
declare -A m_wall m_mb
for id in "${ids[@]}"; do
  runnable "$id" || continue
  k=$(key "$id")
  m_wall[$id]=$(median "$tmp/log/$k.wall" | awk '{ printf "%.6f", $1 / 1e6 }')
  m_mb[$id]=$(median "$tmp/log/$k.kib" | awk '{ printf "%.3f", $1 / 1024 }')
done
fmt() { awk -v x="$1" -v f="$2" 'BEGIN { printf f, x }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "inf" }'; }
le() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a <= b) }'; }
lt() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }

# holds ID: "yes", "no: what failed", or "n/a: why"
holds() {
  local id=$1 job=${c_job[$1]} spec what ref k r bad='' na=''
  [[ -n ${c_check[$id]} ]] || { echo '-'; return; }
  for spec in ${c_check[$id]}; do
    IFS=: read -r what ref k <<<"$spec"
    local rid="$job/$ref"
    case $what in
      wall | faster | rss | cmp)
        if ! runnable "$rid"; then na+="${na:+; }$ref did not run"; continue; fi ;;
    esac
    case $what in
      wall)
        r=$(ratio "${m_wall[$id]}" "${m_wall[$rid]}")
        le "$r" "$k" || bad+="${bad:+; }wall ${r}x $ref > ${k}x" ;;
      faster)
        r=$(ratio "${m_wall[$id]}" "${m_wall[$rid]}")
        lt "${m_wall[$id]}" "${m_wall[$rid]}" || bad+="${bad:+; }wall ${r}x $ref" ;;
      rss)
        r=$(ratio "${m_mb[$id]}" "${m_mb[$rid]}")
        le "$r" "$k" || bad+="${bad:+; }RSS ${r}x $ref > ${k}x" ;;
      rssmb)
        le "${m_mb[$id]}" "$ref" || bad+="${bad:+; }RSS $(fmt "${m_mb[$id]}" %.1f) MB > $ref MB" ;;
      cmp)
        cmp -s -- "${c_out[$id]}" "${c_out[$rid]}" || bad+="${bad:+; }output differs from $ref" ;;
    esac
  done
  if [[ -n $bad ]]; then echo "no: $bad"
  elif [[ -n $na ]]; then echo "n/a: $na"
  else echo yes
  fi
}

header=(job command 'wall s' 'peak MB' 'ratio (wall)' need holds)
rows=()  # cells joined by a tab
for id in "${ids[@]}"; do
  wall='' mb='' rat='' hold=''
  if [[ -n ${c_na[$id]} ]]; then
    wall=${c_na[$id]} mb='-' rat='-' hold='n/a'
  elif [[ -n ${c_fail[$id]} ]]; then
    wall=${c_fail[$id]} mb='-' rat='-' hold='n/a'
  else
    wall=$(fmt "${m_wall[$id]}" %.3f) mb=$(fmt "${m_mb[$id]}" %.1f)
    for ref in ${c_vs[$id]}; do
      rid="${c_job[$id]}/$ref"
      runnable "$rid" && rat+="${rat:+, }$(ratio "${m_wall[$id]}" "${m_wall[$rid]}")x $ref"
    done
    hold=$(holds "$id")
  fi
  rows+=("${c_job[$id]}"$'\t'"${c_show[$id]}"$'\t'"$wall"$'\t'"$mb"$'\t'"${rat:--}"$'\t'"${c_need[$id]:--}"$'\t'"$hold")
done

# ---- quality of the 256-colour quantisation --------------------------------------------------
# Each tool's last timed output scored against the original by `colourconv compare` (CIEDE2000,
# the figure colourconv's --json reports for its own result), with ImageMagick's RMSE beside it.
quality=()
if [[ " ${selected[*]} " == *' quantise-256 '* ]]; then
  quality+=("256-colour quantisation of p1024.png, each result against the original (colourconv compare; ImageMagick compare -metric RMSE):")
  for l in colourconv imagemagick pngquant; do
    id=quantise-256/$l
    if ! runnable "$id" || [[ ! -e ${c_out[$id]} ]]; then continue; fi
    de=$("$cc" compare "$i/p1024.png" "${c_out[$id]}" --precision 4 2>&1 |
      awk '/^mean_delta_e_2000/ { m = $2 } /^p95_delta_e_2000/ { p = $2 } END { print m " (p95 " p ")" }')
    rmse=$("$im_compare" -metric RMSE "$i/p1024.png" "${c_out[$id]}" null: 2>&1 || true)
    rmse=${rmse##*(} rmse=${rmse%)}
    quality+=("  $l: mean CIEDE2000 $de, RMSE $rmse (of full scale)")
  done
fi

# ---- printing --------------------------------------------------------------------------------
echo "colourconv: $cc_version ($cc_given$([[ $cc == "$cc_given" ]] || echo ', timed as a copy made at the start'))"
echo "anchors: $("$im_convert" -version | head -n1 | cut -d' ' -f2-3), $(vips --version), pngquant $(pngquant --version 2>&1 | head -n1 | cut -d' ' -f1), transicc (LittleCMS $(transicc </dev/null 2>&1 | sed -n 's/.*\[LittleCMS \([0-9.]*\)\].*/\1/p' | head -n1))"
echo "ImageMagick binary: $im_convert"
echo "machine: $(nproc) CPUs, $(uname -m); $runs timed runs each, interleaved; medians"
echo
if ((markdown)); then
  printf '|'; printf ' %s |' "${header[@]}"; echo
  echo "|---|---|--:|--:|---|---|---|"
  for row in "${rows[@]}"; do
    IFS=$'\t' read -r -a cells <<<"$row"
    cells[1]="\`${cells[1]}\`"
    printf '|'; printf ' %s |' "${cells[@]//|/\\|}"; echo
  done
else
  widths=()
  for c in "${!header[@]}"; do widths[c]=${#header[c]}; done
  for row in "${rows[@]}"; do
    IFS=$'\t' read -r -a cells <<<"$row"
    for c in "${!cells[@]}"; do ((${#cells[c]} > widths[c])) && widths[c]=${#cells[c]}; done
  done
  line() {
    local c out=''
    for c in "${!header[@]}"; do
      if ((c == 2 || c == 3)); then out+=$(printf '%*s  ' "${widths[c]}" "${1:-}")
      else out+=$(printf '%-*s  ' "${widths[c]}" "${1:-}"); fi
      shift || true
    done
    echo "${out%"${out##*[! ]}"}"
  }
  line "${header[@]}"
  for row in "${rows[@]}"; do
    IFS=$'\t' read -r -a cells <<<"$row"
    line "${cells[@]}"
  done
fi
if ((${#quality[@]})); then echo; printf '%s\n' "${quality[@]}"; fi
if ((${#notes[@]})); then echo; printf '%s\n' "${notes[@]}"; fi
