"""The C side: cffi's ABI mode over the public API of libhevsim.so.

No compiler is needed: the declarations below are those of
include/hevsim/*.h that the package calls, written out for ffi.cdef, and the
shared library is opened with ffi.dlopen. Enums are passed as int (their C
type). Two structs stay opaque:

- hev_results is only handed to the library by pointer (hev_sim_run,
  hev_sim_balance, hev_results_to_json), in a buffer of the size the
  library reports (hev_results_size);
- hev_vehicle is read through its accessors (vehicle.h: hev_vehicle_name,
  _mass, _has_engine, _engine, ...), so no layout of it is mirrored.
The structs declared here in full (hev_error, hev_cycle, hev_sim_options,
hev_sim_series, ...) are checked against the C headers by
tests/test_layout.py when a C compiler is there.

Where the library comes from (the first that exists):
  1. HEVSIM_LIB, the path of libhevsim.so;
  2. the build tree, <repository>/build/libhevsim.so, when the package is
     imported from the repository's python/ folder;
  3. the installed library: the libdir of `pkg-config hevsim` (so
     PKG_CONFIG_PATH=PREFIX/lib/pkgconfig finds a prefix of one's own),
     else ctypes.util.find_library("hevsim"), else the loader's own search
     for libhevsim.so.0 (LD_LIBRARY_PATH, ldconfig).
"""
import ctypes.util
import os
import shutil
import subprocess

from cffi import FFI

CDEF = r"""
typedef int hev_status;
typedef int hev_arch;
typedef int hev_sim_mode;

typedef struct hev_error {
    hev_status status;
    char file[512];
    int line;
    int column;
    char key[256];
    char message[512];
} hev_error;
const char *hev_status_str(hev_status s);
void hev_error_format(const hev_error *err, char *buf, size_t size);

const char *hev_version(void);
const char *hev_arch_name(hev_arch a);
const char *hev_mode_name(int m);

typedef struct hev_cycle {
    int n;
    double *t;
    double *v;
    double *grade;
    char name[128];
    char path[1024];
} hev_cycle;
void hev_cycle_free(hev_cycle *c);
hev_status hev_cycle_load(const char *path_or_name, hev_cycle *out, hev_error *err);
hev_status hev_cycle_from_arrays(int n, const double *t, const double *v,
                                 const double *grade, const char *name,
                                 hev_cycle *out, hev_error *err);

typedef struct hev_vehicle hev_vehicle;
typedef struct hev_override { const char *key; const char *value; } hev_override;
hev_status hev_vehicle_load_by_name(const char *name, hev_vehicle **out, hev_error *err);
hev_status hev_vehicle_load_with(const char *name, const hev_override *ov, int n_ov,
                                 hev_vehicle **out, hev_error *err);
void hev_vehicle_free(hev_vehicle *veh);

/* the vehicle through its accessors (vehicle.h): no layout mirrored */
const char *hev_vehicle_name(const hev_vehicle *veh);
const char *hev_vehicle_path(const hev_vehicle *veh);
hev_arch hev_vehicle_arch(const hev_vehicle *veh);
double hev_vehicle_mass(const hev_vehicle *veh);
_Bool hev_vehicle_has_engine(const hev_vehicle *veh);
_Bool hev_vehicle_has_store(const hev_vehicle *veh);
_Bool hev_vehicle_has_motor(const hev_vehicle *veh);
_Bool hev_vehicle_has_gearbox(const hev_vehicle *veh);
const void *hev_vehicle_engine(const hev_vehicle *veh);
double hev_vehicle_engine_idle_speed(const hev_vehicle *veh);
double hev_vehicle_engine_max_speed(const hev_vehicle *veh);
size_t hev_results_size(void);
double hev_engine_max_torque(const void *def, double w);

typedef struct hev_limits hev_limits;
typedef struct hev_sim_options {
    hev_sim_mode mode;
    double dt;
    const char *ems;
    double soc_initial;
    _Bool record;
    _Bool check_audit;
    double engine_start_temp;
    const hev_limits *limits;
    _Bool soc_balance;
} hev_sim_options;
hev_sim_options hev_sim_options_default(void);

typedef struct hev_results hev_results;
typedef struct hev_sim hev_sim;
typedef struct hev_sim_series {
    int n;
    const double *t;
    const double *v_trace;
    const double *v;
    const double *wheel_force;
    const double *p_engine;
    const double *eng_speed;
    const double *eng_torque;
    const double *mot_speed;
    const double *mot_torque;
    const double *gen_speed;
    const double *gen_torque;
    const double *p_batt;
    const double *i_batt;
    const double *v_batt;
    const double *soc;
    const double *fuel_g_s;
    const double *fuel_cum_l;
    const double *brake_force;
    const double *store_temp;
    const double *store_heat;
    const double *eng_temp;
    const double *pump_speed;
    const double *turbine_speed;
    const int *gear;
    const int *mode;
    const int *engine_state;
    const int *clutch;
} hev_sim_series;
hev_status hev_sim_create(const hev_vehicle *veh, const hev_cycle *cycle,
                          const hev_sim_options *opt, hev_sim **out, hev_error *err);
hev_status hev_sim_run(hev_sim *sim, hev_results *res, hev_error *err);
hev_sim_series hev_sim_get_series(const hev_sim *sim);
int hev_sim_steps(const hev_sim *sim);
void hev_sim_free(hev_sim *sim);
hev_status hev_sim_balance(hev_sim *sim, const hev_vehicle *veh, hev_results *res,
                           hev_error *err);

typedef struct hev_json_options {
    const hev_vehicle *vehicle;
    const char *cycle;
    const char *ems;
    hev_sim_mode mode;
    _Bool pretty;
} hev_json_options;
hev_json_options hev_json_options_default(void);
char *hev_results_to_json(const hev_results *r, const hev_json_options *o, hev_error *err);
void hev_free(void *p);
"""



