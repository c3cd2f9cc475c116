# Copyright (c) 2026 The Developable_approximation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The GIL is released while the C++ code runs (another Python thread keeps running); calls from
# several Python threads at once give the results of sequential calls; the callback sees every
# iteration (numbered from 1, as the C++ visitor's Developable_approximation_iteration::iteration,
# "the number of iterations done so far"), stops the run when it returns False, and an exception
# raised in it comes out of developable_approximation().

import threading
import time

import numpy as np
import pytest

import developable
from conftest import assert_unchanged, copies, icosphere


def stamps_during(call):
    """Runs call() in a thread while this thread records time.perf_counter() stamps; returns the
    call's result, its start and end times and the stamps."""
    out = {}

    def worker():
        out["t0"] = time.perf_counter()
        out["result"] = call()
        out["t1"] = time.perf_counter()

    stamps = []
    thread = threading.Thread(target=worker)
    thread.start()
    while thread.is_alive():
        stamps.append(time.perf_counter())
        time.sleep(0.001)
    thread.join()
    return out["result"], out["t0"], out["t1"], np.array(stamps)


def test_the_gil_is_released_during_the_approximation():
    V, F = icosphere(5, bumps=0.2)  # 20480 faces
    # About a second of work on one core (0.1 s per iteration).
    (V_new, result), t0, t1, stamps = stamps_during(lambda: developable.developable_approximation(
        V, F, number_of_iterations=8, convergence_threshold=0, number_of_threads=1))
    duration = t1 - t0
    assert result.number_of_iterations == 8
    assert duration > 0.3, "the call was too short (%.2f s) for the test to mean anything" % duration
    middle = stamps[(stamps > t0 + 0.1 * duration) & (stamps < t1 - 0.1 * duration)]
    # A held GIL lets no stamp in (the call never gives it up); a released one lets one in every
    # millisecond or so. Ask for a tenth of that, and no gap of more than a fifth of the call.
    assert len(middle) > 0.1 * (0.8 * duration) / 0.001, \
        "%d stamps in the middle %.2f s of the call: the GIL is held" % (len(middle), 0.8 * duration)
    inside = np.concatenate([[t0 + 0.1 * duration], middle, [t1 - 0.1 * duration]])
    assert np.diff(inside).max() < 0.2 * duration


def test_the_gil_is_released_during_the_merging(cgal_mesh):
    V, F = cgal_mesh("elephant.off")
    V1, _ = developable.developable_approximation(V, F, number_of_iterations=30)
    seg = developable.segment_developable_patches(V1, F)
    (_, merged, _), t0, t1, stamps = stamps_during(lambda: developable.merge_developable_patches(
        V1, F, seg.face_patch, reference_points=V, number_of_iterations=5,
        target_number_of_patches=seg.report.number_of_patches - 15))
    duration = t1 - t0
    assert merged.report.number_of_patches < seg.report.number_of_patches
    middle = stamps[(stamps > t0 + 0.1 * duration) & (stamps < t1 - 0.1 * duration)]
    if duration < 0.2:
        pytest.skip("the merging took %.2f s only" % duration)
    assert len(middle) > 0.1 * (0.8 * duration) / 0.001


def test_concurrent_calls_from_python_threads_give_the_sequential_results():
    # Meshes of more than 64 vertices: the default solver orders them by METIS's nested dissection.
    meshes = [icosphere(3, bumps=b) for b in (0.1, 0.2, 0.3, 0.25)]
    keywords = dict(number_of_iterations=5)
    expected = [developable.developable_approximation(V, F, **keywords)[0] for V, F in meshes]
    expected_defects = [developable.angle_defects(V, F)[0] for V, F in meshes]
    for _ in range(3):  # the threads overlap differently each time
        got, defects, errors = [None] * 4, [None] * 4, []

        def work(i):
            try:
                got[i] = developable.developable_approximation(*meshes[i], **keywords)[0]
                defects[i] = developable.angle_defects(*meshes[i])[0]
            except Exception as e:  # pragma: no cover - reported below
                errors.append(e)

        threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        assert not errors
        for i in range(4):
            assert np.array_equal(defects[i], expected_defects[i])
            assert np.array_equal(got[i], expected[i]), \
                "mesh %d run in a thread beside others differs from its run alone by up to %g" % (
                    i, np.abs(got[i] - expected[i]).max())


# ---------------------------------------------------------------------------------------------
# The callback.

