"""Configuration: ``[tool.rapidlint]`` in ``pyproject.toml`` or the top level of ``rapidlint.toml``.

Each file is checked with the configuration nearest to it: the first directory, from the file's own upwards, that
holds a ``rapidlint.toml`` or a ``pyproject.toml`` with a ``[tool.rapidlint]`` table (``rapidlint.toml`` wins when
both exist). ``--config FILE`` uses one file for everything. Command-line options override the file.
Relative paths in a configuration (``cell``, ``io``, ``spec``, ``tasks.*.files``, globs) are relative to the
directory of the file that sets them.

Keys may be written with ``_`` or ``-`` (``per_file_ignores`` / ``per-file-ignores``). Unknown keys, selectors
that match no rule, options that a rule's model rejects → :class:`~rapidlint.errors.ConfigError` naming the
file, the key and (when it can be found) the line.

Example (``pyproject.toml``)::

    [tool.rapidlint]
    robotware = "7"
    select = ["ALL"]
    ignore = ["RL3"]                 # no execution tier
    per-file-ignores = { "legacy/*.mod" = ["style"] }
    external = ["SharedData"]        # modules/symbols loaded on the controller but not in this repository
    cell = "cell/cell.yaml"
    jobs = 1                         # `rapidlint check` in one process (default 0: one per core)

    [tool.rapidlint.rules.line-too-long]
    max = 120
"""

from __future__ import annotations

import difflib
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, ValidationError, field_validator

from rapidlint.errors import ConfigError

FailOn = Literal["error", "warning", "info", "hint", "never"]
SeverityName = Literal["error", "warning", "info", "hint"]
CONFIG_FILES = ("rapidlint.toml", "pyproject.toml")


class TaskTable(BaseModel):
    """``[tool.rapidlint.tasks.<name>]``: the files of one task (paths or globs) and its entry routine."""

    model_config = ConfigDict(extra="forbid")

    files: list[str] = Field(min_length=1)
    entry: str | None = None


