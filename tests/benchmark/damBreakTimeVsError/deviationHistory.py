"""When the dam break's deviation from the converged reference arises.

    deviationHistory.py REF.csv LABEL=RUN.csv [LABEL=RUN.csv ...] [--tmax 3]

REF.csv: a damBreakGauges output (the cached interFoam 240 x 240 run,
results/reference_interFoam_240/damBreak.csv); each RUN.csv another (a
sphFoam or interFoam run's postProcessing/damBreak/0/damBreak.csv). Prints,
per run, the RMS, mean bias and fluctuating part of Z/a and H/(2a) against
the reference over T <= tmax (sphfoam.convergence.deviation_split, as the
benchmark's table), then the deviation run - reference at T = 0.25, 0.5, 1,
1.5, 2, 2.5 and 3: an early offset that does not shrink with resolution is a
lag of the start (compressibility: the release wave takes H/c0 to reach the
top), a late one the wall's friction (doc/benchmark.md, "What the deviation
is made of")."""

import argparse

from sphfoam.convergence import deviation_split
from sphfoam.csvio import read_columns
from sphfoam.series import interp

TIMES = (0.25, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0)


def history(run, ref, key):
    """run - ref of column key at TIMES (None where either lacks it)"""
    out = []
    for T in TIMES:
        a = interp(T, run["T"], run[key])
        b = interp(T, ref["T"], ref[key])
        out.append(None if a is None or b is None else a - b)
    return out


def fmt(values, digits):
    return " ".join(
        "%+.*f" % (digits, v) if v is not None else "-" for v in values)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("reference")
    ap.add_argument("runs", nargs="+", help="LABEL=damBreak.csv")
    ap.add_argument("--tmax", type=float, default=3.0)
    args = ap.parse_args()
    ref = read_columns(args.reference)
    print("T at which the deviation is read:", " ".join(str(T) for T in TIMES))
    for spec in args.runs:
        label, path = spec.split("=", 1)
        run = read_columns(path)
        zs = deviation_split(run["T"], run["Z_a"], ref["T"], ref["Z_a"],
                             args.tmax)
        hs = deviation_split(run["T"], run["H_2a"], ref["T"], ref["H_2a"],
                             args.tmax)
        print("%s: Z/a RMS %.4f bias %+.4f fluct %.4f | H/(2a) RMS %.4f "
              "bias %+.4f fluct %.4f" % ((label,) + tuple(zs) + tuple(hs)))
        print("    dZ/a   ", fmt(history(run, ref, "Z_a"), 3))
        print("    dH/(2a)", fmt(history(run, ref, "H_2a"), 4))


if __name__ == "__main__":
    main()
