"""Write the C3D sample of data/raw/c3d/ from the shipped Fukuchi trial WBDS01 (CC BY 4.0).

The markers of WBDS01walkO01Cmkr.txt are renamed to Plug-in Gait style labels (MARKER_NAMES)
and stored Z up in mm as float32 (ezc3d's default); the five plates of WBDS01walkO01Cgrf.txt
(300 Hz, Fx Fy Fz and COP per plate) become type-2 analog plates whose axes are the lab's,
with corners of a 0.5 m x 0.6 m plate centred on each plate's mean centre of pressure
(the dataset does not give them). Run from the repository root:

    .venv/bin/python data/scripts/write_c3d_samples.py
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from hzd_cli.io.lab.c3d_file import write_c3d
from hzd_cli.io.lab.marker_files import read_marker_trial
from hzd_cli.io.lab.text_table import parse_rows, read_lines, split_fields

ROOT = Path(__file__).resolve().parents[2]
RAW = ROOT / "data" / "raw"
#: Fukuchi name -> label in the C3D (Plug-in Gait where it has one; GTR, HF, TT, MT1, MT5
#: and the iliac crests have no Plug-in Gait counterpart and keep a short label).
MARKER_NAMES = {"ASIS": "ASI", "PSIS": "PSI", "Iliac.Crest": "ILC", "GTR": "GTR", "Knee": "KNE", "HF": "HF",
                "TT": "TT", "Ankle": "ANK", "Heel": "HEE", "MT1": "MT1", "MT5": "MT5"}
PLATE_SIZE_M = (0.5, 0.6)


def c3d_label(name: str) -> str:
    """``R.Knee`` -> ``RKNE``."""
    side, _, rest = name.partition(".")
    return side + MARKER_NAMES[rest]


def plates_of(grf: Path) -> tuple[list[dict[str, np.ndarray]], float]:
    """Force, COP and corners of each plate of a Fukuchi grf file, lab frame Y up, [N] and [m]."""
    lines = read_lines(grf)
    names = split_fields(lines[0])
    values, _ = parse_rows(grf, lines[1:], 2, names)
    plates = []
    for k in sorted({int(m.group(1)) for n in names if (m := re.fullmatch(r"Fx(\d+)", n))}):
        col = {q: values[:, names.index(f"{q}{k}")] for q in ("Fx", "Fy", "Fz", "COPx", "COPy", "COPz")}
        force = np.column_stack([col["Fx"], col["Fy"], col["Fz"]])
        cop = 1e-3 * np.column_stack([col["COPx"], col["COPy"], col["COPz"]])
        centre = cop[np.abs(force[:, 1]) > 20].mean(axis=0) if (np.abs(force[:, 1]) > 20).any() else cop[0]
        half_x, half_z = PLATE_SIZE_M[0] / 2, PLATE_SIZE_M[1] / 2
        corners = centre + np.array([[half_x, 0, half_z], [-half_x, 0, half_z], [-half_x, 0, -half_z],
                                     [half_x, 0, -half_z]])
        plates.append({"force": force, "cop": cop, "corners": corners})
    return plates, len(values)


def main() -> None:
    trial = read_marker_trial(RAW / "fukuchi2018" / "WBDS01walkO01Cmkr.txt")
    plates, samples = plates_of(RAW / "fukuchi2018" / "WBDS01walkO01Cgrf.txt")
    markers = {c3d_label(n): xyz for n, xyz in trial.markers.items()}
    out = RAW / "c3d" / "WBDS01walkO01C.c3d"
    write_c3d(out, trial.rate, markers, plates, analog_rate=trial.rate * samples / trial.frames)
    print(f"wrote {out.relative_to(ROOT)}: {len(markers)} markers, {trial.frames} frames, {len(plates)} plates")


if __name__ == "__main__":
    main()
