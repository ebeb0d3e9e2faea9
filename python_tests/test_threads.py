"""Determinism, many instances on many threads, and no leaked threads over load/unload
cycles (fmpy dlcloses the library after each run)."""

import os
import threading

from fmpy import simulate_fmu

from conftest import Slave, probes

OUT = probes("pressure") + probes("arrival_time") + ["total_energy", "step_count"]


def tasks():
    return len(os.listdir("/proc/self/task"))


def test_two_runs_are_byte_identical(fmu):
    a = simulate_fmu(fmu, stop_time=1e-4, output_interval=5e-6, output=OUT)
    b = simulate_fmu(fmu, stop_time=1e-4, output_interval=5e-6, output=OUT)
    assert a.tobytes() == b.tobytes()


def test_outputs_do_not_depend_on_the_thread_count(fmu):
    a = simulate_fmu(fmu, stop_time=1e-4, output_interval=1e-5, output=OUT, start_values={"threads": 1})
    b = simulate_fmu(fmu, stop_time=1e-4, output_interval=1e-5, output=OUT, start_values={"threads": 2})
    assert a.tobytes() == b.tobytes()


def run_slave(fmu, md, vr, particles, out, i):
    s = Slave(fmu, md, f"t{i}")
    s.setInteger([vr["particles"]], [particles])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    for k in range(20):
        s.doStep(k * 5e-6, 5e-6)
    out[i] = s.getReal([vr[n] for n in OUT if n != "step_count"])
    s.terminate()
    s.freeInstance()


def test_eight_instances_on_eight_threads_equal_sequential_runs(fmu, md, vr):
    n = [100 + 20 * i for i in range(8)]
    seq = [None] * 8
    for i in range(8):
        run_slave(fmu, md, vr, n[i], seq, i)
    par = [None] * 8
    ts = [threading.Thread(target=run_slave, args=(fmu, md, vr, n[i], par, i)) for i in range(8)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert par == seq
    assert len({tuple(x) for x in seq}) == 8, "different resolutions give different results"


def test_twenty_load_unload_cycles_leak_no_threads(fmu):
    simulate_fmu(fmu, stop_time=1e-5, output_interval=5e-6, start_values={"threads": 3})
    before = tasks()
    for _ in range(20):
        simulate_fmu(fmu, stop_time=1e-5, output_interval=5e-6, start_values={"threads": 3})
    after = tasks()
    print(f"threads before {before}, after 20 runs with 3 pool threads each: {after}")
    assert after == before
