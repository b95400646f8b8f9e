"""Several SLSQP runs in lockstep: their evaluations shared in one batch call per round.

scipy's SLSQP drives its own loop and asks for one point (and its difference stencil) at a
time, so the local runs of a multistart used to cost one batch call per point each. Here
every run is a thread; a thread that needs points not yet evaluated posts them and waits.
When every live run is waiting (or finished), the last one to arrive evaluates all posted
points in **one** batch call, fills the problem's cache, and wakes them all. Rounds happen
only while every run is blocked, so no run ever sees the cache change under it.

The runs' answers are those of running them one after the other: a run's iterates depend
only on the values of its own points, and a batch call gives every point the same bits
whatever else is in the batch (every column of
:func:`mdsel.model.cycle_moments.score_stacked` is computed row by row;
``tests/continuous/test_multistart.py`` checks the records against sequential runs). The
basin filter, which decides from the minima of earlier runs whether a start is run at all,
is replayed afterwards by :func:`mdsel.continuous.multistart.multistart` in run order; a
run it would have skipped was computed for nothing and is dropped. Threads are safe here
because scipy's SLSQP (the C port of scipy 1.16) keeps its state in a dict per call; with
an older scipy, multistart runs the starts one after the other.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Sequence


class Lockstep:
    """Round-based batching of the point requests of ``n`` runs (threads)."""

    def __init__(self, evaluate: Callable[[list], None], has: Callable[[object], bool], n: int):
        self.evaluate = evaluate  # evaluate(points): fills the cache (one batch call)
        self.has = has  # has(point): already in the cache
        self.cond = threading.Condition()
        self.live = n
        self.members: dict[int, int] = {}  # thread id -> run slot
        self.posted: dict[int, list] = {}  # run slot -> points waiting for the round
        self.nfev = [0] * n  # points evaluated for each run
        self.calls = 0
        self.round = 0
        self.error: BaseException | None = None

    def joined(self, slot: int) -> None:
        with self.cond:
            self.members[threading.get_ident()] = slot

    def serves(self) -> bool:
        """Whether the calling thread is one of the runs."""
        return threading.get_ident() in self.members

    def request(self, points: Sequence) -> None:
        """Wait until ``points`` are in the cache (evaluated in a shared round if not)."""
        with self.cond:
            if self.error is not None:
                raise self.error
            todo = [p for p in points if not self.has(p)]
            if not todo:
                return
            slot = self.members[threading.get_ident()]
            self.posted[slot] = todo
            r = self.round
            if len(self.posted) == self.live:
                self._run_round()
            else:
                while self.round == r:
                    self.cond.wait()
            if self.error is not None:
                raise self.error

    def left(self) -> None:
        """The calling run has finished: the others need not wait for it any more."""
        with self.cond:
            del self.members[threading.get_ident()]
            self.live -= 1
            if self.posted and len(self.posted) == self.live:
                self._run_round()

    def _run_round(self) -> None:
        """Evaluate every posted point in one call (lock held, every other run waiting)."""
        seen: set[bytes] = set()
        points = []
        for slot in sorted(self.posted):  # a fixed order: the runs' slot order
            for p in self.posted[slot]:
                key = p.tobytes()
                if key not in seen:
                    seen.add(key)
                    points.append(p)
                    self.nfev[slot] += 1
        try:
            self.evaluate(points)
            self.calls += 1
        except BaseException as exc:  # every waiting run raises it too
            self.error = exc
        self.posted.clear()
        self.round += 1
        self.cond.notify_all()


def run_in_lockstep(lock: Lockstep, jobs: Sequence[Callable[[], object]]) -> list:
    """Run ``jobs`` (one per slot of ``lock``) as threads; their results in order. An
    exception of a job (or of a shared round) is raised here once all have stopped."""
    results: list = [None] * len(jobs)
    errors: list[BaseException | None] = [None] * len(jobs)

    def work(slot: int) -> None:
        lock.joined(slot)
        try:
            results[slot] = jobs[slot]()
        except BaseException as exc:
            errors[slot] = exc
        finally:
            lock.left()

    threads = [
        threading.Thread(target=work, args=(k,), daemon=True, name=f"mdsel-run-{k}")
        for k in range(len(jobs))
    ]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for exc in errors:
        if exc is not None:
            raise exc
    return results


__all__ = ["Lockstep", "run_in_lockstep"]
