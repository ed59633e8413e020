"""Typed reading of TOML tables (ship files, scenarios, plugin parameters) with errors that name
the file, the field and the offending value."""
from __future__ import annotations

import math

import numpy as np

from mjship.errors import InputError


def read_text(path, what):
    """The text of an input file.

    Parameters
    ----------
    path : str or Path
        The file.
    what : str
        What it is (``"ship"``, ``"scenario"``), for the error message.

    Returns
    -------
    str
        Its text.

    Raises
    ------
    InputError
        Naming the file when it cannot be read.
    """
    from pathlib import Path

    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise InputError(f"cannot read {what} file: {exc.strerror}", file=str(path)) from None
    return text


def parse_toml(text, file):
    """Parse TOML text.

    Parameters
    ----------
    text : str
        TOML text.
    file : str
        Its file name, for the error message.

    Returns
    -------
    dict
        The parsed tables.

    Raises
    ------
    InputError
        For text that is not valid TOML.
    """
    import tomllib

    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"not valid TOML: {exc}", file=file) from None


def check_keys(table, allowed, file, prefix=""):
    """Reject keys outside ``allowed``.

    Parameters
    ----------
    table : dict
        The table read.
    allowed : iterable of str
        Its allowed keys.
    file : str
        File name, for the error message.
    prefix : str
        Dotted path of the table in the file (e.g. ``"hull"``).

    Raises
    ------
    InputError
        Naming the first unknown key and listing the allowed ones.
    """
    if not isinstance(table, dict):
        raise InputError("must be a table", file=file, field=prefix or None, value=table)
    unknown = sorted(set(table) - set(allowed))
    if unknown:
        raise InputError(f"unknown key (allowed: {', '.join(sorted(allowed)) or 'none'})",
                         file=file, field=f"{prefix}.{unknown[0]}" if prefix else unknown[0],
                         value=table[unknown[0]])


class TableReader:
    """Typed access to one TOML table, with errors naming the file, field and value.

    Parameters
    ----------
    table : dict or None
        The table.
    file : str
        File name, for error messages.
    prefix : str
        Dotted path of the table in the file (e.g. ``"hull"``).
    allowed : iterable of str, optional
        Allowed keys; others raise :class:`InputError` at once.
    """

    def __init__(self, table, file, prefix="", allowed=None):
        if table is not None and not isinstance(table, dict):
            raise InputError("must be a table", file=file, field=prefix or None, value=table)
        self.table, self.file, self.prefix = dict(table or {}), file, prefix
        if allowed is not None:
            check_keys(self.table, allowed, file, prefix)

    def field(self, key):
        """Dotted field name of ``key`` for messages."""
        return f"{self.prefix}.{key}" if self.prefix else key

    def error(self, key, msg):
        """An :class:`InputError` about ``key`` (to raise) with ``msg`` and its value."""
        return InputError(msg, file=self.file, field=self.field(key), value=self.table.get(key))

    def has(self, key):
        """Whether the table gives ``key``."""
        return key in self.table

    def _missing(self, key, default, required):
        if required or default is None:
            raise InputError("is required", file=self.file, field=self.field(key))
        return default

    def number(self, key, default=None, positive=False, nonnegative=False, required=False):
        """A finite number.

        Parameters
        ----------
        key : str
            The key.
        default : float, optional
            Value when absent; without it the key is required.
        positive, nonnegative : bool
            Reject values <= 0, or < 0.
        required : bool
            Required even with a default.

        Returns
        -------
        float
        """
        if key not in self.table:
            return self._missing(key, default, required)
        v = self.table[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise self.error(key, "must be a finite number")
        v = float(v)
        if positive and v <= 0:
            raise self.error(key, "must be positive")
        if nonnegative and v < 0:
            raise self.error(key, "must not be negative")
        return v

    def integer(self, key, default=None, minimum=None, required=False, maximum=None):
        """An integer (a float with an integral value, e.g. ``2.0``, is not accepted).

        Parameters
        ----------
        key : str
            The key.
        default : int, optional
            Value when absent; without it the key is required.
        minimum : int, optional
            Reject smaller values.
        required : bool
            Required even with a default.
        maximum : int, optional
            Reject larger values.

        Returns
        -------
        int
        """
        if key not in self.table:
            return self._missing(key, default, required)
        v = self.table[key]
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
            raise self.error(key, "must be an integer")
        v = int(v)
        if minimum is not None and v < minimum:
            raise self.error(key, f"must be >= {minimum}")
        if maximum is not None and v > maximum:
            raise self.error(key, f"must be <= {maximum}")
        return v

    def string(self, key, default=None, choices=None, required=False):
        """A string, optionally one of ``choices``.

        Parameters
        ----------
        key : str
            The key.
        default : str, optional
            Value when absent (unless ``required``).
        choices : iterable of str, optional
            Allowed values.
        required : bool
            Raise when absent.

        Returns
        -------
        str or None
        """
        if key not in self.table:
            return self._missing(key, default, required) if required else default
        v = self.table[key]
        if not isinstance(v, str):
            raise self.error(key, "must be a string")
        if choices and v not in choices:
            raise self.error(key, f"must be one of {sorted(choices)}")
        return v

    def array(self, key, shape, default=None):
        """A finite float array of a given shape.

        Parameters
        ----------
        key : str
            The key.
        shape : tuple of int
            Required shape.
        default : optional
            Returned when absent.

        Returns
        -------
        ndarray or the default
        """
        if key not in self.table:
            return default
        try:
            a = np.array(self.table[key], dtype=float)
        except (TypeError, ValueError):
            raise self.error(key, f"must be a numeric array of shape {shape}") from None
        if a.shape != tuple(shape):
            raise self.error(key, f"must have shape {tuple(shape)}, got {a.shape}")
        if not np.all(np.isfinite(a)):
            raise self.error(key, "must be finite")
        return a

    def vector(self, key, n, default=None):
        """A finite float array of length ``n`` (``default`` when absent)."""
        return self.array(key, (n,), default)

    def matrix6(self, key, default=None):
        """A 6x6 matrix, given in full or as its 6-element diagonal.

        Parameters
        ----------
        key : str
            The key.
        default : optional
            Returned when absent.

        Returns
        -------
        ndarray (6, 6) or the default
        """
        if key not in self.table:
            return default
        v = np.asarray(self.table[key], dtype=object)
        a = self.array(key, (6,) if v.shape == (6,) else (6, 6))
        return np.diag(a) if a.ndim == 1 else a
