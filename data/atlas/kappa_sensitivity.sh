#!/usr/bin/env bash
# The Chécy assessment on the atlas exported with the kappa of each traction run given (the store's runs),
# so that its dependence on kappa shows: Pi_c = kappa C / (d gamma' H) moves every run's similarity groups
# by the same factor. The paper's P H grouping has no kappa in its runs' groups, but a site's bond strength
# is c d / kappa, so its P H / C and Coh move with kappa too.
#   data/atlas/kappa_sensitivity.sh BINARY STORE RUN...      e.g. build/app/suffosion /work/atlas_runs/atlas.sqlite 1 141
set -euo pipefail
bin=$(realpath "${1:?the suffosion binary}")
store=${2:?the atlas store}
shift 2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for run in "$@"; do
  "$bin" export --store "$store" --kappa-run "$run" --out "$tmp/atlas_$run.csv" 2> /dev/null
  # The site file with the atlas of this kappa, its relative paths made absolute.
  sed "s|^\[assessment\]|[assessment]\natlas = \"$tmp/atlas_$run.csv\"|; s|\"\.\./|\"$here/../|" \
    "$here/../sites/checy_2016.toml" > "$tmp/site_$run.toml"
  "$bin" assess "$tmp/site_$run.toml" --out "$tmp/out_$run" --store "$tmp/store_$run.sqlite" > /dev/null
  kappa=$(sed -n 's/.*kappa = \([0-9.e+-]*\).*/\1/p' "$tmp/out_$run/risk.md" | head -n 1)
  echo "kappa run $run (kappa = ${kappa:-?}), June 2016 flood: route, P(stable), P(dropout), P(subsidence), P(collapse), Monte Carlo error"
  grep -E "^\| June 2016 flood \| (similarity groups|paper's P H grouping) \|" "$tmp/out_$run/risk.md" | head -n 2
done
