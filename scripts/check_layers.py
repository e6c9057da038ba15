#!/usr/bin/python3
"""Checks the layering of docs/contributing.md#the-layers: every `#include "garst/<layer>/..."` in
include/garst/<L>/ and src/<L>/ names L itself or a layer above L in the docs' table. The order is
read from the table, so the docs and the code cannot drift apart. Exit 1 with one line per
violation; 0 when clean.

usage: check_layers.py [SOURCE_DIR]
"""
import os
import re
import sys


def layer_order(source):
    text = open(os.path.join(source, "docs", "contributing.md"), encoding="utf-8").read()
    section = text.split("## The layers", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"^\| `([a-z]+)/` \|", section, re.M)


def main():
    source = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    order = layer_order(source)
    if not order:
        print("check_layers: no layer table in docs/contributing.md", file=sys.stderr)
        return 1
    rank = {name: k for k, name in enumerate(order)}
    problems = []
    for top in ("include/garst", "src"):
        for layer in os.listdir(os.path.join(source, top)):
            folder = os.path.join(source, top, layer)
            if not os.path.isdir(folder) or layer == "cli":  # the command line may use every layer
                continue
            if layer not in rank:
                problems.append(f"{top}/{layer}/ is not in the layer table of docs/contributing.md")
                continue
            for root, _, files in os.walk(folder):
                for name in sorted(files):
                    path = os.path.join(root, name)
                    for n, line in enumerate(open(path, encoding="utf-8"), 1):
                        m = re.match(r'\s*#include "garst/([a-z]+)/', line)
                        if m and rank.get(m.group(1), len(order)) > rank[layer]:
                            rel = os.path.relpath(path, source)
                            problems.append(f"{rel}:{n}: layer {layer}/ includes {m.group(1)}/, "
                                            "a layer below it in docs/contributing.md")
    for p in problems:
        print(p, file=sys.stderr)
    if not problems:
        print(f"check_layers: {len(order)} layers, every include goes up the table")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
