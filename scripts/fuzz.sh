#!/usr/bin/env bash
# Fuzz every target for SECONDS each (default 30) with libFuzzer, over the
# AddressSanitizer + UBSan build of the `fuzz` preset (clang), starting from
# the seed corpus in tests/fuzz/corpus. A crash stops with the target's
# report and the input saved under build/fuzz/crashes/TARGET/ (copy it to
# tests/fuzz/regressions/TARGET/ once fixed, so the suite replays it).
#   scripts/fuzz.sh [SECONDS] [TARGET...]
# Installs clang and libFuzzer from Debian when missing (as root).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(spectral_csv palette_file icc_profile conversion raw_pixels image_file)

source scripts/debian-packages.sh
install_missing fuzz clang libclang-rt-14-dev

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc 2>/dev/null || echo 2)"

# Leaks are not this run's question (OpenImageIO keeps caches for the
# process's life); everything else ASan and UBSan find stops the run.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
printf '%-14s %12s %8s %s\n' target executions crashes corpus
for t in "${targets[@]}"; do
  work=build/fuzz/corpus/$t crashes=build/fuzz/crashes/$t
  mkdir -p "$work" "$crashes"
  cp -n tests/fuzz/corpus/"$t"/* "$work"/ 2>/dev/null || true
  log=build/fuzz/$t.log
  set +e
  build/fuzz/fuzz/fuzz_"$t" "$work" -max_total_time="$seconds" -rss_limit_mb=2048 \
    -artifact_prefix="$crashes"/ -print_final_stats=1 >"$log" 2>&1
  rc=$?
  set -e
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)
  # crash-, oom-, timeout- and leak- files are findings; slow-unit- files
  # only mark inputs that took long (a loaded machine makes many).
  found=$(find "$crashes" -type f ! -name 'slow-unit-*' | wc -l)
  printf '%-14s %12s %8s %s\n' "$t" "${runs:-0}" "$found" "$(ls "$work" | wc -l) inputs"
  if ((rc != 0)); then
    status=1
    echo "fuzz: $t failed (exit $rc); its report:" >&2
    grep -m 40 -E 'ERROR|SUMMARY|property failed|#[0-9]+ 0x|artifact' "$log" >&2 || tail -40 "$log" >&2
  fi
done
exit $status
