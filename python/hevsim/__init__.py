"""hevsim: hybrid-vehicle drive-cycle simulation from Python.

A thin layer over the public C API of libhevsim.so (cffi, ABI mode; see
hevsim._lib for where the library is found). The results are the library's
own JSON (hev_results_to_json: the keys of `hevsim run --json`) with the
SOC-corrected figure of hev_sim_balance, as the command line reports it;
the time series are numpy arrays named like the columns of the series CSV
(`hevsim run --out`), in the same units. docs/python.md has the whole API.

    import hevsim
    r = hevsim.run("power-split", cycle="udds", ems="ecms")
    r["fuel_l_per_100km_soc_corrected"], r.series["soc"]
"""
import json
import math

import numpy as np

from ._lib import ffi, lib, LIB_PATH, LIB_FOUND_BY, MODES, HEV_OK

__all__ = ["run", "Vehicle", "Cycle", "Result", "HevsimError", "version",
           "LIB_PATH", "LIB_FOUND_BY"]

RADS_TO_RPM = 30.0 / math.pi  # HEV_RADS_TO_RPM (units.h)
CELSIUS_K = 273.15            # HEV_CELSIUS_K (units.h)


class HevsimError(Exception):
    """An error of the library, located as hevsim prints it:
    str(e) is "file:line:col: key: what is wrong" (hev_error_format).

    Attributes: file, line, column (1-based; 0 when unknown), key (the dotted
    key path, "" when none), message (what is wrong), status (the hev_status
    code, an int) and status_name (hev_status_str: "value out of range", ...).
    """

    def __init__(self, text, file="", line=0, column=0, key="", message="", status=0):
        super().__init__(text)
        self.file, self.line, self.column = file, line, column
        self.key, self.message, self.status = key, message, status
        self.status_name = ffi.string(lib.hev_status_str(status)).decode()


def _str(cchars):
    return ffi.string(cchars).decode("utf-8", "replace")


def _raise(err):
    buf = ffi.new("char[2048]")
    lib.hev_error_format(err, buf, len(buf))
    raise HevsimError(_str(buf), file=_str(err.file), line=err.line, column=err.column,
                      key=_str(err.key), message=_str(err.message), status=err.status)


def _check(status, err):
    if status != HEV_OK:
        _raise(err)


def version():
    """The library's version ("0.9.0"): hev_version()."""
    return _str(lib.hev_version())


def _yaml_value(v):
    """An override's value as the YAML text --set takes: a str as given
    ("rule", "[0, 45]"), anything else as JSON (a YAML subset)."""
    if isinstance(v, str):
        return v
    if isinstance(v, (np.generic,)):
        v = v.item()
    if isinstance(v, float) and not math.isfinite(v):
        raise ValueError("override value %r is not a finite number" % v)
    return json.dumps(v)


class Vehicle:
    """A vehicle loaded once (a shipped name such as "power-split", or a
    path: hev_vehicle_load_by_name), with optional overrides applied to its
    file before it is read, as `--set KEY=VALUE` does:
    Vehicle("power-split", set={"body.mass_kg": 1700}).
    """

    def __init__(self, name, set=None):
        err = ffi.new("hev_error *")
        out = ffi.new("hev_vehicle **")
        self.source = str(name)
        cname = self.source.encode()
        if set:
            keep = []
            ov = ffi.new("hev_override[]", len(set))
            for i, (k, v) in enumerate(set.items()):
                keep.append(ffi.new("char[]", str(k).encode()))
                keep.append(ffi.new("char[]", _yaml_value(v).encode()))
                ov[i].key, ov[i].value = keep[-2], keep[-1]
            st = lib.hev_vehicle_load_with(cname, ov, len(set), out, err)
        else:
            st = lib.hev_vehicle_load_by_name(cname, out, err)
        _check(st, err)
        self._ptr = ffi.gc(out[0], lib.hev_vehicle_free)
        self.overrides = dict(set or {})

    @property
    def name(self):
        return _str(lib.hev_vehicle_name(self._ptr))

    @property
    def path(self):
        return _str(lib.hev_vehicle_path(self._ptr))

    @property
    def architecture(self):
        return _str(lib.hev_arch_name(lib.hev_vehicle_arch(self._ptr)))

    @property
    def mass_kg(self):
        """Test mass (body.mass_kg), kg."""
        return lib.hev_vehicle_mass(self._ptr)

    @property
    def has_engine(self):
        return bool(lib.hev_vehicle_has_engine(self._ptr))

    @property
    def engine_speed_range_rpm(self):
        """(idle, maximum) engine speed, rpm; None without an engine."""
        if not self.has_engine:
            return None
        return (lib.hev_vehicle_engine_idle_speed(self._ptr) * RADS_TO_RPM,
                lib.hev_vehicle_engine_max_speed(self._ptr) * RADS_TO_RPM)

    def engine_max_torque(self, speed_rpm):
        """The engine's full-load torque tau_max at speed_rpm (scalar or
        array), N*m (hev_engine_max_torque; 0 beyond the maximum speed)."""
        if not self.has_engine:
            raise ValueError("%s has no engine" % self.name)
        eng = lib.hev_vehicle_engine(self._ptr)
        w = np.asarray(speed_rpm, dtype=float) / RADS_TO_RPM
        out = np.array([lib.hev_engine_max_torque(eng, float(x)) for x in w.ravel()])
        return out.reshape(w.shape) if w.shape else float(out[0])

    def run(self, cycle="udds", **kw):
        """hevsim.run with this vehicle."""
        return run(self, cycle, **kw)

    def __repr__(self):
        return "Vehicle(%r: %s)" % (self.name, self.architecture)


