"""hevsim.run against the command line of the same build, and what a run's
results and series must satisfy (issue 11, docs/python.md)."""
import os
import re

import numpy as np
import pytest

import hevsim
from conftest import REPO


def keys(d, prefix=""):
    """Every key path of a nested dict."""
    out = set()
    for k, v in d.items():
        out.add(prefix + k)
        if isinstance(v, dict):
            out |= keys(v, prefix + k + ".")
    return out


@pytest.mark.parametrize("vehicle,args,kw", [
    ("power-split", ["--ems", "ecms"], {"ems": "ecms"}),
    ("conventional", [], {}),
    ("seed-series", ["--forward", "--dt", "0.5"], {"mode": "forward", "dt": 0.5}),
])
def test_same_keys_and_fuel_as_cli(cli_json, vehicle, args, kw):
    cli = cli_json(vehicle, "--cycle", "udds", *args)
    py = hevsim.run(vehicle, cycle="udds", **kw)
    assert keys(py) == keys(cli)
    # one library, one definition of each figure: the same numbers
    for k in ("fuel_l_per_100km", "fuel_l_per_100km_soc_corrected", "distance_km", "steps",
              "soc_correction", "ems", "mode", "vehicle", "cycle"):
        assert py[k] == cli[k], k
    assert py == cli


def test_soc_corrected_is_the_balance_not_the_one_run_estimate(cli_json):
    py = hevsim.run("power-split", cycle="udds")
    assert py["soc_correction"] in ("iterated", "linear_j1711")
    assert py["fuel_l_per_100km_soc_corrected"] == \
        cli_json("power-split", "--cycle", "udds")["fuel_l_per_100km_soc_corrected"]


def test_override_mass_heavier_burns_more():
    for name in ("conventional", "power-split"):
        base = hevsim.Vehicle(name)
        heavy = hevsim.Vehicle(name, set={"body.mass_kg": base.mass_kg + 300})
        assert heavy.mass_kg == pytest.approx(base.mass_kg + 300)
        r0 = hevsim.run(base, cycle="udds")
        r1 = hevsim.run(name, cycle="udds", set={"body.mass_kg": base.mass_kg + 300})
        # more inertia and rolling resistance over the same trace: more fuel
        key = "fuel_l_per_100km_soc_corrected"
        assert r1[key] > r0[key] * 1.01, name
        assert r1["audit"]["rolling_j"] > r0["audit"]["rolling_j"]


def test_override_as_yaml_text_and_bad_key():
    r = hevsim.run("power-split", cycle="udds", set={"ems.strategy": "ecms"})
    assert r["ems"] == "ecms"
    with pytest.raises(hevsim.HevsimError) as e:
        hevsim.Vehicle("power-split", set={"body.mass_kg": -5})
    assert "body.mass_kg" in str(e.value)
    assert e.value.status_name == "value out of range"


def test_bad_file_raises_located_error(tmp_path):
    src = open(os.path.join(REPO, "data", "vehicles", "conventional.yaml")).read()
    lines = src.splitlines(True)
    i = next(k for k, s in enumerate(lines) if re.match(r"\s+mass_kg:\s", s))
    m = re.match(r"(\s+mass_kg:\s+)", lines[i])
    lines[i] = m.group(1) + "-1450\n"
    bad = tmp_path / "bad.yaml"
    bad.write_text("".join(lines))
    with pytest.raises(hevsim.HevsimError) as e:
        hevsim.run(str(bad), cycle="udds")
    err = e.value
    assert err.line == i + 1
    assert err.column == len(m.group(1)) + 1
    assert err.file.endswith("bad.yaml")
    assert err.key == "body.mass_kg"
    assert str(err).startswith("%s:%d:%d: body.mass_kg: " % (err.file, err.line, err.column))
    assert err.status == 6  # HEV_ERR_VALUE (status.h)


