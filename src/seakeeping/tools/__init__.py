"""seakeeping.tools: small shared helpers with no physics, importable from every layer above conventions.

- :mod:`.files`: atomic writing (temporary file + rename, mode 0644): the one writer of result files.
- :mod:`.textfiles`: the commented-``#``-header CSV reader with ``file:line`` errors, and the
  finite-number parser.
- :mod:`.frames`: a pandas table's columns without its ``.attrs`` (which pandas deep-copies into
  every column read).
- :mod:`.scoped`: the activation of a cache that lives only inside a ``with`` block (the
  close-fit, wave-term and measured-row caches).
- :mod:`.numerics`: composite Simpson weights and PCHIP in numpy alone (SciPy's arithmetic;
  ``docs/architecture.md`` records the start-up measurement behind keeping them).

Import the modules themselves (``from seakeeping.tools.files import atomic_write``): this package
imports nothing, so a job pays only for what it uses.
"""