class Cycle:
    """A drive cycle: a name on the cycle search path ("udds") or a file
    (hev_cycle_load); Cycle.from_arrays builds one from time (s) and speed
    (m/s) arrays. t, v, grade: numpy copies of the trace (s, m/s, rad)."""

    def __init__(self, name=None, _build=None):
        self._c = ffi.gc(ffi.new("hev_cycle *"), lib.hev_cycle_free)
        err = ffi.new("hev_error *")
        if _build is None:
            _check(lib.hev_cycle_load(str(name).encode(), self._c, err), err)
        else:
            _build(self._c, err)

    @classmethod
    def from_arrays(cls, t, v, grade=None, name="python"):
        """A cycle from arrays of time (s, increasing), speed (m/s, >= 0) and
        optionally grade (rad)."""
        t = np.ascontiguousarray(t, dtype=float)
        v = np.ascontiguousarray(v, dtype=float)
        if t.shape != v.shape or t.ndim != 1:
            raise ValueError("t and v must be 1-D arrays of one length")
        g = None if grade is None else np.ascontiguousarray(grade, dtype=float)
        if g is not None and g.shape != t.shape:
            raise ValueError("grade must have the length of t")

        def build(c, err):
            ptr = lambda a: ffi.NULL if a is None else ffi.cast("double *", ffi.from_buffer(a))
            _check(lib.hev_cycle_from_arrays(len(t), ptr(t), ptr(v), ptr(g), name.encode(), c,
                                             err), err)
        return cls(_build=build)

    def _array(self, p):
        return np.frombuffer(ffi.buffer(p, self._c.n * 8), dtype=np.float64).copy()

    @property
    def name(self):
        return _str(self._c.name)

    @property
    def t(self):
        return self._array(self._c.t)

    @property
    def v(self):
        return self._array(self._c.v)

    @property
    def grade(self):
        return self._array(self._c.grade)

    def __len__(self):
        return self._c.n

    def __repr__(self):
        return "Cycle(%r, %d samples)" % (self.name, self._c.n)


class Result(dict):
    """The results of a run: a dict with the keys and values of
    `hevsim run --json` (null -> None), plus
      .series  dict of numpy arrays, one per column of the series CSV
               (time_s, speed_mps, soc, engine_speed_rpm, ...); a quantity
               the vehicle does not have is None (a conventional car's soc);
      .json    the library's JSON text.
    """

    def __init__(self, text, series):
        super().__init__(json.loads(text))
        self.json = text
        self.series = series


def _copy(p, n, dtype):
    size = np.dtype(dtype).itemsize
    return np.frombuffer(ffi.buffer(p, n * size), dtype=dtype).copy()


ARCH_CONVENTIONAL, ARCH_PARALLEL = 0, 2  # hev_arch (powertrain.h)
_STORE_COLUMNS = ("store_power_w", "store_current_a", "store_voltage_v", "soc", "store_temp_c",
                  "store_heat_w")