class Config(BaseModel):
    """The validated configuration of one directory (see the module docstring for the file format).

    Attributes:
        select: selectors of the rules to run (None: every rule enabled by default).
        extend_select: selectors added to ``select``.
        ignore: selectors of rules not to run.
        per_file_ignores: glob → selectors ignored in matching files (globs without ``/`` match the file name).
        exclude: globs of files and directories that discovery skips.
        fail_on: lowest severity that makes the exit status 1.
        severity: selector (code, prefix or rule name) → the severity its findings get (the most specific selector
            wins, as in ``select``/``ignore``).
        min_severity: findings below this severity are not reported (the summary counts them as hidden).
        robotware: RobotWare major version, ``"6"`` or ``"7"``; None detects it per task (``.modx``/``.sysx``
            files or a RobotWare 7 backup → 7, else 6).
        entry: name of the entry routine of a task.
        tasks: explicitly defined tasks.
        external: modules or symbols assumed to exist on the controller although no file here defines them.
        io, cell, spec: paths of the optional inputs (EIO.cfg, cell description, task specification).
        output_format: default ``--output-format``.
        jobs: default ``--jobs`` of ``rapidlint check`` (0: one process per core; 1: one process), read from the
            configuration of the first path, like ``output_format``.
        rules: rule name → options (validated by the rule's ``config_model``).
        plugins: plugin section → options (validated by the plugin's model).
    """

    model_config = ConfigDict(extra="forbid", validate_assignment=False)

    select: list[str] | None = None
    extend_select: list[str] = Field(default_factory=list)
    ignore: list[str] = Field(default_factory=list)
    per_file_ignores: dict[str, list[str]] = Field(default_factory=dict)
    exclude: list[str] = Field(default_factory=list)
    fail_on: FailOn = "error"
    severity: dict[str, SeverityName] = Field(default_factory=dict)
    min_severity: SeverityName = "hint"
    robotware: Literal["6", "7"] | None = None
    entry: str = Field(default="main", pattern=r"^[A-Za-z][A-Za-z0-9_]*$")
    tasks: dict[str, TaskTable] = Field(default_factory=dict)
    external: list[str] = Field(default_factory=list)
    io: str | None = None
    cell: str | None = None
    spec: str | None = None
    output_format: str | None = None
    jobs: int | None = Field(default=None, ge=0)
    rules: dict[str, dict[str, Any]] = Field(default_factory=dict)
    plugins: dict[str, dict[str, Any]] = Field(default_factory=dict)

    _path: str | None = PrivateAttr(default=None)
    _root: Path = PrivateAttr(default_factory=Path.cwd)
    _prefix: str = PrivateAttr(default="")
    _text: str = PrivateAttr(default="")
    _bound: "BoundConfig | None" = PrivateAttr(default=None)

    @field_validator("robotware", mode="before")
    @classmethod
    def _robotware_number(cls, v: Any) -> Any:
        return str(v) if isinstance(v, int) and not isinstance(v, bool) else v

    # ------------------------------------------------------------------------------------------------- where

    @property
    def path(self) -> str | None:
        """The configuration file, or None for the built-in defaults."""
        return self._path

    @property
    def root(self) -> Path:
        """Directory that relative paths in this configuration are relative to."""
        return self._root

    def resolve_path(self, value: str | Path) -> Path:
        p = Path(value).expanduser()
        return p if p.is_absolute() else self._root / p

    def relative(self, path: str | Path) -> str:
        """``path`` relative to :attr:`root` (posix separators), or as given when outside it."""
        p = Path(path)
        try:
            return (p if p.is_absolute() else Path.cwd() / p).resolve().relative_to(self._root.resolve()).as_posix()
        except (ValueError, OSError):
            return p.as_posix()

    # --------------------------------------------------------------------------------------- bound results

    def bind(self, registry: Any, plugin_models: dict[str, type[BaseModel]] | None = None) -> "Config":
        """Check selectors, rule options and plugin sections against the registered rules; cache the results."""
        self._bound = BoundConfig.build(self, registry, plugin_models or {})
        return self

    @property
    def bound(self) -> "BoundConfig":
        if self._bound is None:
            raise RuntimeError("Config.bind(registry) must be called before the selection is used")
        return self._bound

    @property
    def enabled_codes(self) -> frozenset[str]:
        return self.bound.enabled

    def rule_options(self, rule_name: str) -> BaseModel | None:
        return self.bound.rule_options.get(rule_name)

    def plugin_options(self, name: str) -> BaseModel | None:
        return self.bound.plugin_options.get(name)

    def ignored_in(self, path: str) -> frozenset[str]:
        """Codes that ``per_file_ignores`` turns off in ``path``."""
        rel = self.relative(path)
        codes: set[str] = set()
        for pattern, selected in self.bound.per_file:
            if glob_match(pattern, rel):
                codes |= selected
        return frozenset(codes)

    def excluded(self, path: str | Path) -> bool:
        rel = self.relative(path)
        return any(glob_match(p, rel) or glob_match(p.rstrip("/") + "/**", rel) for p in self.exclude)

    def with_overrides(self, overrides: "Overrides | None") -> "Config":
        """A copy with command-line overrides applied (unbound: call :meth:`bind` again)."""
        if overrides is None or overrides.empty:
            return self
        update: dict[str, Any] = {}
        if overrides.select is not None:
            update["select"] = list(overrides.select)
        if overrides.extend_select:
            update["extend_select"] = [*self.extend_select, *overrides.extend_select]
        if overrides.ignore:
            update["ignore"] = [*self.ignore, *overrides.ignore]
        for key in ("fail_on", "min_severity", "robotware", "entry", "io", "cell", "spec", "output_format"):
            value = getattr(overrides, key)
            if value is not None:
                update[key] = str(value) if key in ("io", "cell", "spec") else value
        new = self.model_copy(update=update)
        new._path, new._root, new._prefix, new._text = self._path, self._root, self._prefix, self._text
        new._bound = None
        return new

    # ------------------------------------------------------------------------------------------------ errors

    def error(self, key: str, message: str) -> ConfigError:
        """A ConfigError for ``key`` (dotted, without the ``tool.rapidlint`` prefix) of this file."""
        return ConfigError(message, path=self._path, key=self._prefix + key if self._path else key,
                           line=_find_line(self._text, self._prefix, key) if self._text else None)


