# SPDX-License-Identifier: GPL-3.0-or-later
"""sweep(..., executor=E): the grid in chunks on other processes — a ProcessPoolExecutor and a
Dask LocalCluster with 2 workers (Debian's python3-distributed) — gives the local sweep's table,
row for row, in every column but sim_seconds (a wall time)."""
import concurrent.futures
import pickle

import numpy as np
import pytest

import posturelab

VARY = {"/controller/kp": "1:8:3", "/simulation/integrator": ["euler", "semi-implicit-euler"]}


def assert_same_table(table, local):
    assert isinstance(table, posturelab.SweepTable)
    assert list(table) == list(local)
    for name in local:
        if name == "sim_seconds":
            continue
        assert table[name].dtype == local[name].dtype, name
        equal_nan = local[name].dtype.kind == "f"
        assert np.array_equal(table[name], local[name], equal_nan=equal_nan), name


@pytest.fixture(scope="module")
def scene(scenes_dir):
    return posturelab.load_scene(scenes_dir / "paper.json")


@pytest.fixture(scope="module")
def local(scene):
    table = posturelab.sweep(scene, VARY, controller="all", jobs=1)
    assert len(table["run"]) == 3 * 2 * 4
    assert "diverged" in table["status"].tolist() and "ok" in table["status"].tolist()
    return table


@pytest.mark.parametrize("chunks", [None, 1, 5, 24])
def test_process_pool_sweep_equals_the_local_one(scene, local, chunks):
    with concurrent.futures.ProcessPoolExecutor(2) as pool:
        table = posturelab.sweep(scene, VARY, controller="all", executor=pool, chunks=chunks)
    assert_same_table(table, local)
    assert table["run"].tolist() == list(range(24))


def test_dask_local_cluster_sweep_equals_the_local_one(scene, local):
    import distributed  # Debian's python3-distributed (packaging/install-deps.sh)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        assert_same_table(posturelab.sweep(scene, VARY, controller="all", executor=client, chunks=6), local)
        assert_same_table(posturelab.sweep(scene, VARY, controller="all", executor=client.get_executor()), local)


class RecordingExecutor:
    """Runs each task at submit, in this process, and keeps what it was sent."""

    def __init__(self, fail_at=None):
        self.sent = []
        self.cancelled = 0
        self.fail_at = fail_at

    def submit(self, fn, *args):
        self.sent.append(pickle.loads(pickle.dumps(args)))  # what crosses to a worker
        future = concurrent.futures.Future()
        future.cancel = self._count_cancel
        if len(self.sent) == self.fail_at:
            future.set_exception(RuntimeError("worker lost"))
        else:
            future.set_result(fn(*args))
        return future

    def _count_cancel(self):
        self.cancelled += 1
        return False


def test_chunks_are_shards_of_the_grid_and_progress_counts_runs(scene, local):
    executor = RecordingExecutor()
    calls = []
    table = posturelab.sweep(scene, VARY, controller="all", executor=executor, chunks=5,
                             progress=lambda done, total: calls.append((done, total)))
    assert_same_table(table, local)
    assert [args[-1] for args in executor.sent] == ["1/5", "2/5", "3/5", "4/5", "5/5"]
    assert all(args[0] == scene for args in executor.sent)
    assert [args[-2] for args in executor.sent] == [1] * 5  # one thread per task by default
    assert calls == [(5, 24), (10, 24), (15, 24), (20, 24), (24, 24)]


def test_bad_grids_are_refused_before_anything_is_sent(scene):
    executor = RecordingExecutor()
    with pytest.raises(ValueError, match="/controller/kpp: not a key"):
        posturelab.sweep(scene, {"/controller/kpp": "1:2:2"}, executor=executor)
    with pytest.raises(ValueError, match=r"/simulation/dt = -0.1\): /simulation/dt: "):
        posturelab.sweep(scene, {"/simulation/dt": [0.005, -0.1]}, executor=executor)
    with pytest.raises(ValueError, match=r"chunks: must be an integer in 1 … 2 \(the runs\), got 3"):
        posturelab.sweep(scene, {"/controller/kp": "1:2:2"}, executor=executor, chunks=3)
    with pytest.raises(ValueError, match="chunks: .* got 0"):
        posturelab.sweep(scene, {"/controller/kp": "1:2:2"}, executor=executor, chunks=0)
    with pytest.raises(ValueError, match="shard: give either shard or executor"):
        posturelab.sweep(scene, {"/controller/kp": "1:2:2"}, executor=executor, shard="1/2")
    assert executor.sent == []


def test_a_failed_chunk_is_raised_and_the_rest_cancelled(scene):
    executor = RecordingExecutor(fail_at=2)
    with pytest.raises(RuntimeError, match="worker lost"):
        posturelab.sweep(scene, VARY, controller="all", executor=executor, chunks=4)
    assert executor.cancelled == 4


def test_a_generator_of_values_is_read_once(scene):
    executor = RecordingExecutor()
    table = posturelab.sweep(scene, {"/controller/kp": (k for k in [2.0, 4.0])}, executor=executor, chunks=2)
    assert table["/controller/kp"].tolist() == [2.0, 4.0]


def test_a_sweep_table_pickles(local):
    again = pickle.loads(pickle.dumps(local))
    assert_same_table(again, local)
