"""Exceptions with the file, field and value that caused them."""


class MjshipError(Exception):
    """Base class of mjship's own errors."""


def _located(message, file, field, value):
    """``message`` prefixed with where it happened: ``file F, field 'x.y', value V: message``."""
    where = []
    if file is not None:
        where.append(f"file {file}")
    if field is not None:
        where.append(f"field '{field}'")
    if value is not None or field is not None:
        where.append(f"value {value!r}")
    return f"{', '.join(where)}: {message}" if where else message


class InputError(MjshipError, ValueError):
    """Bad user input. The message names the file, the field and the offending value.

    Parameters
    ----------
    message : str
        What is wrong (kept, without the location, as ``self.message``).
    file : str, optional
        The input file.
    field : str, optional
        Dotted field name in it.
    value : optional
        The offending value.
    """

    def __init__(self, message, file=None, field=None, value=None):
        self.file, self.field, self.value = file, field, value
        self.message = message
        super().__init__(_located(message, file, field, value))


class MeshError(MjshipError, ValueError):
    """A hull or compartment mesh that cannot be used (open, inverted, wrong units).

    Parameters
    ----------
    message : str
        What is wrong (kept, without the location, as ``self.message``).
    file, field, value : optional
        The input file that names the mesh, the field there and its value (e.g. the ship
        file, ``hull.file`` and the mesh path), as in :class:`InputError`.
    """

    def __init__(self, message, file=None, field=None, value=None):
        self.file, self.field, self.value = file, field, value
        self.message = message
        super().__init__(_located(message, file, field, value))
