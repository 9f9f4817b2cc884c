#!/usr/bin/env bash
# Float against double on the atlas's screening runs: points of the atlas (13.5 cm, 1 kPa, the settings of
# coarse.sh at 7 nodes per diameter) run again with the populations stored in float (lattice.precision =
# "float"; the grains stay in double), two packings each, beside their double runs; the atlas's report
# tabulates both with their regimes and wall time ("Resolution").
#   data/atlas/float_check.sh BINARY RUNS_DIR [COH@DURATION ...]
# Default: a weak cover (Coh 30, subsides), the paper's dropout point (Coh 95) and its 1.25 kPa dropout,
# and a strong cover (Coh 150, holds for 2 s). One map per point; resumable (suffosion map keeps finished
# runs, resumes interrupted ones).
set -euo pipefail
bin=${1:?the suffosion binary}
runs=${2:?the folder of the atlas runs and its store}
shift 2
points=("$@")
[ ${#points[@]} -gt 0 ] || points=(30@1000@1.0 95@1250@2.0 95@1000@1.0 150@1000@2.0)
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
for point in "${points[@]}"; do
  IFS=@ read -r coh pressure duration <<< "$point"
  status=0
  "$bin" map "$here/../scenes/paper_dropout.toml" --vary sample.cohesion_number="$coh" \
    --set 'lattice.precision="float"' --set sample.height=0.135 --set fluid.inlet_pressure="$pressure" \
    --set run.duration="$duration" --set lattice.nodes_per_diameter=7 --set dem.substeps=3 \
    --set lattice.raise_speed=true --set lattice.smagorinsky=0.2 --set output.vtk=false --set output.png=false \
    --set output.interval=0.25 --seeds 2 --store "$runs/atlas.sqlite" \
    --out "$runs/float_H0.135/coh${coh}_p${pressure}_t${duration}" || status=$?
  [ "$status" -eq 0 ] || [ "$status" -eq 4 ] || exit "$status"  # 4: runs failed, recorded; 5: interrupted
done
