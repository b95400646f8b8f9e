"""One BLAS thread per process: reproducible bytes and no thread spin on a busy machine.

On the project's 2-core machine a threaded OpenBLAS made short matrix products 5-50x
slower when other jobs ran, and the order of a threaded reduction changed the last digit
of results, so that two runs of one command could print different ``--json`` bytes
(docs/performance.md). numpy and scipy each bundle their own OpenBLAS; scipy's is loaded
only when ``scipy.linalg`` is first imported. So both ways are used:

* the thread-count variables are set before any BLAS is loaded (they govern every BLAS
  library loaded later, scipy's included);
* threadpoolctl limits the BLAS libraries already loaded (a Python session that imported
  numpy before calling the API or ``mdsel.cli.main``).
"""

from __future__ import annotations

import os
import sys

_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def pin_blas_threads() -> None:
    """Limit every BLAS library of this process, loaded now or later, to one thread."""
    for v in _VARIABLES:
        os.environ[v] = "1"
    if "numpy" in sys.modules or "scipy" in sys.modules:
        from threadpoolctl import threadpool_limits

        threadpool_limits(limits=1, user_api="blas")


__all__ = ["pin_blas_threads"]
