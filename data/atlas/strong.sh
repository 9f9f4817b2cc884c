#!/usr/bin/env bash
# The regime atlas between the stable strong covers (Coh 150 at 1 and 2 kPa) and the paper's subsidence
# (Coh 377 at 9.6 kPa), with the screening settings of coarse.sh, 13.5 cm, 2 s: without these points the
# regime model reads the paper's subsidence case as a stable cavity, extrapolating from Coh 150.
# One cohesion number per call, so that two processes can share the store:
#   data/atlas/strong.sh BINARY RUNS_DIR [COH]      (COH = 150, 250 or 377; all three when left out)
# Resumable (suffosion map keeps finished runs, resumes interrupted ones).
set -euo pipefail
bin=${1:?the suffosion binary}
runs=${2:?the folder of the atlas runs and its store}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
screening=(--set lattice.nodes_per_diameter=7 --set dem.substeps=3 --set lattice.raise_speed=true
  --set lattice.smagorinsky=0.2 --set output.vtk=false --set output.interval=0.25 --seeds 2
  --store "$runs/atlas.sqlite")
pressures() {
  case $1 in
    150) echo 4000,9600 ;;
    250) echo 2000,4000,9600 ;;
    377) echo 2000,4000 ;;
    *) echo "strong.sh: no pressures for Coh $1 (150, 250 or 377)" >&2; return 2 ;;
  esac
}
for coh in ${3:-150 250 377}; do
  "$bin" map "$here/../scenes/paper_dropout.toml" --vary sample.cohesion_number="$coh" \
    --vary fluid.inlet_pressure="$(pressures "$coh")" --set sample.height=0.135 --set run.duration=2.0 \
    "${screening[@]}" --out "$runs/strong_coh${coh}_H0.135"
done
