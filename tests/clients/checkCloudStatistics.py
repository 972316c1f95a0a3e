#!/usr/bin/python3
"""Check a cloudStatistics CSV (postProcessing/<name>/<t0>/cloudStatistics.csv)
against the limits of a run that stayed physical; print the extremes.

    checkCloudStatistics.py FILE [--maxDensity 0.03] [--massTol 1e-12]
                            [--maxOverLimit N]

Fails (exit 1) on any non-finite particle, any fluid particle outside the
mesh, a relative mass change above massTol (masses are constant and no
particle is removed, so only round-off of the sum remains), or a density
deviation |rho/rho0 - 1| above maxDensity at any step, or (with
--maxOverLimit) more than N fluid particles over cloudStatistics'
densityLimit at any step: a few particles at an impact, not the bulk.
"""
import argparse
import sys

from sphfoam.csvio import read_dicts

ap = argparse.ArgumentParser()
ap.add_argument("file")
ap.add_argument("--maxDensity", type=float, default=0.03)
ap.add_argument("--massTol", type=float, default=1e-12)
ap.add_argument("--maxOverLimit", type=float, default=None)
args = ap.parse_args()

rows = [{k: float(v) for k, v in r.items()} for r in read_dicts(args.file)]
if not rows:
    sys.exit(f"{args.file}: no rows")

ext = {
    "tEnd": rows[-1]["t"],
    "nFluid": (min(r["nFluid"] for r in rows), max(r["nFluid"] for r in rows)),
    "maxMassError": max(abs(r["massError"]) for r in rows),
    "maxDensity": max(r["maxDensity"] for r in rows),
    "maxOverLimit": max(r["nOverLimit"] for r in rows),
    "maxSpeed": max(r["maxSpeed"] for r in rows),
    "nNonFinite": max(r["nNonFinite"] for r in rows),
    "nOutside": max(r["nOutside"] for r in rows),
}
print(" ".join(f"{k} {v}" for k, v in ext.items()))

bad = []
if ext["nFluid"][0] != ext["nFluid"][1]:
    bad.append("fluid particle count changed")
if ext["nNonFinite"] > 0:
    bad.append("non-finite particles")
if ext["nOutside"] > 0:
    bad.append("fluid particles outside the mesh")
if ext["maxMassError"] > args.massTol:
    bad.append(f"mass error above {args.massTol}")
if ext["maxDensity"] > args.maxDensity:
    bad.append(f"max |rho/rho0-1| above {args.maxDensity}")
if args.maxOverLimit is not None and ext["maxOverLimit"] > args.maxOverLimit:
    bad.append(f"more than {args.maxOverLimit:g} particles over the density limit")
if bad:
    sys.exit("FAIL: " + "; ".join(bad))
print("OK")
