#!/usr/bin/env python3
"""SOC over time and the engine's operating points of one run.

    python3 soc_and_operating_points.py [VEHICLE] [--cycle udds] [--ems NAME]
                                        [--out soc_and_operating_points.png]

Left: the store's state of charge over the cycle (with the vehicle speed
for orientation); right: the engine's operating points (speed vs brake
torque, coloured by fuel rate) over its full-load curve tau_max(w)
(hev_engine_max_torque of the loaded vehicle's engine). Writes a PNG
(matplotlib's Agg backend: no display needed).
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import hevsim  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("vehicle", nargs="?", default="power-split")
    ap.add_argument("--cycle", default="udds")
    ap.add_argument("--ems", default=None)
    ap.add_argument("--out", default="soc_and_operating_points.png")
    a = ap.parse_args(argv)

    veh = hevsim.Vehicle(a.vehicle)
    r = veh.run(a.cycle, ems=a.ems)
    s = r.series
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.8), constrained_layout=True)
    fig.suptitle("%s on %s, %s: %.2f L/100 km (SOC-corrected %.2f)"
                 % (r["vehicle"], r["cycle"], r["ems"], r["fuel_l_per_100km"] or 0.0,
                    r["fuel_l_per_100km_soc_corrected"] or 0.0))

    t = s["time_s"]
    if s["soc"] is not None:
        ax1.plot(t, s["soc"], color="tab:blue", lw=1.2, label="SOC")
        ax1.set_ylabel("state of charge, -", color="tab:blue")
    else:
        ax1.text(0.5, 0.5, "%s has no store: no SOC" % r["vehicle"], ha="center",
                 transform=ax1.transAxes)
    ax1.set_xlabel("time, s")
    ax1.set_title("state of charge")
    ax1.grid(alpha=0.3)
    axv = ax1.twinx()
    axv.plot(t, s["speed_mps"] * 3.6, color="0.6", lw=0.6)
    axv.set_ylabel("vehicle speed, km/h", color="0.4")
    ax1.set_zorder(axv.get_zorder() + 1)  # the SOC in front of the speed
    ax1.patch.set_visible(False)

    if veh.has_engine:
        lo, hi = veh.engine_speed_range_rpm
        w = np.linspace(lo, hi, 200)
        ax2.plot(w, veh.engine_max_torque(w), color="k", lw=1.5, label="full load (max torque)")
        on = s["engine_speed_rpm"] > 1.0
        sc = ax2.scatter(s["engine_speed_rpm"][on], s["engine_torque_nm"][on], s=8,
                         c=s["fuel_rate_g_per_s"][on], cmap="viridis", label="operating points")
        fig.colorbar(sc, ax=ax2, label="fuel rate, g/s")
        ax2.axvline(lo, color="0.5", ls=":", lw=1, label="idle speed")
        ax2.set_xlim(0.0, hi * 1.05)
        ax2.set_ylim(bottom=min(0.0, float(np.min(s["engine_torque_nm"][on], initial=0.0))))
        ax2.legend(loc="lower right", fontsize=8)
    else:
        ax2.text(0.5, 0.5, "%s has no engine" % r["vehicle"], ha="center",
                 transform=ax2.transAxes)
    ax2.set_xlabel("engine speed, rpm")
    ax2.set_ylabel("engine brake torque, N m")
    ax2.set_title("engine operating points (%d s on)" % round(r["engine_on_s"] or 0))
    ax2.grid(alpha=0.3)
    fig.savefig(a.out, dpi=110)
    print("wrote %s" % a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
