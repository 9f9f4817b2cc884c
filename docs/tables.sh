#!/usr/bin/env bash
# Writes the program's tables into docs/: each block of a page between a line
#   <!-- table: suffosion ARGS -->
# and the next line <!-- end table --> is replaced by what `BINARY ARGS` prints, run from the project's
# folder (the tables of docs/validation.md are `verify … --markdown`). Only the blocks whose ARGS contain
# every FILTER word run (the long forms take hours):
#   docs/tables.sh build/app/suffosion docs/validation.md [FILTER ...]
#   docs/tables.sh build/app/suffosion docs/validation.md verify lbm      # the fluid's tables only
set -euo pipefail
bin=$(realpath "${1:?the suffosion binary}")
page=${2:?the page whose tables to write}
shift 2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
python3 - "$bin" "$page" "$here" "$@" <<'PY'
import re, subprocess, sys
binary, page, root, filters = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
lines = open(page, encoding="utf-8").read().split("\n")
out, k, written = [], 0, 0
while k < len(lines):
    m = re.fullmatch(r"<!-- table: suffosion (.*) -->", lines[k])
    out.append(lines[k])
    k += 1
    if not m:
        continue
    end = k
    while end < len(lines) and lines[end] != "<!-- end table -->":
        end += 1
    if end == len(lines):
        sys.exit(f"{page}: the table '{m.group(1)}' has no <!-- end table --> line")
    args = m.group(1).split()
    if all(f in args for f in filters):
        print(f"running suffosion {m.group(1)}", file=sys.stderr, flush=True)
        run = subprocess.run([binary] + args, cwd=root, capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"suffosion {m.group(1)} exited {run.returncode}:\n{run.stdout}{run.stderr}")
        out.extend(run.stdout.rstrip("\n").split("\n"))
        written += 1
    else:
        out.extend(lines[k:end])
    k = end
open(page, "w", encoding="utf-8").write("\n".join(out))
print(f"{page}: {written} tables written", file=sys.stderr)
PY