@dataclass(frozen=True)
class Overrides:
    """Settings given on the command line; they win over every configuration file."""

    select: tuple[str, ...] | None = None
    extend_select: tuple[str, ...] = ()
    ignore: tuple[str, ...] = ()
    fail_on: str | None = None
    min_severity: str | None = None
    robotware: str | None = None
    entry: str | None = None
    io: str | None = None
    cell: str | None = None
    spec: str | None = None
    output_format: str | None = None

    @property
    def empty(self) -> bool:
        return self == Overrides()


@dataclass
class BoundConfig:
    """A configuration checked against the registered rules."""

    enabled: frozenset[str]
    rule_options: dict[str, BaseModel]
    plugin_options: dict[str, BaseModel]
    per_file: list[tuple[str, frozenset[str]]]
    severity: dict[str, str] = field(default_factory=dict)  # code → severity set by the configuration

    @classmethod
    def build(cls, config: Config, registry: Any, plugin_models: dict[str, type[BaseModel]]) -> "BoundConfig":
        from rapidlint.rules.registry import UnknownSelector

        def parse(key: str, values: list[str]):
            out = []
            for i, text in enumerate(values):
                try:
                    out.append(registry.parse_selector(text))
                except UnknownSelector as exc:
                    raise config.error(key, str(exc)) from None
            return out

        select = parse("select", config.select) if config.select is not None else None
        extend = parse("extend_select", config.extend_select)
        ignore = parse("ignore", config.ignore)
        enabled = registry.enabled(select, extend, ignore)
        per_file = []
        for pattern, values in config.per_file_ignores.items():
            selectors = parse(f'per_file_ignores."{pattern}"', values)
            codes = frozenset(r.code for s in selectors for r in registry.matching(s))
            per_file.append((pattern, codes))

        severity: dict[str, tuple[int, str]] = {}
        for text, value in config.severity.items():
            (selector,) = parse(f'severity."{text}"', [text])
            for rule in registry.matching(selector):
                if rule.code not in severity or severity[rule.code][0] <= selector.specificity:
                    severity[rule.code] = (selector.specificity, value)

        rule_options: dict[str, BaseModel] = {}
        for rule in registry:
            if rule.config_model is None:
                continue
            section = config.rules.get(rule.name, {})
            try:
                rule_options[rule.name] = rule.config_model.model_validate(section)
            except ValidationError as exc:
                raise _validation_error(config, exc, f"rules.{rule.name}") from None
        for name in config.rules:
            rule = registry.get(name)
            if rule is None or rule.name != name:
                hint = f" (the section is named after the rule: rules.{rule.name})" if rule else ""
                close = difflib.get_close_matches(name, list(registry.by_name), n=1)
                hint = hint or (f" (did you mean rules.{close[0]}?)" if close else "")
                raise config.error(f"rules.{name}", f"no rule is named {name!r}{hint}")
            if rule.config_model is None:
                raise config.error(f"rules.{name}", f"rule {rule.code} {name} has no options")

        plugin_options: dict[str, BaseModel] = {}
        for section, model in plugin_models.items():
            try:
                plugin_options[section] = model.model_validate(config.plugins.get(section, {}))
            except ValidationError as exc:
                raise _validation_error(config, exc, f"plugins.{section}") from None
        for section in config.plugins:
            if section not in plugin_models:
                known = ", ".join(sorted(plugin_models)) or "none are loaded"
                raise config.error(f"plugins.{section}", f"no loaded plugin reads this section (known: {known})")
        return cls(enabled, rule_options, plugin_options, per_file, {c: v for c, (_, v) in severity.items()})


# ------------------------------------------------------------------------------------------------- loading


def load_config(path: str | Path) -> Config:
    """Read one configuration file (``rapidlint.toml``, ``pyproject.toml`` or any ``*.toml`` with top-level keys).

    A ``pyproject.toml`` without ``[tool.rapidlint]`` gives the defaults (rooted at its directory).
    """
    import tomllib

    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError("configuration file not found", path=str(p)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"cannot read configuration file: {exc}", path=str(p)) from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        line = _toml_error_line(str(exc))
        raise ConfigError(f"invalid TOML: {exc}", path=str(p), line=line) from None
    prefix = ""
    if p.name == "pyproject.toml":
        data = data.get("tool", {}).get("rapidlint", {})
        prefix = "tool.rapidlint."
        if not isinstance(data, dict):
            raise ConfigError("must be a table", path=str(p), key="tool.rapidlint")
    return config_from_dict(data, path=str(p), root=p.resolve().parent, prefix=prefix, text=text)


