#!/usr/bin/env bash
# The regime atlas's coarse grid: regime maps of the paper's dropout scene over the bond strength and the
# inlet pressure, at three cover thicknesses, two packings per point, screened at 7 nodes per diameter.
# Resumable: run it again with the same arguments and every finished run is kept (suffosion map).
#   data/atlas/coarse.sh BINARY RUNS_DIR [H ...]     e.g. build/app/suffosion /work/atlas_runs
# With heights, only those maps: two processes may share the store on different heights, never on one.
set -euo pipefail
bin=${1:?the suffosion binary}
runs=${2:?the folder of the atlas runs and its store}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
scene="$here/../scenes/paper_dropout.toml"
# Screening resolution (docs/validation.md: 7 nodes is the coarsest rung that gives the paper's dropout),
# three DEM substeps for its larger fluid step, the lattice speed raised where the pressure needs it, no
# VTK frames (an atlas reads the series, the profiles and the final state), pictures every 0.25 s.
common=(--set lattice.nodes_per_diameter=7 --set dem.substeps=3 --set lattice.raise_speed=true
        --set lattice.smagorinsky=0.2 --set output.vtk=false --set output.interval=0.25
        --set run.duration=1.0 --seeds 2 --store "$runs/atlas.sqlite")
heights=("${@:3}")
[ ${#heights[@]} -gt 0 ] || heights=(0.135 0.085 0.185)
for height in "${heights[@]}"; do
  "$bin" map "$scene" --vary sample.cohesion_number=10,30,95 --vary fluid.inlet_pressure=250,1000,4000 \
    --set sample.height=$height "${common[@]}" --out "$runs/coarse_H$height"
done
