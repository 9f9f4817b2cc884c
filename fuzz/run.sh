#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzz build for SECONDS each, from a seed corpus made of the files in
# data/ (and the corpus a previous run grew in BUILD/fuzz/corpus). A finding stops with the input saved
# as BUILD/fuzz/<target>-crash-* and a non-zero exit.
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DSUFFOSION_FUZZ=ON \
#     -DSUFFOSION_TESTS=OFF -DSUFFOSION_BENCH=OFF && cmake --build build-fuzz --target fuzz_scene fuzz_site fuzz_tables fuzz_checkpoint
#   fuzz/run.sh build-fuzz 60
set -euo pipefail
build=${1:?the fuzz build folder}
seconds=${2:-60}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
data="$here/../data"
corpus="$build/fuzz/corpus"
mkdir -p "$corpus"/{scene,site,tables,checkpoint}
cp "$data"/scenes/*.toml "$corpus/scene/"
cp "$data"/sites/*.toml "$corpus/site/"
# The table readers take their kind from the first byte (fuzz_tables.cpp): 0 atlas, 1 lab, 2 heads,
# 3 district, 4 survey, 5 an export to import.
{ printf '\x00'; head -c 20000 "$data/atlas/atlas_runs.csv"; } > "$corpus/tables/atlas"
for lab in "$data"/lab/*.csv; do { printf '\x01'; cat "$lab"; } > "$corpus/tables/lab_$(basename "$lab")"; done
printf '\x02# a flood\ntime_s,surface_head_m\n0,0\n86400,1.5\n172800,2.0\n259200,0\n' > "$corpus/tables/heads"
{ printf '\x03'; cat "$data/sites/checy_streets.csv"; } > "$corpus/tables/district"
{ printf '\x04'; cat "$data/field/checy_2016.csv"; } > "$corpus/tables/survey"
{ printf '\x05'; head -n 12 "$data/atlas/atlas_runs.csv"; } > "$corpus/tables/export"
# Checkpoints: an envelope to take apart, and a payload of a few plain numbers to wrap.
printf '\x00SUFFCKPT\x09\x00\x00\x00\x08\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00' > "$corpus/checkpoint/envelope"
printf '\x01\x00\x00\x00\x00\x00\x00\x00\x00' > "$corpus/checkpoint/empty_system"
status=0
for target in scene site tables checkpoint; do
  echo "fuzz_$target: ${seconds} s"
  (cd "$build/fuzz" && "./fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
     -artifact_prefix="fuzz_$target-" -print_final_stats=1 "corpus/$target" 2>&1 |
     grep -E '^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss|==[0-9]+==ERROR|SUMMARY|not suffosion|an error without)' ) ||
    true
  if compgen -G "$build/fuzz/fuzz_$target-crash-*" > /dev/null || compgen -G "$build/fuzz/fuzz_$target-leak-*" > /dev/null; then
    echo "fuzz_$target: a finding, saved in $build/fuzz/" >&2
    status=1
  fi
done
exit $status