def config_from_dict(data: dict[str, Any], *, path: str | None = None, root: Path | None = None, prefix: str = "",
                     text: str = "") -> Config:
    """Validate a configuration mapping (keys as in the TOML table)."""
    normalised = _normalise_keys(data)
    probe = Config()
    probe._path, probe._prefix, probe._text = path, prefix, text
    try:
        config = Config.model_validate(normalised)
    except ValidationError as exc:
        raise _validation_error(probe, exc, "") from None
    config._path = path
    config._root = root or Path.cwd()
    config._prefix = prefix
    config._text = text
    return config


def _normalise_keys(data: dict[str, Any]) -> dict[str, Any]:
    """``-`` → ``_`` in the top-level keys and inside ``tasks.*`` (not in rule names, globs or plugin keys)."""
    out: dict[str, Any] = {}
    for key, value in data.items():
        k = key.replace("-", "_") if isinstance(key, str) else key
        if k == "tasks" and isinstance(value, dict):
            value = {name: ({kk.replace("-", "_"): vv for kk, vv in t.items()} if isinstance(t, dict) else t)
                     for name, t in value.items()}
        out[k] = value
    return out


def _validation_error(config: Config, exc: ValidationError, base: str) -> ConfigError:
    err = exc.errors()[0]
    loc = [str(x) for x in err["loc"]]
    key = ".".join(([base] if base else []) + loc)
    if err["type"] == "extra_forbidden":
        fields = _known_keys(config, base)
        close = difflib.get_close_matches(loc[-1].replace("-", "_"), fields, n=1)
        message = "unknown key" + (f" (did you mean {close[0]!r}?)" if close else "")
        if fields:
            message += f"; valid keys: {', '.join(sorted(fields))}"
    else:
        message = err["msg"]
        if "input" in err and not isinstance(err["input"], (dict, list)):
            message += f" (got {err['input']!r})"
    more = len(exc.errors()) - 1
    if more:
        message += f" (and {more} more problem{'s' if more > 1 else ''})"
    return config.error(key, message)


def _known_keys(config: Config, base: str) -> list[str]:
    if base == "":
        return list(Config.model_fields)
    return []


def _find_line(text: str, prefix: str, key: str) -> int | None:
    """Best-effort 1-based line of dotted ``key`` in ``text`` (after the ``prefix`` table header, if any).

    Tries the full key first, then its parents, so a bad value inside an inline table still points at the line
    of the enclosing key.
    """
    parts = [p.strip('"') for p in re.findall(r'"[^"]*"|[^.]+', key)]
    lines = text.splitlines()
    start = 0
    table = prefix.rstrip(".")
    if table:
        header = re.compile(r"^\s*\[+\s*" + re.escape(table) + r"\s*[\].]")
        start = next((i for i, line in enumerate(lines) if header.match(line)), 0)
    for depth in range(len(parts), 0, -1):
        name = parts[depth - 1]
        alt = "|".join(re.escape(a) for a in {name, name.replace("_", "-"), name.replace("-", "_")})
        as_key = re.compile(r'^\s*(?:[\w"\-]+\s*\.\s*)*"?(?:' + alt + r')"?\s*=')
        as_header = re.compile(r'^\s*\[+\s*(?:[^\]]*\.)?\s*"?(?:' + alt + r')"?\s*\]')
        for i in range(start, len(lines)):
            if as_key.match(lines[i]) or as_header.match(lines[i]):
                return i + 1
    return None


def _toml_error_line(message: str) -> int | None:
    m = re.search(r"line (\d+)", message)
    return int(m.group(1)) if m else None


# ---------------------------------------------------------------------------------------- per-directory lookup


