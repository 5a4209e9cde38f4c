"""Long calls: Ctrl-C within 0.5 s keeping what is done, progress, two threads, and no leak."""
import gc
import os
import signal
import sys
import threading
import time
import tracemalloc

import numpy as np

import skateproof
from conftest import without_seconds

GRID = "data/grids/paper-neighbourhood.toml"
SCEN = "data/scenarios/paper-section5.toml"


def interrupted_after(delay, call):
    """Sends SIGINT to this process `delay` s into `call`; returns (the Interrupted exception,
    seconds from the signal to the exception)."""
    sent = []

    def fire():
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(delay, fire)
    timer.start()
    try:
        call()
    except skateproof.Interrupted as e:
        return e, time.monotonic() - sent[0]
    finally:
        timer.cancel()
    raise AssertionError("the call finished before the interrupt")


def test_table_interrupt_keeps_the_rows_done():
    e, late = interrupted_after(1.0, lambda: skateproof.table(GRID, max_boxes=200_000,
                                                              threads=1))
    assert isinstance(e, KeyboardInterrupt)
    assert late < 0.5, late
    v = list(e.result["verdict"])
    assert "interrupted" in v and "certified" in v
    assert len(v) == 162
    done = e.result[e.result["verdict"] != "interrupted"]
    assert np.all(done["boxes"] > 0)


def test_simulate_interrupt_keeps_the_trajectory_so_far():
    e, late = interrupted_after(0.3, lambda: skateproof.simulate(SCEN))
    assert late < 0.5, late
    tr = e.result
    assert 0 < tr.t_final < 70 and tr.stats["stopped"]
    assert len(tr) > 0 and tr.t[-1] <= tr.t_final


def test_map_interrupt_keeps_a_paving():
    e, late = interrupted_after(0.5, lambda: skateproof.map(
        "data/slices/paper-neighbourhood.toml", threads=1))
    assert late < 0.5, late
    m = e.result
    assert len(m) > 0 and "undecided" in set(m["status"]) and m.info["cells_skipped"] > 0
    # still a paving: the cells' areas add up to the slice's
    x0, x1 = m.info["x_range"]
    y0, y1 = m.info["y_range"]
    area = np.sum((m["x_hi"] - m["x_lo"]) * (m["y_hi"] - m["y_lo"]))
    assert abs(area - (x1 - x0) * (y1 - y0)) < 1e-9 * (x1 - x0) * (y1 - y0)


def test_progress_is_called_on_the_callers_thread():
    seen = []
    me = threading.get_ident()
    skateproof.table("data/grids/small.toml",
                     progress=lambda d, t: seen.append((d, t, threading.get_ident())))
    assert seen and seen[-1][0] == seen[-1][1] and all(s[2] == me for s in seen)
    assert [s[0] for s in seen] == sorted(s[0] for s in seen)


def test_progress_that_raises_stops_the_call():
    def stop(done, total):
        raise ValueError("enough")
    try:
        skateproof.table(GRID, progress=stop)
    except ValueError as e:
        assert str(e) == "enough"
    else:
        raise AssertionError("the callback's exception was lost")


def test_two_threads_give_the_sequential_results():
    files = ["data/params/paper-section5.toml", "data/params/proven-regime.toml",
             "data/params/edge-regime.toml", "data/params/invalid/sign-change.toml"]
    seq = [without_seconds(skateproof.certify(f).to_dict()) for f in files]
    par = [None] * len(files)

    def work(i):
        par[i] = without_seconds(skateproof.certify(files[i]).to_dict())
    for _ in range(2):
        ts = [threading.Thread(target=work, args=(i,)) for i in range(len(files))]
        for t in ts:
            t.start()
        for t in ts:
            t.join()
        assert par == seq


def test_the_gil_is_released():
    # While certify runs on one thread, Python code runs on another.
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.001)
    t = threading.Thread(target=ticker)
    t.start()
    try:
        skateproof.table("data/grids/small.toml")
    finally:
        stop.set()
        t.join()
    assert len(ticks) > 20


def test_reference_counts_steady_over_ten_thousand_calls():
    state = {"t": 7.25, "x": [0.1, -0.2, 0.3, 0.4, 1.1, 0.05, -0.02], "g_r": [0.5, 0.1, 0.2],
             "alpha": [0.3, -1.0], "beta": 0.7, "eta_bar": 0.2, "eta_bar_dot": 0.01,
             "theta_bar": 0.25}
    bad = {"plant": {"m": "heavy"}}

    def calls():
        skateproof.control(SCEN, state)
        try:
            skateproof.certify(bad)
        except skateproof.InputError:
            pass
        skateproof._core.shortest(0.1)

    for _ in range(200):
        calls()
    gc.collect()
    refs = (sys.getrefcount(state), sys.getrefcount(bad), sys.getrefcount(SCEN))
    objects = len(gc.get_objects())
    tracemalloc.start()
    before = tracemalloc.take_snapshot()
    for _ in range(10_000):
        calls()
    gc.collect()
    after = tracemalloc.take_snapshot()
    tracemalloc.stop()
    assert (sys.getrefcount(state), sys.getrefcount(bad), sys.getrefcount(SCEN)) == refs
    assert abs(len(gc.get_objects()) - objects) < 100
    grown = sum(s.size_diff for s in after.compare_to(before, "filename"))
    assert grown < 200_000, grown


def test_montecarlo_interrupt_keeps_the_finished_runs_and_resumes(tmp_path):
    # The short campaign (runs of 6 s, about 0.25 s CPU each): 8 of them outlast the interrupt.
    camp, out = "checks/campaigns/short-proven.toml", str(tmp_path / "mc")
    sent = []

    def progress(done, total):
        if done >= 2 and not sent:
            sent.append(time.monotonic())
            os.kill(os.getpid(), signal.SIGINT)
    try:
        skateproof.montecarlo(camp, runs=8, out=out, progress=progress)
    except skateproof.Interrupted as e:
        late = time.monotonic() - sent[0]
        part = e.result
    else:
        raise AssertionError("the campaign finished before the interrupt")
    assert late < 0.5, late
    assert 2 <= len(part.runs) < 8 and part.exit_code == 3
    assert os.path.exists(os.path.join(out, "runs.rec"))
    whole = skateproof.montecarlo(camp, runs=8, out=out, resume=True)
    fresh = skateproof.montecarlo(camp, runs=8)
    assert whole.exit_code == fresh.exit_code == 0
    assert whole.summary == fresh.summary
    np.testing.assert_array_equal(whole.runs["observed"], fresh.runs["observed"])
