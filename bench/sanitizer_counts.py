#!/usr/bin/env python3
"""Per sanitizer operation: how many shaders of glint batch outputs (or check
--json files) it flags on some case, and how many have decided pixels on some
case. Usage: sanitizer_counts.py DIR_OR_JSON... (directories are searched for
*.json holding "cases"). Prints a Markdown table; --shaders lists them."""
import collections
import json
import pathlib
import sys


def reports(paths):
    for p in map(pathlib.Path, paths):
        for f in sorted(p.rglob("*.json")) if p.is_dir() else [p]:
            try:
                d = json.loads(f.read_text())
            except (ValueError, OSError):
                continue
            if isinstance(d, dict) and isinstance(d.get("cases"), list):
                yield f, d


def main(argv):
    show = "--shaders" in argv
    argv = [a for a in argv if a != "--shaders"]
    flagged, decided = collections.defaultdict(set), collections.defaultdict(set)
    shaders = set()
    for f, d in reports(argv):
        name = str(f)
        shaders.add(name)
        for c in d["cases"]:
            for s in c.get("sanitizer", []):
                flagged[s["operation"]].add(name)
                if s.get("decided_pixels", 0) > 0:
                    decided[s["operation"]].add(name)
    print(f"{len(shaders)} shader reports")
    def valid(names):
        return sum("/valid/" in n for n in names)
    print("| operation | shaders flagged | with decided pixels | valid/ shaders flagged | valid/ with decided pixels |")
    print("| --- | --- | --- | --- | --- |")
    for op in ["pow", "normalize", "inversesqrt", "sqrt", "log", "division", "nan-or-inf-output"]:
        print(f"| {op} | {len(flagged[op])} | {len(decided[op])} | {valid(flagged[op])} | {valid(decided[op])} |")
    if show:
        for op in sorted(flagged):
            for n in sorted(flagged[op]):
                print(op, "decided" if n in decided[op] else "flagged", n)


if __name__ == "__main__":
    main(sys.argv[1:])