def find_config_file(directory: Path) -> Path | None:
    """The configuration file governing ``directory``: the nearest ``rapidlint.toml`` or ``pyproject.toml`` with a
    ``[tool.rapidlint]`` table, searching upwards."""
    for d in (directory, *directory.parents):
        candidate = d / "rapidlint.toml"
        if candidate.is_file():
            return candidate
        if candidate.exists():  # a directory or a device where the user meant a configuration file
            raise ConfigError("is not a regular file; a configuration must be a TOML file", path=str(candidate))
        candidate = d / "pyproject.toml"
        if candidate.is_file() and _has_rapidlint_table(candidate):
            return candidate
    return None


def _has_rapidlint_table(path: Path) -> bool:
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return False
    return re.search(r"^\s*\[\s*tool\s*\.\s*rapidlint\s*[\].]", text, re.MULTILINE) is not None


class ConfigResolver:
    """Finds, loads, overrides and binds the configuration of each file; everything is cached per directory.

    Args:
        registry / plugin_models: what configurations are checked against (from the plugin host).
        config: use this configuration (a :class:`Config`, or the path of a file) for every file instead of
            searching; ``--config``.
        overrides: command-line settings applied on top.
    """

    def __init__(self, registry: Any, plugin_models: dict[str, type[BaseModel]] | None = None, *,
                 config: Config | str | Path | None = None, overrides: Overrides | None = None):
        self.registry = registry
        self.plugin_models = plugin_models or {}
        self.overrides = overrides
        self._by_dir: dict[Path, Config] = {}
        self._by_file: dict[Path | None, Config] = {}
        self._fixed: Config | None = None
        if config is not None:
            base = load_config(config) if isinstance(config, (str, Path)) else config
            self._fixed = self._finish(base)

    def _finish(self, config: Config) -> Config:
        return config.with_overrides(self.overrides).bind(self.registry, self.plugin_models)

    def for_path(self, path: str | Path | None) -> Config:
        """The configuration of file or directory ``path`` (the working directory for None)."""
        if self._fixed is not None:
            return self._fixed
        p = Path(path) if path is not None else Path.cwd()
        try:
            p = p.resolve()
        except OSError:
            p = Path(os.path.abspath(p))
        directory = p if p.is_dir() else p.parent
        cached = self._by_dir.get(directory)
        if cached is not None:
            return cached
        found = find_config_file(directory)
        config = self._by_file.get(found)
        if config is None:
            config = self._finish(load_config(found) if found else Config())
            self._by_file[found] = config
        self._by_dir[directory] = config
        return config

    @property
    def default(self) -> Config:
        """The configuration of the working directory."""
        return self.for_path(None)


# -------------------------------------------------------------------------------------------------- globs


_GLOB_CACHE: dict[str, re.Pattern[str]] = {}


def glob_match(pattern: str, relpath: str) -> bool:
    """Match a posix relative path against a glob (``**`` spans directories; ``*``, ``?``, ``[..]`` do not).

    A pattern without ``/`` matches the file name alone. Matching ignores case: RAPID files come from Windows
    tools that spell suffixes either way.
    """
    pattern = pattern.strip()
    if pattern.startswith("./"):
        pattern = pattern[2:]
    target = relpath if "/" in pattern.rstrip("/") else relpath.rsplit("/", 1)[-1]
    rx = _GLOB_CACHE.get(pattern)
    if rx is None:
        rx = _GLOB_CACHE[pattern] = re.compile(_glob_regex(pattern.rstrip("/")), re.IGNORECASE)
    return rx.fullmatch(target) is not None


def _glob_regex(pattern: str) -> str:
    out = []
    i = 0
    while i < len(pattern):
        c = pattern[i]
        if pattern.startswith("**/", i):
            out.append("(?:.*/)?")
            i += 3
        elif pattern.startswith("**", i):
            out.append(".*")
            i += 2
        elif c == "*":
            out.append("[^/]*")
            i += 1
        elif c == "?":
            out.append("[^/]")
            i += 1
        elif c == "[":
            j = pattern.find("]", i + 1)
            if j == -1:
                out.append(re.escape(c))
                i += 1
            else:
                body = pattern[i + 1 : j]
                if body.startswith("!"):
                    body = "^" + body[1:]
                out.append("[" + body.replace("\\", "\\\\") + "]")
                i = j + 1
        else:
            out.append(re.escape(c))
            i += 1
    return "".join(out)
