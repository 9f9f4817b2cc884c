#!/usr/bin/env bash
# The regime atlas near the paper's cavity / dropout frontier (13.5 cm, Coh 50 and 95, 0.5-2 kPa), run for
# 2 s: at 1 s the coarse grid's Coh 95 runs at 1 kPa are still undecided. Same screening settings as
# coarse.sh. Resumable (suffosion map keeps finished runs, resumes interrupted ones).
#   data/atlas/frontier.sh BINARY RUNS_DIR
set -euo pipefail
bin=${1:?the suffosion binary}
runs=${2:?the folder of the atlas runs and its store}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
"$bin" map "$here/../scenes/paper_dropout.toml" --vary sample.cohesion_number=95,50 \
  --vary fluid.inlet_pressure=1000,500,2000 --set sample.height=0.135 --set lattice.nodes_per_diameter=7 \
  --set dem.substeps=3 --set lattice.raise_speed=true --set lattice.smagorinsky=0.2 --set output.vtk=false \
  --set output.interval=0.25 --set run.duration=2.0 --seeds 2 --store "$runs/atlas.sqlite" \
  --out "$runs/frontier_H0.135"
