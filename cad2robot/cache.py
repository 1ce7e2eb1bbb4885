"""Content-addressed cache of compiled programs (`--cache DIR` on `compile` and `batch`).

An entry is found by a SHA-256 over everything that decides the output; a hit gives back the program bytes and report.json.
"""

from __future__ import annotations

import dataclasses
import enum
import hashlib
import json
import os
import shutil
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path, PurePath
from types import MappingProxyType

import numpy as np

from cad2robot.core.files import OutputError

# bump when the layout of an entry changes
ENTRY_FORMAT = 1
# environment variables that change program bytes (the INFORM job date): part of the key, and sent to Dask workers
OUTPUT_ENVIRONMENT = ("SOURCE_DATE_EPOCH",)
# the packages of this distribution: their source is part of every key, so a changed compiler misses
PACKAGES = ("cad2robot", "importers", "compiler", "postprocessors")


def _feed(h, value) -> None:
    """Feed `value` into hash `h` in a canonical, type-tagged form (the same content, the same bytes).

    Dataclasses by their init fields (fields made in __post_init__ are derived from those), mappings
    and sets sorted, arrays by dtype, shape and bytes, floats exactly (repr). An unknown type raises
    TypeError: a cell that cannot be fingerprinted must not share a key with another.
    """
    if value is None or isinstance(value, (bool, int, str)):
        h.update(f"{type(value).__name__}:{value!r};".encode())
    elif isinstance(value, float):
        h.update(f"float:{value!r};".encode())
    elif isinstance(value, bytes):
        h.update(b"bytes:%d;" % len(value))
        h.update(value)
    elif isinstance(value, enum.Enum):
        h.update(f"enum:{type(value).__qualname__}.{value.name};".encode())
    elif isinstance(value, PurePath):
        h.update(f"path:{value.as_posix()};".encode())
    elif isinstance(value, np.ndarray):
        array = np.ascontiguousarray(value)
        h.update(f"array:{array.dtype.str}:{array.shape};".encode())
        h.update(array.tobytes())
    elif isinstance(value, np.generic):
        _feed(h, value.item())
    elif dataclasses.is_dataclass(value) and not isinstance(value, type):
        h.update(f"dataclass:{type(value).__module__}.{type(value).__qualname__}{{".encode())
        for item in dataclasses.fields(value):
            if item.init:
                h.update(f"{item.name}=".encode())
                _feed(h, getattr(value, item.name))
        h.update(b"}")
    elif isinstance(value, Mapping):
        h.update(b"map{")
        for key in sorted(value, key=repr):
            _feed(h, key)
            _feed(h, value[key])
        h.update(b"}")
    elif isinstance(value, (set, frozenset)):
        h.update(b"set{")
        for digest in sorted(fingerprint(item) for item in value):
            h.update(digest.encode())
        h.update(b"}")
    elif isinstance(value, (list, tuple)):
        h.update(f"seq:{len(value)}[".encode())
        for item in value:
            _feed(h, item)
        h.update(b"]")
    elif hasattr(value, "__dict__") and type(value).__module__.split(".")[0] in PACKAGES:
        h.update(f"object:{type(value).__module__}.{type(value).__qualname__}".encode())
        _feed(h, vars(value))
    else:
        raise TypeError(f"cannot fingerprint a {type(value).__module__}.{type(value).__qualname__}")


def fingerprint(value) -> str:
    """SHA-256 (hex) of `value`'s canonical form (see `_feed`)."""
    h = hashlib.sha256()
    _feed(h, value)
    return h.hexdigest()


@lru_cache(maxsize=None)
def _tree_digest(root: str) -> str:
    """SHA-256 over the relative names and bytes of every file under `root` (no __pycache__)."""
    h = hashlib.sha256()
    base = Path(root)
    for path in sorted(p for p in base.rglob("*") if p.is_file() and "__pycache__" not in p.parts):
        h.update(path.relative_to(base).as_posix().encode() + b"\0")
        h.update(path.read_bytes())
        h.update(b"\0")
    return h.hexdigest()


@lru_cache(maxsize=None)
def _file_digest(path: str) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def compiler_version() -> str:
    """The version and a digest of this installation's source and data: any code change is a new key."""
    import importlib

    from cad2robot import __version__

    parts = [__version__]
    for name in PACKAGES:
        module = importlib.import_module(name)
        parts.append(f"{name}:{_tree_digest(str(Path(module.__file__).parent))}")
    return ";".join(parts)


