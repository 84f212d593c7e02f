"""The main job: runs the papers' scenarios through fmpy and writes out/report.html.

    python examples/report.py --out out
"""
from __future__ import annotations

import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

import breakaway_table3  # noqa: E402
import tensegrity_ascent  # noqa: E402
import tensegrity_mission  # noqa: E402
from aerostat_report import write_html  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out"))
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    sections = [breakaway_table3.run(args.out), tensegrity_ascent.run(args.out), tensegrity_mission.run(args.out)]
    report = args.out / "report.html"
    write_html(report, "aerostat-fmu: the papers' scenarios through fmpy", sections)
    print(f"wrote {report}")


if __name__ == "__main__":
    main()
