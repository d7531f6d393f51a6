#!/usr/bin/env python3
"""Writes a HouseExpo plan turned by an angle, to see how a run depends on the plan's rotation
against the grid (scanned maps are rarely drawn in the grid's axes).

    tools/turn_houseexpo.py IN.json DEGREES OUT.json

The free-space polygon is turned about the origin and shifted so that its bounding box starts at
(0.1, 0.1) again; `bbox` follows, and `room_category` (boxes in the old axes) is dropped.
"""
import json
import math
import os
import sys


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__.strip())
    src, deg, dst = sys.argv[1], sys.argv[2], sys.argv[3]
    try:
        a = math.radians(float(deg))
    except ValueError:
        sys.exit(f"turn_houseexpo.py: DEGREES must be a number, got {deg!r}")
    try:
        with open(src) as f:
            plan = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"turn_houseexpo.py: {src}: {e}")
    if not isinstance(plan.get("verts"), list) or len(plan["verts"]) < 3:
        sys.exit(f"turn_houseexpo.py: {src}: field 'verts' must be a list of at least 3 [x, y] points")
    c, s = math.cos(a), math.sin(a)
    turned = [[x * c - y * s, x * s + y * c] for x, y in plan["verts"]]
    dx = min(p[0] for p in turned) - 0.1
    dy = min(p[1] for p in turned) - 0.1
    plan["verts"] = [[x - dx, y - dy] for x, y in turned]
    plan["bbox"] = {"min": [0.1, 0.1],
                    "max": [max(p[0] for p in plan["verts"]), max(p[1] for p in plan["verts"])]}
    plan["room_category"] = {}
    tmp = dst + ".tmp"
    with open(tmp, "w") as f:
        json.dump(plan, f)
    os.replace(tmp, dst)


if __name__ == "__main__":
    main()
