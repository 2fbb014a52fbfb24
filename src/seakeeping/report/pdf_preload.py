"""WeasyPrint and pypdf imported, if they can be: the worker pool's preload (seakeeping.io.jobs.PRELOAD).

The forkserver imports its preload modules once, before it forks the workers, and skips a module
that raises ImportError but dies of any other exception. WeasyPrint raises OSError when a system
library it loads at import (Pango) is missing; the PDF job then reports that itself. Importing
them here, ~0.45 s, is done while Snakemake builds the DAG instead of in the PDF job, the run's
serial tail.
"""

try:
    import pypdf  # noqa: F401
    import weasyprint  # noqa: F401
except Exception:  # noqa: BLE001 (any failure: the PDF job imports them again and says what is wrong)
    pass
