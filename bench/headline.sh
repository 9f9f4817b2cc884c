#!/usr/bin/env bash
# The headline figure: wall time per simulated second of the paper's dropout scene (Fig. 9: 1333 x 833 nodes,
# 6245 grains, 1 kPa), as `suffosion run` runs it to 1 s with its outputs, at 2 threads, double and float;
# split by the run's own series (its wall_s column) into the standing cover, from the start to the run's t0,
# and the collapse, from t0 to the end. Beside it, at 1 and 2 threads, the coupled step at the run's start
# and at its end (its checkpoint at 1 s: in the collapse when t0 came before) timed by bench_coupled, with
# the pure-fluid step with the same mask, this machine's in-place bandwidth and memory latency measured in
# the same run, and the step's floor (the fluid at that bandwidth's roofline plus the grains as measured,
# for this layout and for a fluid-only one). Last, the atlas's screening run (7 nodes per diameter, 3 DEM
# steps, data/atlas/coarse.sh) to 1 s on one thread, one run per core at once, as the atlas's lanes run:
# the atlas's runs per hour on this machine.
#   bench/headline.sh OUT_DIR BUILD_DIR [BUILD_DIR ...] [--json FILE]    e.g. bench/headline.sh /tmp/headline build
# OUT_DIR/NAME (NAME: a build folder's name) is emptied first. With several builds (an old and a new one),
# each case runs on every build in turn before the next case, so that a slow spell of the shared machine
# falls on all of them. About 12 min a build on 2 cores; nothing else should run meanwhile. The JSON
# (OUT_DIR/headline.json, or --json FILE) holds every figure (bench/json_to_markdown.py writes it as
# Markdown: docs/tables.sh, docs/performance.md).
set -euo pipefail
arguments=()
json=""
while [ $# -gt 0 ]; do
  if [ "$1" = --json ]; then
    json=${2:?--json needs a file}
    shift 2
  else
    arguments+=("$1")
    shift
  fi
done
set -- "${arguments[@]}"
out=${1:?the folder for the runs and headline.json}
shift
[ $# -ge 1 ] || { echo "headline.sh: give at least one build folder (with app/suffosion and bench/bench_coupled)" >&2; exit 2; }
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
builds=()
for b in "$@"; do
  b=$(realpath "$b")
  for program in app/suffosion bench/bench_coupled; do
    [ -x "$b/$program" ] || { echo "headline.sh: $b/$program is missing: build it first (./setup.sh build makes both)" >&2; exit 2; }
  done
  for seen in "${builds[@]}"; do
    [ "$(basename "$seen")" != "$(basename "$b")" ] || { echo "headline.sh: two builds named $(basename "$b"): their runs would share a folder" >&2; exit 2; }
  done
  builds+=("$b")
done
mkdir -p "$out"
out=$(realpath "$out")
# Each build's folder of runs (and the run store in it) is the bench's own: emptied, so that a second
# bench into the same OUT_DIR starts its runs afresh instead of meeting the first one's as finished. It must
# not hold a build (OUT_DIR the build's parent folder would empty the build itself).
for b in "${builds[@]}"; do
  for kept in "${builds[@]}"; do
    case "$kept/" in "$out/$(basename "$b")/"*)
      echo "headline.sh: $out/$(basename "$b") would hold the runs and holds the build $kept: give another OUT_DIR" >&2
      exit 2 ;;
    esac
  done
done
for b in "${builds[@]}"; do rm -rf "${out:?}/$(basename "$b")"; done
[ -n "$json" ] || json="$out/headline.json"
scene="$here/data/scenes/paper_dropout.toml"
cores=$(nproc)
# The atlas's screening settings (data/atlas/coarse.sh), without its pictures.
screening=(--set lattice.nodes_per_diameter=7 --set dem.substeps=3 --set lattice.raise_speed=true
           --set lattice.smagorinsky=0.2 --set output.vtk=false --set output.png=false)
records="$out/records.jsonl"
: > "$records"

# run LABEL BUILD THREADS ARGS...: a whole run to 1 s; its wall time and series go into the records.
run() {
  local label=$1 build=$2 threads=$3
  shift 3
  local dir="$out/$(basename "$build")/$label"
  rm -rf "$dir"
  mkdir -p "$(dirname "$dir")"
  local started ended
  started=$(date +%s.%N)
  OMP_NUM_THREADS=$threads "$build/app/suffosion" run "$scene" --set run.duration=1.0 "$@" --out "$dir" \
    > "$dir.log" 2>&1 || { echo "headline.sh: the run $label of $build failed: see $dir.log" >&2; exit 1; }
  ended=$(date +%s.%N)
  python3 - "$dir" "$label" "$build" "$threads" "$started" "$ended" >> "$records" <<'PY'
import csv, json, sys
d, label, build, threads, started, ended = sys.argv[1:]
rows = list(csv.DictReader(open(f"{d}/timeseries.csv")))
analysis = {r["key"]: r["value"] for r in csv.DictReader(open(f"{d}/analysis.csv"))}
t0 = float(analysis.get("t0_s", "nan") or "nan")
def rate(a, b):  # wall seconds per simulated second between the series rows nearest to times a and b
    pick = lambda t: min(rows, key=lambda r: abs(float(r["time_s"]) - t))
    ra, rb = pick(a), pick(b)
    dt = float(rb["time_s"]) - float(ra["time_s"])
    return (float(rb["wall_s"]) - float(ra["wall_s"])) / dt if dt > 0 else None
end = float(rows[-1]["time_s"])
command_s = float(ended) - float(started)
record = {"kind": "run", "case": label, "build": build, "threads": int(threads), "simulated_s": end,
          "run_wall_s": float(rows[-1]["wall_s"]), "command_wall_s": command_s,
          "t0_s": t0 if t0 == t0 else None, "wall_s_per_simulated_s": rate(0.0, end),
          "standing_s_per_simulated_s": rate(0.0, t0) if t0 == t0 and t0 > 0.05 else None,
          "collapse_s_per_simulated_s": rate(t0, end) if t0 == t0 and end - t0 > 0.05 else None,
          "grains_end": int(rows[-1]["grains"])}
print(json.dumps(record))
PY
}

# stretch LABEL BUILD THREADS STATE SCENE [ARGS...]: bench_coupled on the run's state at its start or at its
# end (its checkpoint at 1 s).
stretch() {
  local label=$1 build=$2 threads=$3 state=$4 resolved=$5
  shift 5
  local dir="$out/$(basename "$build")/$label"
  local json="$dir.$state.$threads.json"
  local from=()
  [ "$state" = end ] && from=(--checkpoint "$dir/checkpoint.bin")
  "$build/bench/bench_coupled" --scene "$resolved" "${from[@]}" --threads "$threads" --json "$json" "$@" \
    > "$json.log" 2>&1 || { echo "headline.sh: bench_coupled on $label ($state) failed: see $json.log" >&2; exit 1; }
  python3 - "$json" "$label" "$build" "$state" >> "$records" <<'PY'
import json, sys
path, label, build, state = sys.argv[1:]
j = json.load(open(path))
keep = ["threads", "grains", "boundary_links", "coupled_step_s", "fluid_only_step_s", "ratio",
        "fluid_only_roofline_fraction", "mapping_s", "topology_s", "fluid_s", "grains_s", "in_place_gb_s",
        "latency_ns", "wall_s_per_simulated_s", "floor_s_per_simulated_s",
        "fluid_only_layout_floor_s_per_simulated_s"]
print(json.dumps({"kind": "stretch", "case": label, "build": build, "state": state, **{k: j[k] for k in keep}}))
PY
}

for precision in double float; do
  for b in "${builds[@]}"; do
    echo "headline: the paper's dropout to 1 s, $precision, 2 threads, $(basename "$b")" >&2
    run "paper_$precision" "$b" 2 --set lattice.precision=\"$precision\"
  done
done
for b in "${builds[@]}"; do
  echo "headline: the atlas's screening run to 1 s, double, 1 thread, $cores at once, $(basename "$b")" >&2
  lanes=()
  for lane in $(seq 1 "$cores"); do
    run "screening_$lane" "$b" 1 "${screening[@]}" &
    lanes+=($!)
  done
  for pid in "${lanes[@]}"; do wait "$pid" || exit 1; done
done
for label in paper_double paper_float screening_1; do
  for state in start end; do
    for threads in 1 2; do
      [ "$label" = screening_1 ] && [ "$threads" = 2 ] && continue  # the atlas runs one thread a run
      for b in "${builds[@]}"; do
        echo "headline: bench_coupled, $label, $state, $threads threads, $(basename "$b")" >&2
        stretch "$label" "$b" "$threads" "$state" "$out/$(basename "$b")/$label/scene.resolved.toml" --steps 100
      done
    done
  done
done

python3 - "$records" "$json" <<'PY'
import json, sys
records = [json.loads(line) for line in open(sys.argv[1])]
runs = [{k: v for k, v in r.items() if k != "kind"} for r in records if r["kind"] == "run"]
stretches = [{k: v for k, v in r.items() if k != "kind"} for r in records if r["kind"] == "stretch"]
atlas = []  # the screening runs of a build, run at once one a core: the slowest sets the atlas's rate
for build in dict.fromkeys(r["build"] for r in runs):
    lanes = [r for r in runs if r["build"] == build and r["case"].startswith("screening_")]
    slowest = max(r["command_wall_s"] for r in lanes)
    atlas.append({"build": build, "runs_at_once": len(lanes), "slowest_command_wall_s": slowest,
                  "runs_of_1_s_per_hour": len(lanes) * 3600.0 / slowest})
json.dump({"scene": "data/scenes/paper_dropout.toml", "runs": runs, "stretches": stretches, "atlas": atlas},
          open(sys.argv[2], "w"), indent=1)
print("targets at 2 threads: the whole run <= 100 s per simulated second in double, <= 65 s in float; "
      "coupled / pure-fluid step <= 1.25 standing and in the collapse")
for r in runs:
    w = r["wall_s_per_simulated_s"]
    line = f"{r['case']:>12} {r['threads']} threads ({r['build']}): {w:.0f} s per simulated second"
    if r["standing_s_per_simulated_s"]:
        line += f" (standing {r['standing_s_per_simulated_s']:.0f} s to t0 = {r['t0_s']:.3f} s"
        line += f", collapse {r['collapse_s_per_simulated_s']:.0f} s)" if r["collapse_s_per_simulated_s"] else ")"
    print(line)
for a in atlas:
    print(f"the atlas ({a['build']}): {a['runs_of_1_s_per_hour']:.1f} screening runs of 1 s an hour, "
          f"{a['runs_at_once']} at once on one thread each (the slowest took {a['slowest_command_wall_s']:.0f} s)")
for s in stretches:
    print(f"{s['case']:>12} {s['state']:>9} {s['threads']} threads ({s['build']}): step {1e3 * s['coupled_step_s']:.2f} ms, "
          f"ratio {s['ratio']:.2f}, pure fluid at {100 * s['fluid_only_roofline_fraction']:.0f} % of the roofline "
          f"({s['in_place_gb_s']:.0f} GB/s, {s['latency_ns']:.0f} ns), {s['wall_s_per_simulated_s']:.0f} s per simulated second, "
          f"floor {s['floor_s_per_simulated_s']:.0f} s (fluid-only layout {s['fluid_only_layout_floor_s_per_simulated_s']:.0f} s)")
print(f"JSON: {sys.argv[2]}")
PY
