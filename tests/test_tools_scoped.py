"""seakeeping.tools.scoped.scoped_cache: a dict in a ContextVar for the block only."""

import contextvars

import pytest

from seakeeping.tools.scoped import scoped_cache

VAR: contextvars.ContextVar = contextvars.ContextVar("test_scoped", default=None)


def test_the_cache_exists_inside_the_block_only_and_nesting_keeps_the_outer_one():
    assert VAR.get() is None
    with scoped_cache(VAR):
        outer = VAR.get()
        outer["a"] = 1
        with scoped_cache(VAR):
            assert VAR.get() is outer  # the inner block adds to the outer cache
        assert VAR.get() is outer
    assert VAR.get() is None


def test_a_block_that_raises_leaves_no_cache_behind():
    with pytest.raises(RuntimeError):
        with scoped_cache(VAR):
            VAR.get()["a"] = 1
            raise RuntimeError("a job failed")
    assert VAR.get() is None
    with scoped_cache(VAR):
        assert VAR.get() == {}  # a new, empty cache: nothing kept from the failed block
