#!/usr/bin/env bash
# The regime atlas at the paper's dropout and subsidence points, screened like the rest (7 nodes per
# diameter): the frontier map's undecided runs at Coh 95 and 1 kPa taken on to 4 s from their final state,
# and the paper's subsidence scene (9.6 kPa) at Coh 377 and 190, two packings each. Resumable: a folder
# already at 4 s is left alone; the map keeps its finished runs.
#   data/atlas/paper_points.sh BINARY RUNS_DIR
set -euo pipefail
bin=${1:?the suffosion binary}
runs=${2:?the folder of the atlas runs and its store}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
for seed in "$runs"/frontier_H0.135/sample.cohesion_number=95__fluid.inlet_pressure=1000/seed_*; do
  grep -q '^duration = 4$\|^duration = 4.0$' "$seed/scene.resolved.toml" && continue
  "$bin" run "$seed/scene.resolved.toml" --out "$seed" --resume --set run.duration=4.0 --store "$runs/atlas.sqlite"
done
"$bin" map "$here/../scenes/paper_subsidence.toml" --vary sample.cohesion_number=377,190 \
  --set lattice.nodes_per_diameter=7 --set dem.substeps=3 --set output.vtk=false --set output.interval=0.25 \
  --seeds 2 --store "$runs/atlas.sqlite" --out "$runs/paper_subsidence"