def _series(s, eng, sto, tc=False, pg=False):
    """The series as arrays named like the CSV's columns (io/sim_csv.c),
    in its units (rpm, degC)."""
    n = s.n
    d = lambda p: _copy(p, n, np.float64)
    opt = lambda has, f: f() if has else None
    out = {
        "time_s": d(s.t), "speed_trace_mps": d(s.v_trace), "speed_mps": d(s.v),
        "wheel_force_n": d(s.wheel_force),
        "engine_power_w": opt(eng, lambda: d(s.p_engine)),
        "engine_speed_rpm": opt(eng, lambda: d(s.eng_speed) * RADS_TO_RPM),
        "engine_torque_nm": opt(eng, lambda: d(s.eng_torque)),
        "motor_speed_rpm": d(s.mot_speed) * RADS_TO_RPM, "motor_torque_nm": d(s.mot_torque),
        "generator_speed_rpm": d(s.gen_speed) * RADS_TO_RPM,
        "generator_torque_nm": d(s.gen_torque),
        "store_power_w": opt(sto, lambda: d(s.p_batt)),
        "store_current_a": opt(sto, lambda: d(s.i_batt)),
        "store_voltage_v": opt(sto, lambda: d(s.v_batt)),
        "soc": opt(sto, lambda: d(s.soc)),
        "store_temp_c": opt(sto, lambda: d(s.store_temp) - CELSIUS_K),
        "store_heat_w": opt(sto, lambda: d(s.store_heat)),
        "fuel_rate_g_per_s": opt(eng, lambda: d(s.fuel_g_s)),
        "fuel_cum_l": opt(eng, lambda: d(s.fuel_cum_l)),
        "engine_temp_c": opt(eng, lambda: d(s.eng_temp) - CELSIUS_K),
        "brake_force_n": d(s.brake_force),
        "gear": _copy(s.gear, n, np.intc).astype(int),
        "engine_state": opt(eng, lambda: _copy(s.engine_state, n, np.intc).astype(int)),
        "pump_speed_rpm": opt(tc, lambda: d(s.pump_speed) * RADS_TO_RPM),
        "turbine_speed_rpm": opt(tc, lambda: d(s.turbine_speed) * RADS_TO_RPM),
        "clutch": opt(pg, lambda: _copy(s.clutch, n, np.intc).astype(int)),
    }
    modes = _copy(s.mode, n, np.intc)
    names = {m: _str(lib.hev_mode_name(int(m))) for m in np.unique(modes)}
    out["mode"] = np.array([names[m] for m in modes])
    return out


def run(vehicle, cycle="udds", ems=None, mode="backward", dt=None, soc_initial=None, set=None):
    """Simulates vehicle over cycle as `hevsim run VEHICLE --cycle CYCLE --json`
    does: one run (hev_sim_run), its series, then the SOC-corrected figure
    (hev_sim_balance), and returns a Result.

    vehicle: a Vehicle, a shipped name or a vehicle file; cycle: a Cycle, a
    name or a file; ems: strategy name (None: the vehicle's own); mode:
    "backward", "forward" or "dynamic"; dt: step, s (None: 1 backward, 0.1
    forward / dynamic); soc_initial: None for the vehicle's own; set: dict of
    overrides {"body.mass_kg": 1700} (only with a name or file).
    """
    if isinstance(vehicle, Vehicle):
        if set:
            raise ValueError("set= needs a vehicle name or file; give Vehicle(..., set=...)")
        veh = vehicle
    else:
        veh = Vehicle(vehicle, set=set)
    cyc = cycle if isinstance(cycle, Cycle) else Cycle(cycle)
    if mode not in MODES:
        raise ValueError("mode must be one of %s, not %r" % (", ".join(MODES), mode))
    opt = ffi.new("hev_sim_options *", lib.hev_sim_options_default())
    opt.mode = MODES[mode]
    opt.dt = float(dt) if dt is not None else (1.0 if mode == "backward" else 0.1)
    keep = ffi.new("char[]", ems.encode()) if ems else ffi.NULL
    opt.ems = keep
    opt.soc_initial = -1.0 if soc_initial is None else float(soc_initial)
    err = ffi.new("hev_error *")
    psim = ffi.new("hev_sim **")
    _check(lib.hev_sim_create(veh._ptr, cyc._c, opt, psim, err), err)
    sim = ffi.gc(psim[0], lib.hev_sim_free)
    # struct hev_results, opaque here: its size from the library
    buf = ffi.new("double[]", (lib.hev_results_size() + 7) // 8)
    res = ffi.cast("hev_results *", buf)
    _check(lib.hev_sim_run(sim, res, err), err)
    # the series now: the balance's runs replace it (soc_correct.h)
    series = _series(lib.hev_sim_get_series(sim), veh.has_engine,
                     bool(lib.hev_vehicle_has_store(veh._ptr)),
                     lib.hev_vehicle_arch(veh._ptr) in (ARCH_CONVENTIONAL, ARCH_PARALLEL),
                     lib.hev_vehicle_arch(veh._ptr) == ARCH_PARALLEL)
    _check(lib.hev_sim_balance(sim, veh._ptr, res, err), err)
    ffi.release(sim)
    jo = ffi.new("hev_json_options *", lib.hev_json_options_default())
    jo.vehicle = veh._ptr
    jo.cycle = cyc._c.name
    jo.ems = keep
    jo.mode = MODES[mode]
    js = lib.hev_results_to_json(res, jo, err)
    if js == ffi.NULL:
        _raise(err)
    try:
        text = _str(js)
    finally:
        lib.hev_free(js)
    return Result(text, series)
