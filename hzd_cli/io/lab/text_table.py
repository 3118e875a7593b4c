"""Tab-separated numeric tables, the common layer of the marker and force readers.

Every problem is an :class:`~hzd_cli.errors.InputDataError` that names the file, the
1-based line and the column, so that a user can open the file at the right place.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hzd_cli.errors import InputDataError


def read_lines(path: Path) -> list[str]:
    """The lines of a text file (without line endings; CRLF and LF both work).

    Raises:
        InputDataError: the file does not exist, is not text, or is empty.
    """
    if not path.is_file():
        raise InputDataError("no such file", file=path, hint="check the path of the trial")
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as error:
        raise InputDataError(f"not a text file ({error.reason} at byte {error.start})", file=path) from None
    if not text.strip():
        raise InputDataError("the file is empty", file=path,
                             hint="export the trial again from the motion-capture software")
    return text.splitlines()


def split_fields(line: str) -> list[str]:
    """Tab-separated fields of one line, stripped of surrounding blanks."""
    return [field.strip() for field in line.split("\t")]


def parse_rows(path: Path, lines: list[str], first_line: int, names: list[str]) -> tuple[np.ndarray, int]:
    """Parse the numeric data rows of a table.

    Args:
        path: The file (for messages).
        lines: The data lines, from the first data row to the end of the file.
        first_line: 1-based line number of ``lines[0]`` in the file.
        names: Column names, one per field; a row may have fewer fields (the missing
            ones are empty) but not more non-empty ones.

    Returns:
        The values, shape (rows, len(names)), NaN where a cell is empty, and the
        1-based line number of the first row. Blank lines at the end are ignored.

    Raises:
        InputDataError: a cell is not a number, a row has too many fields, or there
            are no data rows.
    """
    while lines and not lines[-1].strip():
        lines = lines[:-1]
    if not lines:
        raise InputDataError("has a header but no data rows", file=path, row=first_line,
                             hint="the trial must hold at least one step of walking")
    values = np.full((len(lines), len(names)), np.nan)
    for i, line in enumerate(lines):
        fields = split_fields(line)
        while fields and not fields[-1]:
            fields.pop()
        if len(fields) > len(names):
            raise InputDataError(f"has {len(fields)} fields, the header names {len(names)} columns",
                                 file=path, row=first_line + i)
        for j, cell in enumerate(fields):
            if cell:
                values[i, j] = _number(path, cell, first_line + i, names[j])
    return values, first_line


def _number(path: Path, cell: str, line: int, column: str) -> float:
    try:
        value = float(cell)
    except ValueError:
        raise InputDataError(f"{cell!r} is not a number", file=path, row=line, column=column,
                             hint="every data cell must be a number (or empty for a gap)") from None
    if not np.isfinite(value):
        raise InputDataError(f"{cell!r} is not a finite number", file=path, row=line, column=column)
    return value


def column_index(path: Path, names: list[str], wanted: str, line: int) -> int:
    """Index of the column ``wanted`` in a header.

    Raises:
        InputDataError: the column is not there.
    """
    if wanted not in names:
        raise InputDataError(f"column '{wanted}' is missing from the header", file=path, row=line,
                             column=wanted)
    return names.index(wanted)
