"""Locating the packaged assets (ships, scenarios, meshes, reference tables)."""
from __future__ import annotations

from pathlib import Path

from mjship.errors import InputError


def asset_root():
    """Folder of the packaged assets.

    Returns
    -------
    Path
        The ``mjship.assets`` package folder.
    """
    import mjship.assets as pkg
    return Path(pkg.__path__[0])


def asset(relpath):
    """Path of one packaged asset.

    Parameters
    ----------
    relpath : str or Path
        Path relative to the assets folder, e.g. ``"ships/box_barge.toml"``.

    Returns
    -------
    Path
        The existing file.

    Raises
    ------
    InputError
        When there is no such asset.
    """
    p = asset_root() / relpath
    if not p.exists():
        raise InputError("no such packaged asset", field="asset", value=str(relpath))
    return p
