"""Exceptions with the file, field and value that caused them."""


class MjshipError(Exception):
    """Base class of mjship's own errors."""


class InputError(MjshipError, ValueError):
    """Bad user input. The message names the file, the field and the offending value.

    Parameters
    ----------
    message : str
        What is wrong.
    file : str, optional
        The input file.
    field : str, optional
        Dotted field name in it.
    value : optional
        The offending value.
    """

    def __init__(self, message, file=None, field=None, value=None):
        self.file, self.field, self.value = file, field, value
        where = []
        if file is not None:
            where.append(f"file {file}")
        if field is not None:
            where.append(f"field '{field}'")
        if value is not None or field is not None:
            where.append(f"value {value!r}")
        super().__init__(f"{', '.join(where)}: {message}" if where else message)


class MeshError(MjshipError, ValueError):
    """A hull or compartment mesh that cannot be used (open, inverted, wrong units)."""
