"""Reading and validating the catalog data files, and merging extensions.

The JSON files in ``data/`` are read once per process (``lru_cache``); a
catalog for one RobotWare version and one set of extensions is built once and
then shared, so callers may call :func:`load_catalog` freely.

The validated base entries are also kept in the per-user cache
(:mod:`rapidlint.cache`), keyed by the bytes of the data files and of
the code validating them: a later process unpickles them instead of validating
the files again, and validates whenever the files (or the models) change.
"""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path
from typing import Any, Iterable, Mapping, NamedTuple, TypeVar

from pydantic import BaseModel, ValidationError

from rapidlint import cache

from . import models as _models
from .catalog import Catalog, Entry
from .errors import CatalogError
from .models import ALL_VERSIONS, BuiltinData, CatalogExtension, DataType, Hallucination, ParamSlot, Routine

DATA_DIR = Path(__file__).parent / "data"
SCHEMA = 1
BASE_SOURCE = "base"
CACHE_NAME = "catalog"

M = TypeVar("M", bound=BaseModel)


class BaseEntries(NamedTuple):
    instructions: tuple[Routine, ...]
    functions: tuple[Routine, ...]
    datatypes: tuple[DataType, ...]
    data: tuple[BuiltinData, ...]
    hallucinations: tuple[Hallucination, ...]


def _describe(errors: list[dict[str, Any]], entries: list[Any]) -> str:
    first = errors[0]
    loc = list(first.get("loc", ()))
    where = ""
    if loc and isinstance(loc[0], int):
        idx = loc.pop(0)
        name = entries[idx].get("name", "?") if idx < len(entries) and isinstance(entries[idx], dict) else "?"
        where = f"entry {idx} ({name})"
    path = ".".join(str(p) for p in loc)
    more = f" (+{len(errors) - 1} more)" if len(errors) > 1 else ""
    return f"{where}{': ' + path if path else ''}: {first.get('msg', 'invalid')}{more}"


def _read_bytes(path: Path) -> bytes:
    try:
        return path.read_bytes()
    except OSError as exc:
        raise CatalogError(f"{path.name}: cannot read catalog file: {exc.strerror or exc}") from None


def _parse_entries(path: Path, data: bytes, model: type[M]) -> tuple[M, ...]:
    try:
        raw = json.loads(data)
    except json.JSONDecodeError as exc:
        raise CatalogError(f"{path.name}:{exc.lineno}:{exc.colno}: invalid JSON: {exc.msg}") from None
    if not isinstance(raw, dict) or raw.get("schema") != SCHEMA or not isinstance(raw.get("entries"), list):
        raise CatalogError(f"{path.name}: expected an object with \"schema\": {SCHEMA} and a list \"entries\"")
    entries = raw["entries"]
    from pydantic import TypeAdapter  # here: a run that finds the entries in the cache never needs it

    try:
        return tuple(TypeAdapter(list[model]).validate_python(entries))
    except ValidationError as exc:
        raise CatalogError(f"{path.name}: {_describe(exc.errors(), entries)}") from None


# The data file and model of each field of BaseEntries, in order.
BASE_FILES: tuple[tuple[str, type[BaseModel]], ...] = (
    ("instructions.json", Routine),
    ("functions.json", Routine),
    ("datatypes.json", DataType),
    ("data.json", BuiltinData),
    ("hallucinations.json", Hallucination),
)


@lru_cache(maxsize=1)
def base_entries() -> BaseEntries:
    """All entries of the shipped data files, validated, for every version."""
    return read_base_entries(DATA_DIR)


def read_base_entries(data_dir: Path) -> BaseEntries:
    """The validated entries of the data files in ``data_dir``: from the per-user cache when these very bytes
    were validated before (by the same models), else read, validated and cached."""
    files = [(data_dir / name, _read_bytes(data_dir / name), model) for name, model in BASE_FILES]
    key = _cache_key(files)
    if key is not None:
        cached = cache.load(CACHE_NAME, key, _is_base_entries, _cached_classes())
        if cached is not None:
            return cached
    result = _validate_base_entries(files)
    if key is not None:
        cache.store(CACHE_NAME, key, result)
    return result


