#!/usr/bin/env bash
# Error against run time over the lattice's resolution: points of the atlas (the screening settings of
# coarse.sh) run again at other resolutions beside their 7-node runs; the atlas's report tabulates the
# regimes and the wall time per run at each resolution ("Resolution").
#   data/atlas/resolution.sh BINARY RUNS_DIR [COH@NODES@DURATION[@H@P_INLET] ...]
# Default: the paper's dropout point (Coh 95) and a weak cover (Coh 30) at 5 nodes, 1 s; Coh 150 at 5 nodes,
# 2 s (as its 7-node runs); Coh 30 at 10 nodes, 1 s (about 15 minutes a run on one core), all at H = 13.5 cm
# and 1 kPa; and the thin cover's collapse at 1.4 kPa (8.5 cm, Coh 95: undecided between a dropout and a
# subsidence at 7 nodes) at 10 nodes. One map per point; resumable (suffosion map keeps finished runs,
# resumes interrupted ones).
set -euo pipefail
bin=${1:?the suffosion binary}
runs=${2:?the folder of the atlas runs and its store}
shift 2
points=("$@")
[ ${#points[@]} -gt 0 ] || points=(95@5@1.0 30@5@1.0 150@5@2.0 30@10@1.0 95@10@1.0@0.085@1400)
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
for point in "${points[@]}"; do
  IFS=@ read -r coh nodes duration height pressure <<< "$point"
  height=${height:-0.135}
  pressure=${pressure:-1000}
  # The DEM's sub-steps per LBM step: at 5 nodes per diameter the LBM step is longer than the lightest grain's
  # stable DEM step allows with 3 (the program says so and names 4).
  substeps=3
  [ "$nodes" -gt 5 ] || substeps=4
  folder="$runs/resolution_H$height/coh${coh}_n${nodes}_s${substeps}_t${duration}"
  [ "$pressure" = 1000 ] || folder="${folder}_p$pressure"
  status=0
  "$bin" map "$here/../scenes/paper_dropout.toml" --vary sample.cohesion_number="$coh" \
    --vary lattice.nodes_per_diameter="$nodes" --set sample.height="$height" --set fluid.inlet_pressure="$pressure" \
    --set run.duration="$duration" --set dem.substeps="$substeps" --set lattice.raise_speed=true \
    --set lattice.smagorinsky=0.2 --set output.vtk=false --set output.png=false --set output.interval=0.25 \
    --seeds 2 --store "$runs/atlas.sqlite" --out "$folder" || status=$?
  [ "$status" -eq 0 ] || [ "$status" -eq 4 ] || exit "$status"  # 4: runs failed, recorded; 5: interrupted
done
