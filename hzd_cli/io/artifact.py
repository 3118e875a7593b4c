"""HDF5 artifacts: one self-describing file per stage run (schema in docs/artifacts.md).

Every artifact carries, as root attributes:

==================  ==========================================================
``hzd_kind``        stage that wrote it (``fit``, ``optimize``, ...)
``schema_version``  integer version of that kind's layout
``package_version`` version of hzd that wrote it
``command_line``    the full command line
``config_yaml``     the resolved configuration as YAML text
``inputs_json``     JSON object: input file path -> sha256 hex digest
``created``         ISO 8601 creation time (UTC)
``hzd_checksums``   JSON object: dataset or attribute -> sha256 (:mod:`~hzd_cli.io.checksums`),
                    verified by :func:`read_artifact`: a damaged file is refused naming the item
==================  ==========================================================

Files are written atomically: into a temporary file beside the target, renamed over
the target only when the writer finished without an exception.
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import hashlib
import json
import os
import sys
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import yaml

from hzd_cli import __version__
from hzd_cli.errors import ArtifactError
from hzd_cli.io.checksums import stamp, verify

#: Schema version of each artifact kind; bump when a kind's layout changes.
SCHEMA_VERSIONS: dict[str, int] = {
    "prepare-data": 1,
    "fit": 1,
    "robot": 1,
    "optimize": 1,
    "simulate": 1,
    "stability": 1,
    "trajectory": 1,
    "library": 1,
    "slip": 1,
    "validation": 1,
}


def write_text_atomic(path: Path | str, text: str) -> None:
    """Write a text file through a temporary file beside it and a rename (never half-written)."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = target.with_name(f".{target.name}.{os.getpid()}.tmp")
    try:
        tmp.write_text(text)
        os.replace(tmp, target)
    finally:
        if tmp.exists():
            tmp.unlink()


def utc_timestamp() -> str:
    """The time now in ISO 8601, UTC, to the second (the artifacts' and libraries' time stamps)."""
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def sha256_of(path: Path | str) -> str:
    """Return the sha256 hex digest of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for chunk in iter(lambda: handle.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


@contextlib.contextmanager
def write_artifact(path: Path | str, kind: str, *, config: Mapping[str, Any],
                   inputs: Mapping[str, Path | str] | None = None,
                   command_line: str | None = None) -> Iterator[h5py.File]:
    """Open a new artifact for writing; it appears at ``path`` only on success.

    Args:
        path: Target file.
        kind: Artifact kind, a key of :data:`SCHEMA_VERSIONS`.
        config: Resolved configuration of the run (stored as YAML text).
        inputs: Role -> input file; each file's sha256 is recorded.
        command_line: Defaults to ``sys.argv`` joined by spaces.

    Yields:
        The open h5py file (root group) to fill.
    """
    if kind not in SCHEMA_VERSIONS:
        raise ValueError(f"unknown artifact kind {kind!r}")
    target = Path(path)
    for role, p in (inputs or {}).items():
        if target.resolve() == Path(p).resolve():
            raise ArtifactError(f"is also the input '{role}'; hzd never writes over its input", file=target)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = target.with_name(f".{target.name}.{os.getpid()}.tmp.h5")
    hashes = {role: {"path": str(p), "sha256": sha256_of(p)} for role, p in (inputs or {}).items()}
    try:
        with h5py.File(tmp, "w") as h5:
            h5.attrs["hzd_kind"] = kind
            h5.attrs["schema_version"] = SCHEMA_VERSIONS[kind]
            h5.attrs["package_version"] = __version__
            h5.attrs["command_line"] = command_line if command_line is not None else " ".join(sys.argv)
            h5.attrs["config_yaml"] = yaml.safe_dump(_plain(dict(config)), sort_keys=False)
            h5.attrs["inputs_json"] = json.dumps(hashes, sort_keys=True)
            h5.attrs["created"] = utc_timestamp()
            yield h5
            stamp(h5)
        os.replace(tmp, target)
    finally:
        if tmp.exists():
            tmp.unlink()


@contextlib.contextmanager
def read_artifact(path: Path | str, kind: str | tuple[str, ...] | None = None) -> Iterator[h5py.File]:
    """Open an artifact for reading after checking its kind and schema version.

    Raises:
        ArtifactError: not an HDF5 file, not an hzd artifact, of another kind, of a
            schema version this hzd cannot read, or damaged (a dataset or attribute that
            does not match its checksum, :func:`~hzd_cli.io.checksums.verify`).
    """
    p = Path(path)
    if not p.is_file():
        raise ArtifactError("no such file", file=p)
    try:
        h5 = h5py.File(p, "r")
    except OSError as error:
        raise ArtifactError("not an HDF5 file (or damaged)", file=p,
                            hint="pass an artifact written by an hzd command") from error
    with h5:
        try:
            found = h5.attrs.get("hzd_kind")
        except (OSError, KeyError, ValueError, RuntimeError) as error:
            raise ArtifactError(f"is damaged: its root attributes cannot be read ({error})", file=p) from None
        if found is None:
            raise ArtifactError("HDF5 file without the 'hzd_kind' attribute: not an hzd artifact", file=p)
        found = str(found)
        wanted = (kind,) if isinstance(kind, str) else kind
        if wanted is not None and found not in wanted:
            raise ArtifactError(f"is a '{found}' artifact, expected {' or '.join(repr(w) for w in wanted)}",
                                file=p, hint="check the order of the pipeline's stages")
        version = int(h5.attrs.get("schema_version", -1))
        expected = SCHEMA_VERSIONS.get(found)
        if expected is None:
            raise ArtifactError(f"is a '{found}' artifact, a kind this hzd ({__version__}) does not know", file=p,
                                hint="pass an artifact written by an hzd command")
        if expected is None or version != expected:
            raise ArtifactError(f"'{found}' artifact of schema version {version}; this hzd "
                                f"({__version__}) reads version {expected}", file=p,
                                hint="re-run the stage that wrote it with this version of hzd")
        verify(h5, p)
        yield h5


def artifact_kind(path: Path | str) -> str:
    """Kind of the artifact at ``path`` (checked as :func:`read_artifact` does)."""
    with read_artifact(path) as h5:
        return str(h5.attrs["hzd_kind"])


def artifact_config(h5: h5py.File) -> dict[str, Any]:
    """The resolved configuration stored in an open artifact."""
    return yaml.safe_load(str(h5.attrs["config_yaml"])) or {}


def artifact_inputs(h5: h5py.File) -> dict[str, dict[str, str]]:
    """Role -> {path, sha256} of the inputs recorded in an open artifact."""
    return json.loads(str(h5.attrs["inputs_json"]))


def write_table(group: h5py.Group, name: str, columns: Mapping[str, Any]) -> h5py.Group:
    """Write named equal-length columns (numbers or strings) as datasets of a subgroup."""
    sub = group.create_group(name)
    for key, values in columns.items():
        arr = np.asarray(values)
        if arr.dtype.kind in "US":
            sub.create_dataset(key, data=arr.astype(object), dtype=h5py.string_dtype())
        else:
            sub.create_dataset(key, data=arr)
    return sub


def read_strings(dataset: h5py.Dataset) -> list[str]:
    """A dataset of strings as a list of Python str."""
    return [s.decode() if isinstance(s, bytes) else str(s) for s in dataset[()]]


def _plain(value: Any) -> Any:
    """Convert paths, numpy scalars and tuples to YAML-safe builtins."""
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, Path):
        return str(value)
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    return value
