#!/usr/bin/env python3
"""A bench's JSON as Markdown, for docs/performance.md (docs/tables.sh pastes it there): the run's scalars
(the machine's bandwidth and latency measured in the same run among them) as one line, then each list of
records as a table, every key a column, numbers to 4 significant digits.
   bench/json_to_markdown.py build/bench/bench_lbm.json"""
import json
import sys


def number(x):
    if x is None:  # a figure the case has not (a run without a collapse has no collapse rate)
        return "-"
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        return f"{x:.4g}"
    return str(x)


def markdown(name, data):
    lines = [f"`{name}`:"]
    scalars = [f"{k} {number(v)}" for k, v in data.items() if not isinstance(v, (list, dict))]
    lists = {k: v for k, v in data.items() if isinstance(v, list)}
    for k, v in lists.items():  # a short list of numbers (the domain's size) reads as a scalar
        if v and not isinstance(v[0], dict):
            scalars.append(f"{k} {' x '.join(number(x) for x in v)}")
    if scalars:
        lines[0] += " " + ", ".join(scalars) + "."
    for k, rows in lists.items():
        if not rows or not isinstance(rows[0], dict):
            continue
        columns = list(dict.fromkeys(c for r in rows for c in r))  # every key of any record, in first order
        lines += ["", f"{k}:", "", "| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
        lines += ["| " + " | ".join(number(r.get(c, "")) for c in columns) + " |" for r in rows]
    return "\n".join(lines)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: json_to_markdown.py BENCH.json ...")
    out = []
    for path in sys.argv[1:]:
        try:
            with open(path, encoding="utf-8") as f:
                out.append(markdown(path.rsplit("/", 1)[-1], json.load(f)))
        except (OSError, json.JSONDecodeError) as e:
            sys.exit(f"{path}: not a bench's JSON ({e}): run the bench again")
    print("\n\n".join(out))