def _cached_classes() -> list[type]:
    """The classes a cached :class:`BaseEntries` may hold: it and the catalog's own models, nothing else."""
    from rapidlint.catalog import models

    return [BaseEntries] + [v for v in vars(models).values()
                            if isinstance(v, type) and v.__module__ == models.__name__]


def _validating_code() -> tuple[bytes, ...] | None:
    """The source of the code that validates the entries (this module and the models), or None if unreadable."""
    try:
        return Path(__file__).read_bytes(), Path(_models.__file__).read_bytes()
    except (OSError, TypeError):  # no readable source (zipped, frozen): validate every time
        return None


# Read at import, not when a key is needed: a process must not store what its (older) code validated under the
# key of source that changed on disk since it started.
_VALIDATING_CODE = _validating_code()


def _cache_key(files: list[tuple[Path, bytes, type[BaseModel]]]) -> str | None:
    """Digest of the data and of the code that validates them (None when that code cannot be read)."""
    if _VALIDATING_CODE is None:
        return None
    schema = f"schema {SCHEMA}; files {[(p.name, m.__name__) for p, _, m in files]}".encode()
    return cache.cache_key([schema, *_VALIDATING_CODE, *(data for _, data, _ in files)])


def _is_base_entries(value: object) -> bool:
    return isinstance(value, BaseEntries) and all(
        isinstance(items, tuple) and all(type(item) is model for item in items)
        for items, (_, model) in zip(value, BASE_FILES))


def _validate_base_entries(files: list[tuple[Path, bytes, type[BaseModel]]]) -> BaseEntries:
    result = BaseEntries(*(_parse_entries(path, data, model) for path, data, model in files))
    result = result._replace(**_share_equal_parameters(result.instructions, result.functions))
    for name, kind in (("instructions.json", "instruction"), ("functions.json", "function")):
        for r in getattr(result, name.removesuffix(".json")):
            if r.kind != kind:
                raise CatalogError(f"{name}: entry {r.name} has kind {r.kind!r}, expected {kind!r}")
    seen: set[str] = set()
    for h in result.hallucinations:
        if h.name.lower() in seen:
            raise CatalogError(f"hallucinations.json: {h.name} is listed twice")
        seen.add(h.name.lower())
    return result


def _share_equal_parameters(instructions: tuple[Routine, ...], functions: tuple[Routine, ...]
                            ) -> dict[str, tuple[Routine, ...]]:
    """The routines with each distinct parameter and parameter slot as one object shared by all that have it.

    Routines repeat the same parameters (``Speed:speeddata``, ``\\WObj:wobjdata`` ...): the 2 343 parameters in
    2 086 slots are 880 and 823 distinct ones. Shared, the cached catalog unpickles in about half the time. The
    models are frozen, so sharing cannot be noticed; objects are shared only when their fields *and* the fields
    they were given explicitly are equal.
    """
    shared: dict[tuple[BaseModel, frozenset[str]], Any] = {}

    def one(item: Any) -> Any:
        return shared.setdefault((item, frozenset(item.model_fields_set)), item)

    def slot_of(slot: ParamSlot) -> ParamSlot:
        alternatives = tuple(one(p) for p in slot.alternatives)
        if any(a is not b for a, b in zip(alternatives, slot.alternatives)):
            slot = slot.model_copy(update={"alternatives": alternatives})
        return one(slot)

    def routines(items: tuple[Routine, ...]) -> tuple[Routine, ...]:
        out = []
        for routine in items:
            params = tuple(slot_of(s) for s in routine.params)
            if any(a is not b for a, b in zip(params, routine.params)):
                routine = routine.model_copy(update={"params": params})
            out.append(routine)
        return tuple(out)

    return {"instructions": routines(instructions), "functions": routines(functions)}


def load_extension_file(path: str | Path) -> CatalogExtension:
    """Read a plugin's catalog extension from a JSON file (the model's fields as keys)."""
    p = Path(path)
    try:
        raw = json.loads(p.read_bytes())
    except OSError as exc:
        raise CatalogError(f"{p}: cannot read catalog extension: {exc.strerror or exc}") from None
    except json.JSONDecodeError as exc:
        raise CatalogError(f"{p}:{exc.lineno}:{exc.colno}: invalid JSON: {exc.msg}") from None
    try:
        return CatalogExtension.model_validate(raw)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = ".".join(str(x) for x in err.get("loc", ()))
        raise CatalogError(f"{p}: {loc}: {err.get('msg', 'invalid')}") from None


