"""Summaries as strict JSON (RFC 8259): what ``--json`` prints and the run manifest holds.

Python's ``json`` writes NaN and infinities as the bare words ``NaN`` and ``Infinity``, which
are not JSON: jq and most other parsers refuse the whole document. A summary's undefined number
(a correlation with a constant reference, an eigenvalue that was not computed) is ``null`` instead.
"""

from __future__ import annotations

import json
import math
from typing import Any


def json_text(value: Any, **dumps: Any) -> str:
    """Strict JSON of ``value``: arrays as lists, NaN and +-inf as null, other objects as their text."""
    return json.dumps(plain(value), allow_nan=False, **dumps)


def plain(value: Any) -> Any:
    """``value`` as plain JSON values: dicts, lists, str, int, float (finite) and None."""
    if hasattr(value, "tolist"):
        value = value.tolist()
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if value is None or isinstance(value, (bool, int, str)):
        return value
    return str(value)
