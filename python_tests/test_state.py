"""FMU state: save / restore (bitwise), serialization into another instance and into another
process, and a restart with simulate_fmu(fmu_state=bytes)."""

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import ROOT, Slave, probes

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


CHILD = r"""
import json, sys
sys.path.insert(0, sys.argv[1])
from fmpy import read_model_description
from conftest import Slave
fmu, state_file, k0, k1, h = sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5]), float(sys.argv[6])
names = json.loads(sys.argv[7])
md = read_model_description(fmu)
vr = {v.name: v.valueReference for v in md.modelVariables}
s = Slave(fmu, md, "restored")  # never initialised: the state carries everything
st = s.deSerializeFMUstate(open(state_file, "rb").read())
s.setFMUstate(st)
for k in range(k0, k1):
    s.doStep(k * h, h)
print(json.dumps([x.hex() for x in s.getReal([vr[n] for n in names])]))
s.freeFMUstate(st)
s.terminate()
s.freeInstance()
"""

# The default charge scene, and 1 kg TNT in free air with a wall at 2 m (probes, wall gauge,
# merged shells and the active front in the state).
CASES = {
    "charge": ({}, {}, 5e-6),
    "free_air_wall": (
        {"particles": 10, "charge.mass": 1.0, "wall.standoff": 2.0},
        {"scene": "free_air", "geometry": "spherical", "charge.model": "tnt"},
        1.5e-4,
    ),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_a_serialized_state_restored_in_a_second_process_continues_bitwise(fmu, md, vr, enum, tmp_path, case):
    import json
    import subprocess
    import sys

    reals, enums, h = CASES[case]
    names = OUT + (["wall_pressure", "wall_impulse", "wall_work"] if "wall.standoff" in reals else [])
    a = Slave(fmu, md, "saver")
    a.setupExperiment(startTime=0.0)
    a.enterInitializationMode()
    for n, x in reals.items():
        if isinstance(x, int):
            a.setInteger([vr[n]], [x])
        else:
            a.setReal([vr[n]], [x])
    for n, item in enums.items():
        a.setInteger([vr[n]], [enum[n][item]])
    a.exitInitializationMode()
    for k in range(0, 10):
        a.doStep(k * h, h)
    st = a.getFMUstate()
    state_file = tmp_path / "state.bin"
    state_file.write_bytes(a.serializeFMUstate(st))
    a.freeFMUstate(st)
    for k in range(10, 20):
        a.doStep(k * h, h)
    here = [x.hex() for x in a.getReal([vr[n] for n in names])]
    a.terminate()
    a.freeInstance()
    out = subprocess.run(
        [sys.executable, "-c", CHILD, str(ROOT / "python_tests"), fmu, str(state_file), "10", "20", repr(h), json.dumps(names)],
        capture_output=True, text=True, timeout=600,
    )
    assert out.returncode == 0, out.stderr
    there = json.loads(out.stdout.strip().splitlines()[-1])
    assert there == here, f"{case}: the second process differs: {list(zip(names, here, there))}"
