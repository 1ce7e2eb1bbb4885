"""Work cells: the cell file's keys, their SI settings and the loader.

One declaration per key drives the schema, the loader and docs/cell.md.
"""