def _extension_from_mapping(raw: Mapping[str, Any]) -> CatalogExtension:
    source = raw.get("source", "?")
    try:
        return CatalogExtension.model_validate(dict(raw))
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = ".".join(str(x) for x in err.get("loc", ()))
        raise CatalogError(f"catalog extension '{source}': {loc}: {err.get('msg', 'invalid')}") from None


class _ExtensionKey:
    """Hashable stand-in for an extension (its values may hold lists), for the cache key."""

    __slots__ = ("extension", "_text", "_hash")

    def __init__(self, extension: CatalogExtension | Mapping[str, Any]) -> None:
        if isinstance(extension, Mapping):
            extension = _extension_from_mapping(extension)
        if not isinstance(extension, CatalogExtension):
            raise CatalogError(
                f"catalog extensions must be CatalogExtension objects or mappings, got {type(extension).__name__}"
            )
        self.extension = extension
        self._text = extension.model_dump_json()
        self._hash = hash(self._text)

    def __hash__(self) -> int:
        return self._hash

    def __eq__(self, other: object) -> bool:
        return isinstance(other, _ExtensionKey) and self._text == other._text


def load_catalog(
    robotware: str | int = "6", extensions: Iterable[CatalogExtension | Mapping[str, Any]] = ()
) -> Catalog:
    """The catalog for one RobotWare major version ("6" or "7"), with plugin extensions merged.

    ``extensions`` are :class:`CatalogExtension` objects or plain mappings of the same
    fields (as a plugin's ``rapidlint_catalog_extensions`` hook may return them);
    a version such as "6.14" or "7.10" selects its major version.
    Raises :class:`CatalogError` for an unknown version, invalid data, an extension
    entry that clashes with an entry of another kind, or a reference to an unknown type.
    """
    version = str(robotware).strip().split(".")[0]
    if version not in ALL_VERSIONS:
        raise CatalogError(f"unknown RobotWare version {robotware!r}; expected one of {', '.join(ALL_VERSIONS)}")
    keys = tuple(_ExtensionKey(e) for e in extensions)
    return _build(version, keys)


@lru_cache(maxsize=16)
def _build(version: str, keys: tuple[_ExtensionKey, ...]) -> Catalog:
    base = base_entries()
    index: dict[str, Entry] = {}
    overridden: dict[str, str] = {}

    def add(kind: str, item: Routine | DataType | BuiltinData, source: str) -> None:
        key = item.name.lower()
        old = index.get(key)
        if old is not None:
            if old.kind != kind:
                raise CatalogError(
                    f"{kind} {item.name!r} from '{source}' clashes with {old.kind} {old.item.name!r} from '{old.source}'"
                )
            if old.source != BASE_SOURCE and old.source != source and old.item != item:
                raise CatalogError(
                    f"{kind} {item.name!r} is defined differently by '{old.source}' and '{source}'"
                )
            if old.source == source and source == BASE_SOURCE:
                raise CatalogError(f"{kind} {item.name!r} is listed twice in the base catalog")
            overridden[key] = old.source
        index[key] = Entry(kind, item, source)

    for kind, items in (
        ("instruction", base.instructions),
        ("function", base.functions),
        ("datatype", base.datatypes),
        ("datum", base.data),
    ):
        for item in items:
            add(kind, item, BASE_SOURCE)
    sources = [BASE_SOURCE]
    for k in keys:
        ext = k.extension
        if ext.source == BASE_SOURCE or ext.source in sources:
            raise CatalogError(f"catalog extension source name {ext.source!r} is used twice")
        sources.append(ext.source)
        for kind, items in (
            ("instruction", ext.instructions),
            ("function", ext.functions),
            ("datatype", ext.datatypes),
            ("datum", ext.data),
        ):
            for item in items:
                add(kind, item, ext.source)

    catalog = Catalog(version, tuple(sources), index, base.hallucinations, overridden)
    problems = catalog.reference_problems()
    if problems:
        shown = "; ".join(problems[:5])
        more = f" (+{len(problems) - 5} more)" if len(problems) > 5 else ""
        raise CatalogError(f"catalog for RobotWare {version} has unresolved references: {shown}{more}")
    return catalog