def test_unknown_names_raise():
    with pytest.raises(hevsim.HevsimError) as e:
        hevsim.run("no-such-car", cycle="udds")
    assert e.value.status_name == "not found"
    with pytest.raises(hevsim.HevsimError):
        hevsim.run("power-split", cycle="no-such-cycle")
    with pytest.raises(hevsim.HevsimError):
        hevsim.run("power-split", cycle="udds", ems="no-such-strategy")
    with pytest.raises(ValueError):
        hevsim.run("power-split", cycle="udds", mode="sideways")


@pytest.mark.parametrize("vehicle,mode,dt", [("power-split", "backward", 1.0),
                                             ("conventional", "forward", 0.1)])
def test_series_length_and_distance(vehicle, mode, dt):
    r = hevsim.run(vehicle, cycle="udds", mode=mode, dt=dt)
    s = r.series
    assert len(s["time_s"]) == r["steps"] + 1
    for k, a in s.items():
        assert a is None or len(a) == r["steps"] + 1, k
    assert np.allclose(np.diff(s["time_s"]), dt)
    dist = np.trapz(s["speed_mps"], s["time_s"])
    assert dist == pytest.approx(r["distance_km"] * 1000.0, rel=1e-6)
    assert s["fuel_cum_l"][-1] == pytest.approx(r["fuel_l"], rel=1e-9)


def test_conventional_has_no_soc():
    r = hevsim.run("conventional", cycle="udds")
    assert "soc_final" in r and r["soc_final"] is None
    assert r["soc_initial"] is None
    assert r.series["soc"] is None
    assert r.series["engine_speed_rpm"] is not None


def test_hybrid_soc_series_matches_results():
    r = hevsim.run("power-split", cycle="udds", soc_initial=0.6)
    soc = r.series["soc"]
    assert soc[0] == pytest.approx(0.6)
    assert soc[-1] == pytest.approx(r["soc_final"], abs=1e-12)
    assert soc.min() == pytest.approx(r["soc_min"], abs=1e-12)


def test_bev_has_no_fuel():
    r = hevsim.run("bev", cycle="udds")
    assert r["fuel_l_per_100km"] is None and r["elec_wh_per_km"] > 0
    assert r.series["engine_speed_rpm"] is None and r.series["soc"] is not None


def test_dynamic_mode():
    r = hevsim.run("power-split", cycle="udds", mode="dynamic", dt=0.05)
    assert r["mode"] == "dynamic" and r["dt_s"] == 0.05


def test_cycle_from_arrays_and_vehicle_reuse():
    t = np.arange(0.0, 121.0)
    v = np.where(t < 60, t / 60 * 15.0, np.maximum(0.0, 15.0 - (t - 60) / 40 * 15.0))
    cyc = hevsim.Cycle.from_arrays(t, v, name="ramp")
    assert len(cyc) == 121 and cyc.name == "ramp"
    veh = hevsim.Vehicle("power-split")
    a = veh.run(cyc)
    b = veh.run(cyc)
    assert a == b  # load once, run many: each run starts from the initial state
    assert a["distance_km"] * 1000 == pytest.approx(np.trapz(v, t), rel=1e-6)
    with pytest.raises(hevsim.HevsimError):
        hevsim.Cycle.from_arrays([0.0, 0.0], [1.0, 1.0])


def test_engine_max_torque_curve():
    veh = hevsim.Vehicle("conventional")
    lo, hi = veh.engine_speed_range_rpm
    w = np.linspace(lo, hi, 20)
    tq = veh.engine_max_torque(w)
    assert tq.shape == w.shape and np.all(tq > 0)
    assert veh.engine_max_torque(hi * 1.1) == 0.0
    # the run's points lie on or under the curve
    r = veh.run("udds")
    n, q = r.series["engine_speed_rpm"], r.series["engine_torque_nm"]
    on = n > 0
    assert np.all(q[on] <= veh.engine_max_torque(n[on]) * (1 + 1e-9) + 1e-9)
