"""The study on Dask under faults (issue 23), on loopback only: schedulers and workers the
test starts (``dask scheduler`` / ``dask worker`` subprocesses, a worker-less
``LocalCluster``) and kills, and servers that answer nothing or junk."""

import contextlib
import json
import os
import signal
import socket
import struct
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

pytest.importorskip("distributed")

from mdsel.case import load_case
from mdsel.cli import main
from mdsel.exceptions import InputError
from mdsel.study.cluster import MAX_STUDY_SAMPLES, check_address, run_samples
from mdsel.study.uncertainty import nominal_spec, score_sample, summarise

ROOT = Path(__file__).resolve().parents[2]
IMA = ROOT / "cases" / "ima.yaml"
DASK = Path(sys.executable).parent / "dask"


@pytest.fixture(scope="module")
def ima():
    return load_case(IMA).machine_problem()


@pytest.fixture(scope="module")
def spec(ima):
    return nominal_spec(ima, top=2)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def _server(answer: bytes | None):
    """A loopback listener that accepts and then says nothing (``None``) or ``answer``."""
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    s.listen(8)
    conns = []

    def serve():
        with contextlib.suppress(OSError):
            while True:
                c, _ = s.accept()
                conns.append(c)
                if answer is not None:
                    c.sendall(answer)

    threading.Thread(target=serve, daemon=True).start()
    try:
        yield f"tcp://127.0.0.1:{s.getsockname()[1]}"
    finally:
        s.close()
        for c in conns:
            c.close()


@pytest.mark.parametrize(
    ("text", "why"),
    [
        ("garbage:::", "not a host name"),
        ("foo://x", "unknown scheme 'foo'"),
        ("tcp://", "not a host name"),
        ("tcp://127.0.0.1:0", "port 0 is outside"),
        ("tcp://127.0.0.1:99999", "port 99999 is outside"),
        ("", "not a scheduler address"),
    ],
)
def test_a_bad_scheduler_address_is_a_usage_error(text, why, capsys):
    with pytest.raises(ValueError, match=why):
        check_address(text)
    with pytest.raises(SystemExit) as exc:
        main(["machine", str(IMA), "--uncertainty", "1", "--scheduler", text])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "argument --scheduler" in err and why in err and "Traceback" not in err


def test_good_addresses_are_kept():
    assert check_address("127.0.0.1:8786") == "tcp://127.0.0.1:8786"
    assert check_address("tls://sched.example.org:8786") == "tls://sched.example.org:8786"
    assert check_address("tcp://[::1]:8786") == "tcp://[::1]:8786"


@pytest.mark.parametrize(
    "argv",
    [
        ["--uncertainty", "0"],
        ["--uncertainty", str(MAX_STUDY_SAMPLES + 1)],
        ["--uncertainty", "1000000000"],
        ["--uncertainty", "1", "--seed", "-1"],
        ["--uncertainty", "1", "--seed", str(2**32)],
        ["--uncertainty", "1", "--workers", "-1"],
        ["--uncertainty", "1", "--workers", "0"],
        ["--uncertainty", "1", "--connect-timeout", "0"],
        ["--uncertainty", "1", "--connect-timeout", "nan"],
        ["--scheduler", "tcp://127.0.0.1:8786"],  # without --uncertainty: nothing to run
        ["--workers", "2"],
        ["--uncertainty", "1", "--scheduler", "tcp://127.0.0.1:8786", "--workers", "2"],
    ],
)
def test_study_options_are_checked_before_any_work(argv, capsys):
    t0 = time.monotonic()
    with pytest.raises(SystemExit) as exc:
        main(["machine", str(IMA), *argv])
    assert exc.value.code == 2
    assert time.monotonic() - t0 < 5
    err = capsys.readouterr().err
    assert "mdsel machine: error:" in err and "Traceback" not in err


def test_the_api_checks_its_arguments_too(ima, spec):
    for kw, name in (({"n": 10**9}, "n"), ({"seed": -1}, "seed"), ({"workers": -1}, "workers")):
        args = {"n": 1, "seed": 0, "workers": None} | kw
        with pytest.raises(InputError, match=f"^{name} must be an integer"):
            run_samples(score_sample, ima, spec, args["n"], args["seed"], workers=args["workers"])


def test_a_silent_listener_times_out_with_the_option(ima, spec):
    with _server(None) as addr:
        t0 = time.monotonic()
        with pytest.raises(InputError, match=r"did not answer within 1 s \(--connect-timeout\)"):
            run_samples(score_sample, ima, spec, 1, 0, scheduler=addr, timeout_s=1)
        assert time.monotonic() - t0 < 10


def test_a_server_answering_junk_is_one_clear_error(ima, spec):
    # a frame header announcing 3 EiB: decoding it is a MemoryError inside distributed
    with _server(struct.pack("<Q", 3 * 2**60) + bytes(64)) as addr:
        with pytest.raises(InputError, match="does not answer as a Dask scheduler"):
            run_samples(score_sample, ima, spec, 1, 0, scheduler=addr, timeout_s=2)


def test_a_closed_port_is_no_scheduler(ima, spec):
    with pytest.raises(InputError, match="no Dask scheduler"):
        run_samples(
            score_sample, ima, spec, 1, 0, scheduler=f"tcp://127.0.0.1:{_free_port()}", timeout_s=1
        )