def emitter_identity(emitter) -> str:
    """The target's class and the digest of the module that defines it (a plug-in's code is an input too)."""
    import inspect

    source = inspect.getsourcefile(emitter)
    return f"{emitter.__module__}.{emitter.__qualname__}:{_file_digest(source) if source else '?'}"


@dataclass(frozen=True)
class Entry:
    """A stored compile: the program files (name -> bytes) and report.json's bytes."""

    key: str
    files: dict
    report: bytes


def named_files(record) -> tuple[str, ...]:
    """Every file an options record names in its file fields (`metadata={"files": True}`), in order."""
    return tuple(file for item in dataclasses.fields(record) if item.metadata.get("files")
                 for file in getattr(record, item.name))


def record_content(record, contents: Mapping[str, bytes]) -> dict:
    """What the key holds of an options record: each of its fields by name, a walk over them all, so
    that no option can be left out. A file field holds each file's name and the SHA-256 of its bytes
    (`contents`: path -> bytes), not its path: the same part in another folder is the same compile."""
    held = {"record": f"{type(record).__module__}.{type(record).__qualname__}"}
    for item in dataclasses.fields(record):
        value = getattr(record, item.name)
        if item.metadata.get("files"):
            value = [(PurePath(file).name, hashlib.sha256(contents[file]).hexdigest()) for file in value]
        held[item.name] = value
    return held


def compile_key(drawing_name: str, drawing: bytes, cell, reading, emitting, emitter,
                contents: Mapping[str, bytes] = MappingProxyType({})) -> str:
    """The key of one compile: every input that can change a byte of the programs or the report.

    `drawing_name` is the file's name (the program is named after it); `cell` the loaded Cell (robot
    data, tool, limits, fixtures' geometry and the [targets.*] tables included); `reading` the
    `ReaderOptions` and `emitting` the `EmitOptions` records, with the target resolved to its name;
    `emitter` the target's class; `contents` the bytes of each file `reading` names (workpieces).
    """
    h = hashlib.sha256()
    _feed(h, {
        "format": ENTRY_FORMAT,
        "compiler": compiler_version(),
        "drawing_name": PurePath(drawing_name).name,
        "drawing": hashlib.sha256(drawing).hexdigest(),
        "cell": fingerprint(cell),
        "reading": record_content(reading, contents),
        "emitting": record_content(emitting, contents),
        "emitter": emitter_identity(emitter),
        "environment": {name: os.environ.get(name) for name in OUTPUT_ENVIRONMENT},
    })
    return h.hexdigest()


class Cache:
    """A folder of entries, DIR/<key[:2]>/<key>/ holding files/<program files>, report.json, entry.json.

    Entries are written to a temporary folder and renamed into place, so a reader sees a whole entry
    or none; two writers of one key both succeed (the second finds it there and drops its copy).
    """

    def __init__(self, root) -> None:
        self.root = Path(root)

    def _dir(self, key: str) -> Path:
        return self.root / key[:2] / key

    def get(self, key: str) -> Entry | None:
        folder = self._dir(key)
        try:
            meta = json.loads((folder / "entry.json").read_text(encoding="utf-8"))
            if meta.get("format") != ENTRY_FORMAT or meta.get("key") != key:
                return None
            files = {name: (folder / "files" / name).read_bytes() for name in meta["files"]}
            report = (folder / "report.json").read_bytes()
        except (OSError, ValueError, KeyError, TypeError):
            return None  # absent or damaged: plan again (and store over it)
        return Entry(key, files, report)

    def put(self, key: str, files: Mapping[str, bytes], report: bytes) -> None:
        folder = self._dir(key)
        try:
            folder.parent.mkdir(parents=True, exist_ok=True)
            tmp = Path(tempfile.mkdtemp(prefix=f".{key[:12]}.", dir=folder.parent))
        except OSError as error:
            raise OutputError(f"cannot write the cache {self.root}: {error.strerror or error}",
                              hint="give --cache a writable folder") from None
        try:
            (tmp / "files").mkdir()
            for name, data in files.items():
                (tmp / "files" / name).write_bytes(data)
            (tmp / "report.json").write_bytes(report)
            # entry.json last: its presence says the entry is whole
            (tmp / "entry.json").write_text(json.dumps({"format": ENTRY_FORMAT, "key": key, "files": sorted(files)}),
                                            encoding="utf-8")
            if folder.exists():
                shutil.rmtree(folder, ignore_errors=True)  # a damaged entry that get() refused
            os.replace(tmp, folder)
        except OSError:
            if not folder.exists():
                raise OutputError(f"cannot write the cache entry {folder}", hint="give --cache a writable folder") from None
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
