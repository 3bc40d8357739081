# SPDX-License-Identifier: MIT
"""Scene dicts as JSON (the extension module's json.dumps default=)."""


def plain_json(value):
    """json.dumps's default= for scene dicts: numpy scalars and arrays as plain numbers and lists
    (anything else is not JSON: a TypeError naming its type)."""
    tolist = getattr(value, "tolist", None)
    if tolist is not None and type(value).__module__ == "numpy":
        return tolist()
    raise TypeError(f"{type(value).__name__} is not a JSON value")