def test_a_scheduler_without_workers_is_refused_in_bounded_time(ima, spec):
    from distributed import LocalCluster

    with LocalCluster(
        n_workers=0, processes=False, protocol="tcp", host="127.0.0.1",
        dashboard_address="127.0.0.1:0",
    ) as cluster:  # fmt: skip
        t0 = time.monotonic()
        with pytest.raises(InputError, match="has no worker"):
            run_samples(
                score_sample, ima, spec, 1, 0, scheduler=cluster.scheduler_address, timeout_s=2
            )
        assert time.monotonic() - t0 < 15


class Dask:
    """A ``dask scheduler`` and ``n`` ``dask worker`` processes on 127.0.0.1."""

    def __init__(self, tmp_path: Path, n: int):
        if not DASK.exists():
            pytest.skip("the dask command is not installed")
        port = _free_port()
        self.address = f"tcp://127.0.0.1:{port}"
        self.env = os.environ | {"PYTHONPATH": str(ROOT)}
        self.log = open(tmp_path / "dask.log", "w")
        self.scheduler = self._start(
            ["scheduler", "--host", "127.0.0.1", "--port", str(port),
             "--dashboard-address", ":0", "--no-show"]
        )  # fmt: skip
        time.sleep(2)
        self.workers = [
            self._start(["worker", self.address, "--nthreads", "1", "--nworkers", "1",
                         "--no-dashboard", "--no-nanny"])
            for _ in range(n)
        ]  # fmt: skip
        from distributed import Client

        with Client(self.address, timeout="30s") as c:
            c.wait_for_workers(n, timeout=60)

    def _start(self, argv):
        return subprocess.Popen([str(DASK), *argv], env=self.env, stdout=self.log, stderr=self.log)

    def stop(self):
        for p in [*self.workers, self.scheduler]:
            if p.poll() is None:
                p.kill()
            p.wait(timeout=30)
        self.log.close()


@pytest.fixture
def dask_of(tmp_path):
    started = []

    def start(n):
        d = Dask(tmp_path, n)
        started.append(d)
        return d

    yield start
    for d in started:
        d.stop()


N = 6


def test_a_lost_worker_s_samples_are_resubmitted(ima, spec, dask_of):
    d = dask_of(2)
    killed = []

    def progress(done, total):
        if not killed:  # the first batch is back: kill one worker while others run
            d.workers[0].kill()
            killed.append(done)

    samples = run_samples(
        score_sample, ima, spec, N, 5, scheduler=d.address, progress=progress, timeout_s=20
    )
    assert killed and not samples.partial
    assert [s.sample for s in samples] == list(range(N))
    expected = [score_sample(ima, spec, 5, k) for k in range(N)]
    assert summarise(spec, samples, 5) == summarise(spec, expected, 5)


def test_losing_every_worker_keeps_the_samples_done(ima, spec, dask_of):
    d = dask_of(1)

    def progress(done, total):
        d.workers[0].kill()

    t0 = time.monotonic()
    samples = run_samples(
        score_sample, ima, spec, N, 5, scheduler=d.address, progress=progress, timeout_s=3
    )
    assert time.monotonic() - t0 < 60
    assert samples.partial and "no Dask worker left" in samples.lost
    assert 1 <= len(samples) < N and samples.asked == N


def test_a_lost_scheduler_leaves_one_line_and_a_partial_out_bundle(
    dask_of, tmp_path, capsys, monkeypatch
):
    d = dask_of(1)
    import mdsel.commands.machine as machine_cmd

    def make_progress(enabled, label="stage 2", **kw):
        def progress(done, total):
            if label == "uncertainty" and d.scheduler.poll() is None:
                d.scheduler.kill()
                killed.append(time.monotonic())

        return progress

    monkeypatch.setattr(machine_cmd, "make_progress", make_progress)
    monkeypatch.delenv("MDSEL_DEBUG", raising=False)
    out = tmp_path / "bundle"
    argv = ["machine", str(IMA), "--top", "2", "--uncertainty", str(N), "--scheduler",
            d.address, "--connect-timeout", "3", "--out", str(out)]  # fmt: skip
    killed: list[float] = []
    code = main(argv)
    assert killed and time.monotonic() - killed[0] < 60  # the rest written in bounded time
    err = capsys.readouterr().err
    assert code == 7, err
    lines = err.splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    assert lines[0].startswith("mdsel: error: uncertainty: partial study, ")
    assert f"of {N} samples done: the Dask scheduler was lost" in lines[0]
    u = json.loads((out / "machine.json").read_text())["uncertainty"]
    assert u["partial"]["asked"] == N and 1 <= u["partial"]["done"] < N
    assert u["samples"] == u["partial"]["done"]


def test_sigterm_during_the_study_says_terminated(tmp_path):
    env = os.environ | {"PYTHONPATH": str(ROOT)}
    env.pop("MDSEL_DEBUG", None)
    p = subprocess.Popen(
        [sys.executable, "-m", "mdsel.cli", "machine", str(IMA), "--top", "2",
         "--uncertainty", "200", "--workers", "1", "--json"],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        preexec_fn=lambda: signal.signal(signal.SIGTERM, signal.SIG_DFL),
    )  # fmt: skip
    time.sleep(25)  # the machine solved, the study under way (200 samples take minutes)
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 143, err
    assert err.strip().splitlines()[-1] == "mdsel: terminated", err
    assert "Traceback" not in err
