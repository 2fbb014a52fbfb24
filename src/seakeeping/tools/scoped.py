"""A cache that exists only inside a ``with`` block: the activation the scoped caches share.

:func:`seakeeping.sectional.closefit.cached_close_fits`,
:func:`seakeeping.strip.excitation.cached_wave_terms` and
:func:`seakeeping.validation.layers.cached_selections` each keep their cache (a dict) in a
:class:`contextvars.ContextVar` that is None outside their block; :func:`scoped_cache` sets it
for the block and resets it after, so nothing is kept between jobs of a persistent worker.
"""

from __future__ import annotations

import contextlib
import contextvars
from collections.abc import Iterator


@contextlib.contextmanager
def scoped_cache(var: contextvars.ContextVar) -> Iterator[None]:
    """An empty dict in ``var`` for the duration of the block, None again after it (also when the
    block raises). Nested use keeps the outer block's dict: an inner block adds to it."""
    if var.get() is not None:
        yield
        return
    token = var.set({})
    try:
        yield
    finally:
        var.reset(token)
