#!/usr/bin/env bash
# The trough's width without the side walls: the coarse grid's weak covers (Coh 10, 30) at H = 13.5 cm on a
# sample of 4.4 H (0.6 m instead of 0.4 m), where most troughs of coarse.sh reached the walls. Resumable.
#   data/atlas/wide.sh BINARY RUNS_DIR      e.g. build/app/suffosion /work/atlas_runs
set -euo pipefail
bin=${1:?the suffosion binary}
runs=${2:?the folder of the atlas runs and its store}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
"$bin" map "$here/../scenes/paper_dropout.toml" --vary sample.cohesion_number=10,30 --vary fluid.inlet_pressure=250,1000 \
  --set sample.length=0.6 --set sample.height=0.135 --set lattice.nodes_per_diameter=7 --set dem.substeps=3 \
  --set lattice.raise_speed=true --set lattice.smagorinsky=0.2 --set output.vtk=false --set output.interval=0.25 \
  --set run.duration=1.0 --seeds 2 --store "$runs/atlas.sqlite" --out "$runs/wide_H0.135"