HEV_OK = 0
MODES = {"backward": 0, "forward": 1, "dynamic": 2}

ffi = FFI()
ffi.cdef(CDEF)


def _candidates():
    """The places the library is looked for, in order, with how each was found."""
    env = os.environ.get("HEVSIM_LIB")
    if env:
        yield env, "HEVSIM_LIB"
        return
    here = os.path.dirname(os.path.abspath(__file__))
    repo = os.path.dirname(os.path.dirname(here))
    build = os.path.join(repo, "build", "libhevsim.so")
    if os.path.isfile(os.path.join(repo, "include", "hevsim", "sim.h")) and os.path.exists(build):
        yield build, "build tree"
    pc = shutil.which("pkg-config")
    if pc:
        try:
            libdir = subprocess.run([pc, "--variable=libdir", "hevsim"], capture_output=True,
                                    text=True, timeout=10).stdout.strip()
        except (OSError, subprocess.SubprocessError):
            libdir = ""
        if libdir and os.path.exists(os.path.join(libdir, "libhevsim.so.0")):
            yield os.path.join(libdir, "libhevsim.so.0"), "pkg-config"
    found = ctypes.util.find_library("hevsim")
    if found:
        yield found, "installed (ctypes.util.find_library)"
    yield "libhevsim.so.0", "installed (the loader's search path)"


def _open():
    errors = []
    for path, how in _candidates():
        # a path is made absolute: the library finds its data beside itself
        # (src/io/data_dir.c) only from an absolute module path
        if os.sep in path:
            path = os.path.abspath(path)
        try:
            return ffi.dlopen(path), path, how
        except OSError as e:
            errors.append("%s (%s): %s" % (path, how, e))
    raise ImportError("hevsim: cannot open libhevsim.so; tried:\n  " + "\n  ".join(errors) +
                      "\nset HEVSIM_LIB to the path of libhevsim.so (docs/python.md)")


lib, LIB_PATH, LIB_FOUND_BY = _open()
