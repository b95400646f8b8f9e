"""Samples of a study on Dask: a local cluster by default, or an existing scheduler.

Optional: ``pip install ".[distributed]"`` (dask + distributed). The case is sent to the
workers once (``Client.scatter``); batches of samples run as tasks and come back as small
records; ``progress(done, total)`` follows them. With ``scheduler`` the workers must import
the same mdsel (start them with the project on ``PYTHONPATH``, or install it there).

Each worker process runs one task at a time with one BLAS thread
(:func:`mdsel.threads.pin_blas_threads`), and native writes to its stdout (the HiGHS
banner) are dropped, so that nothing but mdsel's report reaches the user's stdout.

Faults (``docs/errors.md``, "Issue 23"): the scheduler is first asked who it is, within
``timeout_s`` (a silent listener, a server answering junk, a closed port: one
:class:`~mdsel.exceptions.InputError`); it must have a worker within ``timeout_s``. A batch
lost with its worker (or with the scattered case) is resubmitted, at most
:data:`MAX_RESUBMITS` times, once a worker is there again. When the scheduler is lost, or
no worker comes back within ``timeout_s``, the samples done so far are returned in a
:class:`Samples` marked partial (``lost`` says why), never thrown away. Dask's own log
lines are silenced while the study runs.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import os
import re
from collections.abc import Iterator

from mdsel.exceptions import InputError

BATCHES_PER_WORKER = 4
MAX_STUDY_SAMPLES = 100_000
"""Most samples of one study (``--uncertainty N``): each re-scores the whole machine."""
MAX_WORKERS = 256
"""Most workers of a local cluster (``--workers``)."""
MAX_SEED = 2**32 - 1
MAX_RESUBMITS = 3
"""How often one batch is resubmitted after its worker was lost."""
CONNECT_TIMEOUT_S = 10.0
"""Default time to reach a scheduler and to wait for a worker [s]."""
SCHEMES = ("tcp", "tls", "ws", "wss")
_HOST = re.compile(r"^(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9]([A-Za-z0-9.-]{0,252}[A-Za-z0-9])?)$")


def check_address(text: str) -> str:
    """``text`` as a scheduler address ``[scheme://]host[:port]``; ValueError saying why
    when it is not one (an unknown scheme, no host, a port that is not 1…65535)."""
    if not isinstance(text, str) or not text or len(text) > 300:
        raise ValueError(f"{text!r} is not a scheduler address (write tcp://HOST:PORT)")
    scheme, sep, rest = text.partition("://")
    if not sep:
        scheme, rest = "tcp", text
    if scheme not in SCHEMES:
        raise ValueError(
            f"{text!r}: unknown scheme {scheme!r}; use one of {', '.join(SCHEMES)} "
            "(tcp://HOST:PORT)"
        )
    host, port = rest, None
    m = re.match(r"^(.*):(\d+)$", rest)
    if m and not rest.endswith("]"):
        host, port = m.group(1), int(m.group(2))
    if not _HOST.match(host):
        raise ValueError(f"{text!r}: {host!r} is not a host name or address (tcp://HOST:PORT)")
    if port is not None and not 1 <= port <= 65535:
        raise ValueError(f"{text!r}: port {port} is outside 1 to 65535")
    return text if sep else f"tcp://{text}"


class Samples(list):
    """The records of a study, in sample order (a list); ``asked``: the samples asked for;
    ``lost`` says why the study stopped early (the scheduler or every worker lost), None
    when all were scored; ``resubmitted``: batches run again after their worker was lost."""

    def __init__(self, records=(), asked: int = 0, lost: str | None = None):
        super().__init__(records)
        self.asked = asked
        self.lost = lost
        self.resubmitted = 0

    @property
    def partial(self) -> bool:
        return self.lost is not None


def check_arguments(n, seed, workers, timeout_s) -> None:
    """:class:`InputError` naming the argument for a sample count, seed, worker count or
    timeout out of its bounds (:data:`MAX_STUDY_SAMPLES`, :data:`MAX_SEED`,
    :data:`MAX_WORKERS`, 600 s)."""
    for name, value, lo, hi in (
        ("n", n, 1, MAX_STUDY_SAMPLES),
        ("seed", seed, 0, MAX_SEED),
        ("workers", 1 if workers is None else workers, 1, MAX_WORKERS),
    ):
        if isinstance(value, bool) or not isinstance(value, int) or not lo <= value <= hi:
            raise InputError(f"{name} must be an integer from {lo} to {hi:,}, got {value!r}")
    if isinstance(timeout_s, bool) or not isinstance(timeout_s, int | float):
        raise InputError(f"timeout_s must be a number of seconds, got {timeout_s!r}")
    if not 0 < timeout_s <= 600:
        raise InputError(f"timeout_s must be in (0, 600] s, got {timeout_s!r}")


def _identity(address: str, timeout_s: float):
    """What the server at ``address`` says it is (Dask's ``identity`` call), within about
    ``timeout_s``; raises what the connection raised."""
    from distributed.core import rpc

    async def identity():
        r = rpc(address, timeout=timeout_s)
        try:
            # a little longer than the connect timeout: a closed port is an OSError first
            return await asyncio.wait_for(r.identity(), 1.5 * timeout_s + 0.5)
        finally:
            await r.close_rpc()

    return asyncio.run(identity())


def _probe(address: str, timeout_s: float) -> None:
    """Ask the server at ``address`` who it is, within ``timeout_s``; InputError unless a
    Dask scheduler answers."""
    where = "--scheduler"
    try:
        ident = _identity(address, timeout_s)
    except TimeoutError:
        raise InputError(
            f"the server at {address} did not answer within {timeout_s:g} s "
            "(--connect-timeout); is it a Dask scheduler?",
            where,
        ) from None
    except OSError as exc:
        raise InputError(f"no Dask scheduler at {address} ({exc})", where) from None
    except Exception as exc:  # MemoryError, ValueError … from decoding a junk answer
        raise InputError(
            f"the server at {address} does not answer as a Dask scheduler "
            f"({type(exc).__name__}: {str(exc)[:80]})",
            where,
        ) from None
    if not isinstance(ident, dict) or ident.get("type") != "Scheduler":
        raise InputError(f"the server at {address} is not a Dask scheduler", where)


def _client(scheduler: str | None, workers: int | None, timeout_s: float = CONNECT_TIMEOUT_S):
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise InputError(
            'the uncertainty study runs on Dask: pip install ".[distributed]"'
        ) from None
    if scheduler:
        try:
            address = check_address(scheduler)
        except ValueError as exc:
            raise InputError(str(exc), "--scheduler") from None
        _probe(address, timeout_s)
        try:
            client = Client(address, timeout=f"{timeout_s}s")
        except (OSError, TimeoutError) as exc:
            raise InputError(f"no Dask scheduler at {address} ({exc})", "--scheduler") from None
        try:
            client.wait_for_workers(1, timeout=timeout_s)
        except (TimeoutError, OSError):
            client.close()
            raise InputError(
                f"the Dask scheduler at {address} has no worker (waited {timeout_s:g} s, "
                "--connect-timeout); start one with: dask worker " + address,
                "--scheduler",
            ) from None
        return client, None
    n = workers or max(1, min(os.cpu_count() or 1, 4))
    cluster = LocalCluster(
        n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
        silence_logs=50,
    )  # fmt: skip
    return Client(cluster), cluster


@contextlib.contextmanager
def _quiet_fd1():
    """Native writes to fd 1 (a solver's banner) go to /dev/null for the block."""
    try:
        saved = os.dup(1)
    except OSError:
        yield
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    try:
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


@contextlib.contextmanager
def _quiet_dask_logs() -> Iterator[None]:
    """Dask's loggers (reconnect attempts, tracebacks of a lost connection) say nothing
    while the study runs: its faults end in one line of mdsel's."""
    loggers = [logging.getLogger(n) for n in ("distributed", "tornado", "asyncio")]
    old = [(lg, lg.level) for lg in loggers]
    for lg in loggers:
        lg.setLevel(logging.CRITICAL + 1)
    try:
        yield
    finally:
        for lg, level in old:
            lg.setLevel(level)


def _batch(score, case, spec, seed: int, samples: list[int]) -> list:
    """One task: score a batch of samples on a worker with ``score(case, spec, seed, k)``
    (a module-level function, so Dask can send it)."""
    from mdsel.threads import pin_blas_threads

    pin_blas_threads()
    with _quiet_fd1():
        return [score(case, spec, seed, k) for k in samples]


def _scheduler_gone(client, timeout_s: float) -> bool:
    if client.status not in ("running", "connecting"):
        return True
    try:
        _identity(client.scheduler.address, min(timeout_s, 2.0))
    except Exception:
        return True
    return False


def _lost_cause(client, timeout_s: float) -> str | None:
    """Why the study cannot go on (the scheduler gone, no worker within ``timeout_s``), or
    None when a worker is there to take a resubmitted batch."""
    if _scheduler_gone(client, timeout_s):
        return "the Dask scheduler was lost"
    try:
        client.wait_for_workers(1, timeout=timeout_s)
    except Exception:
        if _scheduler_gone(client, timeout_s):
            return "the Dask scheduler was lost"
        return f"no Dask worker left (waited {timeout_s:g} s)"
    return None


def _collect(client, score, case, spec, n: int, seed: int, progress, timeout_s: float) -> Samples:
    """Run every batch, resubmitting those lost with their worker; the records so far."""
    from distributed import as_completed

    n_workers = max(1, len(client.scheduler_info().get("workers", {})))
    size = max(1, -(-n // (BATCHES_PER_WORKER * n_workers)))
    batches = [list(range(a, min(n, a + size))) for a in range(0, n, size)]
    out = Samples(asked=n)
    [case_f] = client.scatter([case], broadcast=True)
    tries: dict[int, int] = {}
    futures = {client.submit(_batch, score, case_f, spec, seed, b, pure=False): k
               for k, b in enumerate(batches)}  # fmt: skip
    pending = as_completed(list(futures))
    for fut in pending:
        k = futures[fut]
        try:
            recs = fut.result(timeout=None)
        except Exception as exc:  # a lost worker, the case lost with it, the scheduler gone
            cause = _lost_cause(client, timeout_s)
            if cause is None and tries.get(k, 0) < MAX_RESUBMITS:
                tries[k] = tries.get(k, 0) + 1
                out.resubmitted += 1
                [case_f] = client.scatter([case], broadcast=True)
                again = client.submit(_batch, score, case_f, spec, seed, batches[k], pure=False)
                futures[again] = k
                pending.add(again)
                continue
            out.lost = cause or f"batch of samples {batches[k][0]}… failed ({type(exc).__name__})"
            break
        out.extend(recs)
        if progress is not None:
            progress(len(out), n)
    out.sort(key=lambda r: r.sample)
    return out


def run_samples(
    score, case, spec, n: int, seed: int, scheduler=None, workers=None, progress=None,
    timeout_s=CONNECT_TIMEOUT_S,
) -> Samples:  # fmt: skip
    """Score samples 0 … n-1 on Dask with ``score(case, spec, seed, k)`` (the study's
    module-level scorer: this module knows nothing of what a sample is); the records, in
    sample order (a :class:`Samples`,
    a list). ``timeout_s``: how long to try to reach ``scheduler`` and to wait for a
    worker. A study cut short by a lost scheduler or lost workers keeps what was done and
    says why in ``Samples.lost``."""
    check_arguments(n, seed, workers, timeout_s)
    with _quiet_dask_logs():
        client, cluster = _client(scheduler, workers, timeout_s)
        try:
            return _collect(client, score, case, spec, n, seed, progress, timeout_s)
        finally:
            with contextlib.suppress(Exception):
                client.close(timeout=timeout_s)
            if cluster is not None:
                with contextlib.suppress(Exception):
                    cluster.close()


__all__ = [
    "CONNECT_TIMEOUT_S",
    "MAX_RESUBMITS",
    "MAX_STUDY_SAMPLES",
    "MAX_WORKERS",
    "Samples",
    "check_address",
    "check_arguments",
    "run_samples",
]
