"""Animations as files: GIF (Pillow, which matplotlib brings) or MP4 (H.264 through ffmpeg).

ffmpeg is taken from the PATH or from the ``imageio-ffmpeg`` wheel (``pip install
'hzd[video]'``); without either an MP4 is refused with one error that says what to
install, before anything is computed. Files are written atomically.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np

from hzd_cli.errors import ConfigError

VIDEO_SUFFIXES = (".gif", ".mp4")


def check_video_target(path: Path) -> None:
    """Raise :class:`ConfigError` if ``path`` cannot be written as a video on this machine."""
    if path.suffix.lower() not in VIDEO_SUFFIXES:
        raise ConfigError(f"'{path}' is neither a .gif nor a .mp4 file", key="video")
    if path.suffix.lower() == ".mp4":
        ffmpeg_executable()


def ffmpeg_executable() -> str:
    """ffmpeg from the PATH or the imageio-ffmpeg wheel."""
    found = shutil.which("ffmpeg")
    if found:
        return found
    try:
        import imageio_ffmpeg
    except ImportError:
        raise ConfigError("an .mp4 needs ffmpeg, which is neither on the PATH nor installed as imageio-ffmpeg",
                          key="video", hint="pip install 'hzd[video]' (or imageio-ffmpeg), install ffmpeg, or "
                                            "write a .gif") from None
    return imageio_ffmpeg.get_ffmpeg_exe()


def write_video(path: Path, frames: list[np.ndarray], fps: float) -> None:
    """Write frames (H, W, 3) uint8 at ``fps`` [1/s] as a GIF or an MP4, by the suffix of ``path``."""
    check_video_target(path)
    if not frames:
        raise ConfigError("nothing to animate: the walk has no frame", key="video")
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.{os.getpid()}.tmp{path.suffix}")
    try:
        if path.suffix.lower() == ".gif":
            _write_gif(tmp, frames, fps)
        else:
            _write_mp4(tmp, frames, fps)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def _write_gif(path: Path, frames: list[np.ndarray], fps: float) -> None:
    from PIL import Image

    images = [Image.fromarray(frame) for frame in frames]
    images[0].save(path, save_all=True, append_images=images[1:], duration=int(round(1000.0 / fps)), loop=0)


def _write_mp4(path: Path, frames: list[np.ndarray], fps: float) -> None:
    height, width = frames[0].shape[:2]
    command = [ffmpeg_executable(), "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
               "-s", f"{width}x{height}", "-r", f"{fps:g}", "-i", "-", "-c:v", "libx264", "-pix_fmt", "yuv420p",
               "-f", "mp4", str(path)]
    result = subprocess.run(command, input=b"".join(np.ascontiguousarray(f).tobytes() for f in frames),
                            capture_output=True, check=False)
    if result.returncode != 0:
        raise ConfigError(f"ffmpeg could not write '{path.name}' ({result.stderr.decode(errors='replace').strip()})",
                          key="video")
