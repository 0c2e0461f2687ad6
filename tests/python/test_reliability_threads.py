"""A ServoSimulation shared by threads: a second concurrent run or read is refused, never a crash.

``ServoSimulation.run`` releases the GIL; two threads running one object wrote the same history
(heap corruption). The object is claimed by the thread that runs it: another thread's ``run``,
``step`` or reads raise RuntimeError while it runs, and the run itself ends as it would alone.
"""

import threading

import numpy as np
import pytest
import visualservo as vs
from visualservo import paper

TETRA = vs.targets.tetrahedron(0.1)


def long_task():
    """A slow approach (small gain): thousands of steps, time for another thread to meet it."""
    cTo = vs.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3])
    cdTo = vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1])
    options = dict(camera=paper.monocular_camera(), gain=0.02, dt=0.04, max_time=4000.0)
    return cTo, cdTo, options


def run_in_thread(sim):
    out = {}

    def target():
        try:
            out["result"] = sim.run()
        except BaseException as error:  # reported to the main thread
            out["error"] = error

    thread = threading.Thread(target=target)
    thread.start()
    return thread, out


@pytest.mark.parametrize("intrusion", ["run", "step", "result", "cTo", "status"])
def test_a_second_thread_is_refused_while_one_runs(intrusion):
    cTo, cdTo, options = long_task()
    sim = vs.ServoSimulation("ibvs", TETRA, cTo, cdTo, **options)
    thread, out = run_in_thread(sim)
    refused = None
    while thread.is_alive() and refused is None:
        try:
            if intrusion in ("run", "step"):
                getattr(sim, intrusion)()
            else:
                getattr(sim, intrusion)
        except RuntimeError as error:
            refused = error
    thread.join()
    assert refused is not None, "the run ended before another thread could meet it"
    assert "another thread" in str(refused)
    assert "error" not in out, out.get("error")
    # The run is the one a lone thread gives.
    alone = vs.simulate("ibvs", TETRA, cTo, cdTo, **options)
    assert out["result"].status == alone.status
    assert out["result"].samples == alone.samples
    np.testing.assert_allclose(out["result"].cTo, alone.cTo, rtol=0, atol=1e-12)
    # Once the run returned the object is free again.
    assert sim.status == alone.status
    assert "ServoSimulation(" in repr(sim)


def test_two_threads_racing_to_run_give_one_run_and_one_clear_error():
    cTo, cdTo, options = long_task()
    for _ in range(3):
        sim = vs.ServoSimulation("ibvs", TETRA, cTo, cdTo, **options)
        barrier = threading.Barrier(2)
        outs = [{}, {}]

        def target(k, sim=sim, barrier=barrier, outs=outs):
            barrier.wait()
            try:
                outs[k]["result"] = sim.run()
            except RuntimeError as error:
                outs[k]["error"] = error

        threads = [threading.Thread(target=target, args=(k,)) for k in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        results = [o["result"] for o in outs if "result" in o]
        errors = [o["error"] for o in outs if "error" in o]
        # Either the second caller was refused, or it came after the end (nothing left to run).
        assert len(results) + len(errors) == 2 and results
        assert all("another thread" in str(e) for e in errors)
        assert all(r.samples == results[0].samples for r in results)
        assert results[0].status in ("converged", "max_time")


def test_distinct_simulations_run_in_parallel():
    cTo, cdTo, options = long_task()
    options["max_time"] = 40.0
    sims = [vs.ServoSimulation("ibvs", TETRA, cTo, cdTo, **options) for _ in range(2)]
    pairs = [run_in_thread(s) for s in sims]
    for thread, _ in pairs:
        thread.join()
    a, b = (out["result"] for _, out in pairs)
    np.testing.assert_array_equal(a.cTo, b.cTo)
