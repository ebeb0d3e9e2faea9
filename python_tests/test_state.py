"""FMU state: save / restore (bitwise), serialization into another instance, and a restart
with simulate_fmu(fmu_state=bytes)."""

import numpy as np
from fmpy import simulate_fmu

from conftest import Slave, probes

OUT = probes("pressure") + probes("impulse") + probes("peak_pressure") + probes("arrival_time") + probes("positive_duration") + ["total_energy"]
H = 5e-6


def stepped(s, vr, k0, k1):
    for k in range(k0, k1):
        s.doStep(k * H, H)
    return s.getReal([vr[n] for n in OUT])


def start(fmu, md, vr, name):
    s = Slave(fmu, md, name)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s


def test_save_restore_and_serialize_into_another_instance(fmu, md, vr):
    a = start(fmu, md, vr, "a")
    stepped(a, vr, 0, 10)
    st = a.getFMUstate()
    end = stepped(a, vr, 10, 20)
    a.setFMUstate(st)
    assert stepped(a, vr, 10, 20) == end, "restore gives the same bits"
    data = a.serializeFMUstate(st)
    print(f"serialized state: {len(data)} bytes")
    b = Slave(fmu, md, "b")  # never initialised: the state carries everything
    st_b = b.deSerializeFMUstate(data)
    b.setFMUstate(st_b)
    assert stepped(b, vr, 10, 20) == end, "serialized into another instance"
    for s, x in ((a, st), (b, st_b)):
        s.freeFMUstate(x)
        s.terminate()
        s.freeInstance()


def test_simulate_fmu_restarts_from_a_serialized_state(fmu, md, vr):
    a = start(fmu, md, vr, "saver")
    stepped(a, vr, 0, 20)
    st = a.getFMUstate()
    data = a.serializeFMUstate(st)
    a.freeFMUstate(st)
    a.terminate()
    a.freeInstance()
    t1, t2 = 20 * H, 40 * H
    full = simulate_fmu(fmu, stop_time=t2, output_interval=H, output=OUT)
    rest = simulate_fmu(fmu, fmu_state=data, start_time=t1, stop_time=t2, output_interval=H, output=OUT)
    assert rest["time"][0] == t1
    i = np.searchsorted(full["time"], t1 - 1e-12)
    for n in OUT:
        # The restart's communication grid is t1 + m h instead of (20 + m) h: the same up to
        # round-off in the step ends, hence a tolerance instead of bit equality.
        np.testing.assert_allclose(rest[n], full[n][i:], rtol=1e-9, atol=1e-9, err_msg=n)
