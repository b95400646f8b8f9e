"""The study on Dask (mdsel/study/cluster.py): a local cluster and a separately started
scheduler with its own worker process give the same answer as the samples run in process."""

import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("distributed")

from mdsel.case import load_case
from mdsel.study.cluster import run_samples
from mdsel.study.uncertainty import nominal_spec, score_sample, summarise

ROOT = Path(__file__).resolve().parents[2]
N = 3


@pytest.fixture(scope="module")
def ima():
    return load_case(ROOT / "cases" / "ima.yaml").machine_problem()


@pytest.fixture(scope="module")
def spec(ima):
    return nominal_spec(ima, top=2)


@pytest.fixture(scope="module")
def in_process(ima, spec):
    return summarise(spec, [score_sample(ima, spec, 5, k) for k in range(N)], 5)


def test_local_cluster_gives_the_in_process_answer(ima, spec, in_process):
    seen = []
    samples = run_samples(
        score_sample, ima, spec, N, 5, workers=2, progress=lambda d, t: seen.append((d, t))
    )
    assert [s.sample for s in samples] == list(range(N))
    assert summarise(spec, samples, 5) == in_process
    assert seen[-1] == (N, N)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_a_separately_started_scheduler_and_worker(ima, spec, in_process, tmp_path):
    dask = Path(sys.executable).parent / "dask"
    if not dask.exists():
        pytest.skip("the dask command is not installed")
    port = _free_port()
    addr = f"tcp://127.0.0.1:{port}"
    env = os.environ | {"PYTHONPATH": str(ROOT)}
    log = open(tmp_path / "dask.log", "w")
    sched = subprocess.Popen(
        [str(dask), "scheduler", "--host", "127.0.0.1", "--port", str(port),
         "--dashboard-address", ":0", "--no-show"], env=env, stdout=log, stderr=log,
    )  # fmt: skip
    worker = None
    try:
        time.sleep(2)
        worker = subprocess.Popen(
            [str(dask), "worker", addr, "--nthreads", "1", "--nworkers", "1", "--no-dashboard"],
            env=env, stdout=log, stderr=log,
        )  # fmt: skip
        from distributed import Client

        with Client(addr, timeout="30s") as c:
            c.wait_for_workers(1, timeout=60)
        samples = run_samples(score_sample, ima, spec, N, 5, scheduler=addr)
        assert summarise(spec, samples, 5) == in_process
    finally:
        for p in (worker, sched):
            if p is not None:
                p.terminate()
                p.wait(timeout=30)
        log.close()


def test_no_scheduler_there_is_one_clear_input_error(ima, spec):
    from mdsel.exceptions import InputError

    with pytest.raises(InputError, match="no Dask scheduler"):
        run_samples(
            score_sample, ima, spec, 1, 0, scheduler=f"tcp://127.0.0.1:{_free_port()}", timeout_s=2
        )


def test_machine_command_with_uncertainty_prints_one_json_object(capsys):
    import json

    from mdsel.cli import main

    argv = ["machine", str(ROOT / "cases" / "ima.yaml"), "--uncertainty", "2", "--seed", "3",
            "--workers", "1", "--top", "2", "--json"]  # fmt: skip
    assert main(argv) == 0
    out = capsys.readouterr().out
    u = json.loads(out)["uncertainty"]  # stdout is JSON only: no solver banner, no bar
    assert u["samples"] == 2 and u["seed"] == 3 and len(u["shortlist"]) == 2
    assert set(u["fewest_units"]) >= {"p_feasible", "p_best", "energy_J", "resolved_count"}
    assert "pstar_M0" in u["drawn_rules"]  # the P* law behind R (drawn by its law name)
