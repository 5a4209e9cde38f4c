"""What the examples share: matplotlib's Agg backend (no display) and the --out folder."""
import argparse
import os

import matplotlib

matplotlib.use("Agg")


def parse_args(doc, *extra):
    """The example's options: --out (created) and `extra`, (flag, default, help) triples."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("--out", default="out/python", help="output folder (default out/python)")
    for flag, default, text in extra:
        ap.add_argument(flag, default=default, help=text)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    return args
