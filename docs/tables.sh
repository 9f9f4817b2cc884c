#!/usr/bin/env bash
# Writes the program's tables into docs/: each block of a page between a line
#   <!-- table: suffosion ARGS -->
# and the next line <!-- end table --> is replaced by what `BINARY ARGS` prints, run from the project's
# folder (the tables of docs/validation.md are `verify … --markdown`); a block opened by
#   <!-- table: bench NAME ARGS -->
# runs the bench NAME beside the binary (BINARY/../../bench/NAME ARGS --json FILE) and pastes its JSON as
# Markdown (bench/json_to_markdown.py: docs/performance.md); a block opened by
#   <!-- table: script PATH ARGS -->
# runs the project's script PATH ARGS --json FILE (bench/headline.sh) and pastes its JSON the same way.
# Only the blocks whose ARGS contain every
# FILTER word run (the long forms take hours):
#   docs/tables.sh build/app/suffosion docs/validation.md [FILTER ...]
#   docs/tables.sh build/app/suffosion docs/validation.md verify lbm      # the fluid's tables only
set -euo pipefail
bin=$(realpath "${1:?the suffosion binary}")
page=${2:?the page whose tables to write}
shift 2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
python3 - "$bin" "$page" "$here" "$@" <<'PY'
import os, re, subprocess, sys, tempfile
binary, page, root, filters = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
lines = open(page, encoding="utf-8").read().split("\n")
out, k, written = [], 0, 0
while k < len(lines):
    m = re.fullmatch(r"<!-- table: (suffosion|bench|script) (.*) -->", lines[k])
    out.append(lines[k])
    k += 1
    if not m:
        continue
    end = k
    while end < len(lines) and lines[end] != "<!-- end table -->":
        end += 1
    if end == len(lines):
        sys.exit(f"{page}: the table '{m.group(2)}' has no <!-- end table --> line")
    kind, args = m.group(1), m.group(2).split()
    if all(f in args for f in filters):
        print(f"running {kind} {m.group(2)}", file=sys.stderr, flush=True)
        if kind == "suffosion":
            command = [binary] + args
        else:
            json_file = os.path.join(tempfile.mkdtemp(), os.path.basename(args[0]) + ".json")
            program = (os.path.join(root, args[0]) if kind == "script"
                       else os.path.join(os.path.dirname(binary), "..", "bench", args[0]))
            command = [program] + args[1:] + ["--json", json_file]
        run = subprocess.run(command, cwd=root, capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"{kind} {m.group(2)} exited {run.returncode}:\n{run.stdout}{run.stderr}")
        text = run.stdout
        if kind != "suffosion":
            text = subprocess.run([sys.executable, os.path.join(root, "bench", "json_to_markdown.py"), json_file],
                                  capture_output=True, text=True, check=True).stdout
        out.extend(text.rstrip("\n").split("\n"))
        written += 1
    else:
        out.extend(lines[k:end])
    k = end
open(page, "w", encoding="utf-8").write("\n".join(out))
print(f"{page}: {written} tables written", file=sys.stderr)
PY
