#!/usr/bin/env bash
# The regime atlas between the stable strong covers (Coh 150 at 1 and 2 kPa) and the paper's subsidence
# (Coh 377 at 9.6 kPa), with the screening settings of coarse.sh, 13.5 cm: without these points the regime
# model reads the paper's subsidence case as a stable cavity, extrapolating from Coh 150.
#   data/atlas/strong.sh BINARY RUNS_DIR [COH@PRESSURE ...]
# Points in the order given (default: the high pressures first); 2 s each, 0.5 s at 9.6 kPa as the paper's
# subsidence runs (at 1 s, Coh 250's jet through the drained orifice passed the lattice's velocity limit on
# both packings after the collapse). A point whose runs fail is recorded so, and the next one runs. One map
# per point, so that two processes can share the store on different points. Resumable (suffosion map keeps
# finished runs, resumes interrupted ones). Coh 250 and 377 at 2 kPa, and Coh 377 at 4 kPa, ran first as one map per cohesion
# number (strong_coh250_H0.135, strong_coh377_H0.135: `suffosion runs` lists their sweeps).
set -euo pipefail
bin=${1:?the suffosion binary}
runs=${2:?the folder of the atlas runs and its store}
shift 2
points=("$@")
[ ${#points[@]} -gt 0 ] || points=(250@9600 150@9600 250@4000 150@4000)
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
screening=(--set lattice.nodes_per_diameter=7 --set dem.substeps=3 --set lattice.raise_speed=true
  --set lattice.smagorinsky=0.2 --set output.vtk=false --set output.interval=0.25 --seeds 2
  --store "$runs/atlas.sqlite")
for point in "${points[@]}"; do
  coh=${point%@*} pressure=${point#*@}
  duration=2.0
  [ "$pressure" != 9600 ] || duration=0.5
  status=0
  "$bin" map "$here/../scenes/paper_dropout.toml" --vary sample.cohesion_number="$coh" \
    --vary fluid.inlet_pressure="$pressure" --set sample.height=0.135 --set run.duration="$duration" \
    "${screening[@]}" --out "$runs/strong_H0.135/coh${coh}_p${pressure}" || status=$?
  [ "$status" -eq 0 ] || [ "$status" -eq 4 ] || exit "$status"  # 4: runs failed, recorded; 5: interrupted
done
