"""The project's own ASCII DXF reader (R12 ... R2018): `read_dxf(path) -> Drawing` in WCS mm.

Layers: `tags` (bytes -> pairs), `batch` and `entities` (geometry), `reader` (sections, blocks).
"""

from .reader import READERS, SUFFIXES, read_dxf

__all__ = ["READERS", "SUFFIXES", "read_dxf"]