def test_callback_sees_every_iteration():
    V, F = icosphere(3, bumps=0.2)
    seen = []
    V_new, result = developable.developable_approximation(V, F, number_of_iterations=25, callback=seen.append)
    assert result.status == "SUCCESS" and not result.stopped_by_visitor
    assert len(seen) == result.number_of_iterations > 0
    assert [it.iteration for it in seen] == list(range(1, result.number_of_iterations + 1))
    for k, it in enumerate(seen):
        assert type(it).__name__ == "Developable_approximation_iteration"
        assert it.cone_angle == pytest.approx(max(25 * 0.95 ** k, 2.5), rel=1e-12)
        assert it.max_displacement >= 0 and it.vertices_at_deviation_bound == 0
        assert it.mean_neighborhood_size >= 1
        for name in ("neighborhood_seconds", "normal_fit_seconds", "local_step_seconds", "global_step_seconds"):
            assert getattr(it, name) >= 0
        assert it.local_step_seconds == pytest.approx(it.neighborhood_seconds + it.normal_fit_seconds, rel=1e-6,
                                                      abs=1e-6)
    assert seen[-1].max_displacement == result.max_displacement
    assert seen[-1].cone_angle == result.final_cone_angle
    # A callback that returns None (or True) changes nothing.
    V_plain, plain = developable.developable_approximation(V, F, number_of_iterations=25)
    assert np.array_equal(V_new, V_plain) and plain.number_of_iterations == result.number_of_iterations
    V_true, _ = developable.developable_approximation(V, F, number_of_iterations=25, callback=lambda it: True)
    assert np.array_equal(V_true, V_plain)
    # With a deviation bound, the iterations report the vertices it holds.
    held = []
    developable.developable_approximation(V, F, number_of_iterations=10, maximum_deviation=0.005,
                                          callback=lambda it: held.append(it.vertices_at_deviation_bound))
    assert max(held) > 0


def test_callback_returning_false_stops_the_run():
    V, F = icosphere(3, bumps=0.2)
    k = 6
    calls = []

    def stop_at_k(it):
        calls.append(it.iteration)
        return it.iteration < k  # False after iteration k

    arrays = copies(V, F)
    V_stopped, stopped = developable.developable_approximation(V, F, callback=stop_at_k)
    assert_unchanged(arrays, [V, F])
    assert stopped.status == "SUCCESS"
    assert stopped.stopped_by_visitor and not stopped.converged
    assert calls == list(range(1, k + 1))
    assert stopped.number_of_iterations == k
    # The mesh of that iteration: as a run of k iterations (the cone angles depend on the
    # iteration only, not on number_of_iterations).
    V_k, r_k = developable.developable_approximation(V, F, number_of_iterations=k)
    assert not r_k.stopped_by_visitor
    assert np.array_equal(V_stopped, V_k)
    assert not np.array_equal(V_stopped, V)
    # Any false value stops it too.
    _, zero = developable.developable_approximation(V, F, callback=lambda it: 0)
    assert zero.stopped_by_visitor and zero.number_of_iterations == 1


def test_exception_in_the_callback_propagates():
    V, F = icosphere(2, bumps=0.2)
    calls = []

    class Stop(Exception):
        pass

    def boom(it):
        calls.append(it.iteration)
        if it.iteration == 3:
            raise Stop("raised at iteration 3")

    arrays = copies(V, F)
    with pytest.raises(Stop, match="raised at iteration 3"):
        developable.developable_approximation(V, F, number_of_iterations=20, callback=boom)
    assert calls == [1, 2, 3]
    assert_unchanged(arrays, [V, F])
    # The module is fine afterwards.
    _, r = developable.developable_approximation(V, F, number_of_iterations=2)
    assert r.status == "SUCCESS"
    # A callback of the wrong signature raises TypeError from Python.
    with pytest.raises(TypeError):
        developable.developable_approximation(V, F, number_of_iterations=2, callback=lambda: None)


def test_callback_may_call_the_module_and_keep_the_iterations():
    V, F = icosphere(2, bumps=0.2)
    inner = []
    kept = []

    def callback(it):
        kept.append(it)  # the objects stay valid after the run
        inner.append(developable.angle_defect_statistics(V, F).number_of_interior_vertices)

    developable.developable_approximation(V, F, number_of_iterations=4, callback=callback)
    assert inner == [len(V)] * 4
    assert [it.iteration for it in kept] == [1, 2, 3, 4]
    assert "Developable_approximation_iteration" in repr(kept[0])
    assert kept[0].as_dict()["iteration"] == 1
