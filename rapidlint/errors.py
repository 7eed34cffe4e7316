"""Error types for bad input. The CLI prints them as one clear message and exits with status 2, never a traceback.

Every error names what the user has to fix: the file, and where it can, the key and the line.
"""

from __future__ import annotations


class RapidlintError(Exception):
    """Base class of every error caused by the user's input, configuration or installation."""


class UsageError(RapidlintError):
    """Bad command-line use: an unknown selector, a missing path, conflicting options."""


class LocatedError(RapidlintError):
    """An error in a file the user wrote, read as ``path:line: key: message``.

    ``path`` is the file, ``key`` the dotted key as written in it (``tool.rapidlint.select``), ``line`` the 1-based
    line of that key when it could be found.
    """

    def __init__(self, message: str, *, path: str | None = None, key: str | None = None, line: int | None = None):
        self.message = message
        self.path = path
        self.key = key
        self.line = line
        super().__init__(str(self))

    def __str__(self) -> str:
        where = ""
        if self.path:
            where = self.path + (f":{self.line}" if self.line else "") + ": "
        key = f"{self.key}: " if self.key else ""
        return f"{where}{key}{self.message}"


class ConfigError(LocatedError):
    """A configuration file (or a CLI override) that does not validate."""


class PluginError(RapidlintError):
    """A plugin that cannot be used: it fails to import, or its rules clash with another plugin's."""

    def __init__(self, message: str, *, plugins: tuple[str, ...] = ()):
        self.plugins = plugins
        super().__init__(message)


class InputError(RapidlintError):
    """An optional input (``--cell``, ``--io``, ``--spec``) that cannot be loaded."""
