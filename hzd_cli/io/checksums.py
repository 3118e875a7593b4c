"""Checksums of every dataset and attribute of an artifact, written with it and verified on every read.

:func:`stamp` stores, in the root attribute ``hzd_checksums`` (JSON), the sha256 of each
item as the file holds it: ``/path/of/dataset`` for a dataset's dtype, shape and values,
``/path@name`` for an attribute (``@name`` for one of the root). :func:`verify` recomputes
them and names the first item that differs, is missing or was added; a file whose bytes
changed anywhere an item lives is refused, never used. A file without the attribute was
not written by this hzd (or was damaged where the attribute lives) and is refused too.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from hzd_cli.errors import ArtifactError

#: Root attribute holding the checksums.
CHECKSUMS_ATTR = "hzd_checksums"


def _digest(value: Any) -> str:
    """sha256 of a value read from HDF5: its kind, shape and contents."""
    arr = np.asarray(value)
    digest = hashlib.sha256(f"{arr.dtype.str if arr.dtype.kind != 'O' else 'O'}{arr.shape}".encode())
    if arr.dtype.kind == "O":
        for item in arr.ravel():
            digest.update((item if isinstance(item, bytes) else str(item).encode()) + b"\0")
    else:
        digest.update(np.ascontiguousarray(arr).tobytes())
    return digest.hexdigest()


def _attrs(prefix: str, obj: h5py.HLObject, out: dict[str, str]) -> None:
    for name in obj.attrs:
        if not (prefix == "" and name == CHECKSUMS_ATTR):
            out[f"{prefix}@{name}"] = _digest(obj.attrs[name])


def checksums(h5: h5py.File) -> dict[str, str]:
    """Item (``/dataset`` or ``/group@attribute``) -> sha256 of every item of an open file."""
    out: dict[str, str] = {}
    _attrs("", h5, out)

    def visit(name: str, obj: h5py.HLObject) -> None:
        if isinstance(obj, h5py.Dataset):
            out[f"/{name}"] = _digest(obj[()])
        _attrs(f"/{name}", obj, out)

    h5.visititems(visit)
    return out


def stamp(h5: h5py.File) -> None:
    """Store the checksums of every item of a file open for writing (the last thing written)."""
    h5.attrs[CHECKSUMS_ATTR] = json.dumps(checksums(h5), sort_keys=True)


def verify(h5: h5py.File, file: Path | str) -> None:
    """Refuse a file whose items differ from their stored checksums.

    Raises:
        ArtifactError: no or unreadable checksums; an item changed, missing or added (naming it);
            the HDF5 structure itself too damaged to read.
    """
    try:
        stored = json.loads(str(h5.attrs[CHECKSUMS_ATTR]))
    except KeyError:
        raise ArtifactError("has no checksums (written by an older hzd, or damaged)", file=file,
                            hint="re-run the stage that wrote it") from None
    except (ValueError, OSError) as error:
        raise ArtifactError(f"its checksums are damaged ({error})", file=file) from None
    try:
        found = checksums(h5)
    except (OSError, KeyError, ValueError, RuntimeError, TypeError) as error:
        raise ArtifactError(f"is damaged: its HDF5 structure cannot be read ({str(error)[:200]})", file=file) from None
    for item in sorted(set(stored) | set(found)):
        if item not in found:
            raise ArtifactError(f"is damaged: '{item}' is missing", file=file)
        if item not in stored:
            raise ArtifactError(f"is damaged: '{item}' was not written by hzd", file=file)
        if stored[item] != found[item]:
            what = "attribute" if "@" in item else "dataset"
            raise ArtifactError(f"is damaged: the {what} '{item}' does not match its checksum", file=file,
                                hint="re-run the stage that wrote it")
