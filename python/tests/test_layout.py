"""The package declares part of the library's structs for cffi by hand
(hevsim/_lib.py): their sizes and the offsets it reads must be those of the
C headers. Checked by compiling a program against include/hevsim (skipped
without a C compiler: the package itself needs none)."""
import os
import shutil
import subprocess

import pytest

from hevsim._lib import ffi, lib
from conftest import REPO

PROGRAM = r"""
#include <stddef.h>
#include <stdio.h>
#include "hevsim/hevsim.h"
#include "hevsim/results_json.h"
#include "hevsim/soc_correct.h"
#define OFF(t, m) printf(#t " " #m " %zu\n", offsetof(t, m))
#define SIZE(t) printf(#t " sizeof %zu\n", sizeof(t))
int main(void)
{
    SIZE(hev_results); SIZE(hev_error); SIZE(hev_cycle); SIZE(hev_sim_options);
    SIZE(hev_sim_series); SIZE(hev_json_options); SIZE(hev_override);
    OFF(hev_error, line); OFF(hev_error, key); OFF(hev_error, message);
    OFF(hev_cycle, name); OFF(hev_cycle, path);
    OFF(hev_sim_options, ems); OFF(hev_sim_options, engine_start_temp); OFF(hev_sim_options, limits);
    OFF(hev_sim_series, soc); OFF(hev_sim_series, gear); OFF(hev_sim_series, mode);
    OFF(hev_sim_series, pump_speed); OFF(hev_sim_series, engine_state); OFF(hev_sim_series, clutch);
    OFF(hev_json_options, mode); OFF(hev_json_options, pretty);
    return 0;
}
"""

PY = {}


def test_struct_layout_matches_headers(tmp_path):
    cc = shutil.which("cc") or shutil.which("gcc")
    if not cc:
        pytest.skip("no C compiler to check the layout with")
    src = tmp_path / "layout.c"
    src.write_text(PROGRAM)
    exe = tmp_path / "layout"
    build_inc = os.path.join(os.path.dirname(os.environ.get("HEVSIM_LIB") or
                                             os.path.join(REPO, "build", "x")), "include")
    p = subprocess.run([cc, "-std=c11", "-I", os.path.join(REPO, "include"), "-I", build_inc,
                        str(src), "-o", str(exe)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    out = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout
    checked = 0
    for line in out.splitlines():
        t, what, n = line.split()
        n = int(n)
        if t == "hev_results":  # opaque in the package: the library says its size
            assert lib.hev_results_size() == n
        elif what == "sizeof":
            assert ffi.sizeof(t) == n, t
        else:
            parts = what.split(".")
            off = ffi.offsetof(PY.get(t, t), *parts)
            assert off == n, "%s.%s: %d in Python, %d in C" % (t, what, off, n)
        checked += 1
    assert checked >= 18
