"""Options of ``hzd prepare-data``, apart from its computation: the command line declares them (and
``--help``) without importing the stage (docs/performance.md, start-up)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hzd_cli.io.config import setting
from hzd_cli.io.lab.marker_map_file import preset_names


@dataclass
class PrepareDataConfig:
    """Options of ``hzd prepare-data``."""

    raw: list[Path] = setting(help="Trials of ONE subject: marker trials (Fukuchi .txt, .trc, .c3d) or, with "
                                   "--angles, OpenSim IK .mot/.sto files; several are pooled (all their steps "
                                   "averaged).", positional=True, metavar="RAW...")
    output: Path = setting(help="Subject file to write, e.g. data/subject1.csv.", short="-o", metavar="CSV")
    forces: list[Path] = setting((), help="Force files (Fukuchi *grf.txt, BMClab .forces, OpenSim GRF .mot/.sto, "
                                          ".c3d), repeat for several; each pairs with the trial of the same name "
                                          "(WBDS01walkO01Cgrf.txt with WBDS01walkO01Cmkr.txt, walk1.forces "
                                          "with walk1.trc, subject01_walk1_grf.mot with subject01_walk1.trc or "
                                          "subject01_walk1_ik.mot). A C3D trial's own plates are used without "
                                          "it. With plates, the report compares marker and plate heel strikes.",
                                 metavar="FILE")
    markers: str = setting("fukuchi", help="Marker map: a preset (" + ", ".join(preset_names()) + ") or a YAML "
                                           "file naming the lab's markers (docs/formats.md).", metavar="MAP")
    static: Path | None = setting(None, help="Standing trial (any marker format) with the joint markers: the "
                                             "map's thigh and shank clusters carry the joint centres into the "
                                             "walking trials (least-squares rigid fits); with --angles, the "
                                             "segment lengths.", metavar="TRIAL")
    max_gap: float = setting(0.1, help="Longest marker gap filled by interpolation; longer gaps are errors [s].",
                             metavar="S")
    vertical_axis: str | None = setting(None, help="Vertical axis of the marker files (X, Y, Z, -X, -Y, -Z) "
                                                   "[default: Y for text files, POINT:Y_SCREEN for C3D].",
                                        metavar="AXIS")
    angles: str | None = setting(None, help="The trials are joint angles: 'opensim' reads OpenSim "
                                            "inverse-kinematics coordinates (pelvis_tilt, hip_flexion_r/l, "
                                            "knee_angle_r/l, ankle_angle_r/l); needs the segment lengths.",
                                 choices=("opensim",))
    thigh_length: float | None = setting(None, help="Thigh length L_t of --angles trials [m].", metavar="M")
    calf_length: float | None = setting(None, help="Calf length L_c of --angles trials [m].", metavar="M")
    heel_strike: str = setting("markers", help="Where heel strikes come from: 'markers' (Zeni maxima refined "
                                               "to the heel's acceleration peak) or 'forces' (plate onsets; "
                                               "every trial needs --forces or C3D plates).",
                               choices=("markers", "forces"))
    subject_name: str | None = setting(None, help="Name in the subject file [default: the output file "
                                                  "name without extension].", metavar="NAME")
    mass: float | None = setting(None, help="Measured body mass [kg]; without it a nominal 70 kg is "
                                            "declared (mass_source: nominal).", metavar="KG")
    height: float | None = setting(None, help="Measured body height [m]; without it the height is estimated "
                                              "from L_t and L_c by Winter's proportions.", metavar="M")
    source: str | None = setting(None, help="Citation of the data [default: recognised for Fukuchi WBDS "
                                            "files, otherwise 'unknown'].", metavar="TEXT")
    licence: str | None = setting(None, help="Licence of the data, e.g. 'CC BY 4.0' [default: recognised "
                                             "for Fukuchi WBDS files, otherwise 'unknown'].", metavar="TEXT")
    artifact: Path | None = setting(None, help="HDF5 artifact to write [default: beside the output, "
                                               "<output stem>.prepare-data.h5].", metavar="FILE")
    cutoff_hz: float = setting(6.0, help="Cut-off (-3 dB) of the zero-phase Butterworth low-pass applied to "
                                         "the markers [Hz].", metavar="HZ")
    samples: int = setting(101, help="Samples K of the averaged step, from heel strike to the next heel "
                                     "strike.", metavar="K")
    force_threshold: float = setting(20.0, help="Vertical plate force that marks foot contact [N].",
                                     metavar="N")
    toe_clearance: float = setting(0.015, help="Rise of the toe point (MT1/MT5 midpoint) above its ground "
                                               "level that marks toe-off [m].", metavar="M")
    foot_rate_threshold: float = setting(0.5, help="Foot pitch rate below which the foot counts as rotating "
                                                   "(ends at foot flat, starts again at heel lift) [rad/s].",
                                         metavar="RAD_S")
