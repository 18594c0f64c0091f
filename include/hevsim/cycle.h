/*
** cycle.h - drive cycles: speed traces read from files, resampled to a step,
** found by name on a search path, summarised, and used to judge how well a
** simulated vehicle followed them (EPA speed tolerance).
**
** Units: time s, speed m/s, grade = road slope ANGLE theta in rad (positive
** uphill; tan(theta) is the rise/run fraction). Files may give speed in mph
** or km/h and grade as a fraction or percent; readers convert to SI.
**
** Accepted file formats (docs/cycles.md has the full description):
**  - CSV: optional header `time_s,speed_mps[,grade]` (speed column may be
**    named speed_kmh or speed_mph; grade column grade (rise/run fraction),
**    grade_pct (percent) or grade_rad (rad)); without a header the columns are
**    time_s, speed_mps[, grade]. Fields separated by commas.
**  - EPA's published schedule text (e.g. uddscol.txt) unchanged: a title
**    line, a header line naming the columns ("seconds<TAB>mph", "Test Time,
**    secs<TAB>Target Speed, mph", ...), then rows of time and speed separated
**    by tabs or spaces. The speed unit comes from the header (mph, km/h, m/s).
**  Both: CRLF or LF line ends, blank lines and lines starting with '#' are
**  skipped, trailing separators ignored. Time must be strictly increasing,
**  speed finite and >= 0, at least 2 rows. Errors: "file:line:col: column:
**  what is wrong".
*/
#ifndef HEVSIM_CYCLE_H
#define HEVSIM_CYCLE_H

#include <stdbool.h>
#include <stddef.h>

#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Name of the environment variable holding extra cycle directories. */
#define HEV_CYCLE_PATH_ENV "HEVSIM_CYCLE_PATH"
/* Where the EPA publishes its dynamometer driving schedules. */
#define HEV_EPA_SCHEDULES_URL \
    "https://www.epa.gov/vehicle-and-fuel-emissions-testing/dynamometer-drive-schedules"

/*
** A speed trace. Arrays are heap-owned by the struct (free with
** hev_cycle_free). A zero-initialised struct ({0}) is a valid empty cycle.
*/
typedef struct hev_cycle {
    int n;          /* number of samples (>= 2 when loaded) */
    double *t;      /* time of each sample, s, strictly increasing */
    double *v;      /* trace speed, m/s, >= 0 */
    double *grade;  /* road slope angle theta, rad, + uphill; never NULL (zeros) */
    char name[128]; /* cycle name (file stem, e.g. "udds") */
    char path[1024];/* file it was read from ("" if built in memory) */
} hev_cycle;

/* Frees the arrays and zeroes the struct (safe on a zeroed struct). */
void hev_cycle_free(hev_cycle *c);

/*
** Builds a cycle from arrays (copied). grade may be NULL (zeros). Validates:
** n >= 2, t strictly increasing, v finite >= 0, grade finite and |grade| <
** pi/2. Errors name the sample index in err->key ("v[12]").
*/
hev_status hev_cycle_from_arrays(int n, const double *t, const double *v,
                                 const double *grade, const char *name,
                                 hev_cycle *out, hev_error *err);

/* Parses cycle text held in memory (formats above); `file` is used in messages. */
hev_status hev_cycle_parse(const char *file, const char *text, hev_cycle *out,
                           hev_error *err);

/* Reads a cycle file by path (format detected from its content). */
hev_status hev_cycle_read_file(const char *path, hev_cycle *out, hev_error *err);

/*
** Finds a cycle by name: NAME.csv then NAME.txt in each directory of
** HEVSIM_CYCLE_PATH (colon-separated), then in the built-in directories
** (cycles/ of each data search directory, hev_data_search_dir, then
** hev_shared_dir()/cycles: io.h). Writes the
** file path into out. On failure (HEV_ERR_NOT_FOUND) err's message lists
** every place looked and where the EPA publishes its schedules.
*/
hev_status hev_cycle_find(const char *name, char *out, size_t size, hev_error *err);

/*
** Loads a cycle given a path or a name. X is a path when it holds a '/' or
** an extension ("./udds.csv", "my.txt"): read as given, a regular file only.
** A bare name ("udds") is looked up with hev_cycle_find on the search path,
** never in the current directory. This is what `--cycle X` uses.
*/
hev_status hev_cycle_load(const char *path_or_name, hev_cycle *out, hev_error *err);

/*
** The i-th directory of the cycle search path (HEVSIM_CYCLE_PATH entries
** first, then the built-in ones). Returns false when i is past the end.
*/
bool hev_cycle_search_dir(int i, char *out, size_t size);

/*
** Lists the cycles found on the search path: calls fn(name, path, ctx) once
** per distinct name (the first directory holding it wins), in name order.
** Files ending in .csv or .txt count. Returns the number of cycles listed
** (or -1 on allocation failure).
*/
typedef void (*hev_cycle_list_fn)(const char *name, const char *path, void *ctx);
int hev_cycle_list(hev_cycle_list_fn fn, void *ctx);

/*
** Resamples to a uniform step: out->t[k] = t0 + k*dt for k = 0..K with
** K = floor((t_end - t0)/dt) (+ round-off guard), speed and grade linearly
** interpolated. out must not alias in (it is overwritten; free it first if
** it held a cycle). dt > 0 and finite, else HEV_ERR_ARG.
*/
hev_status hev_cycle_resample(const hev_cycle *in, double dt, hev_cycle *out);

/*
** K, the number of steps hev_cycle_resample(in, dt) makes (it gives K + 1
** samples), computed in double so that a caller can check it against a
** limit before anything is allocated: may be < 1 (dt longer than the
** trace), far beyond an int, or +inf / NaN for a degenerate dt. 0 for a
** cycle of fewer than 2 samples. The resampler itself refuses K > 1e8
** (HEV_ERR_ARG).
*/
double hev_cycle_resample_steps(const hev_cycle *in, double dt);

/* Linear interpolation of the trace at time t (clamped to the ends). */
double hev_cycle_speed_at(const hev_cycle *c, double t);
double hev_cycle_grade_at(const hev_cycle *c, double t);

/* Summary statistics (definitions as in ../shared/cycles/PROVENANCE.md). */
typedef struct hev_cycle_summary {
    int points;            /* number of samples */
    double duration_s;     /* last t - first t, s */
    double distance_m;     /* trapezoidal integral of speed, m */
    double max_speed_mps;  /* m/s */
    double avg_speed_mps;  /* distance / duration (includes stops), m/s */
    double idle_fraction;  /* fraction of SAMPLES with speed exactly 0, - */
    double max_accel_mps2; /* largest (v[i+1]-v[i])/(t[i+1]-t[i]), m/s^2 */
    double max_decel_mps2; /* smallest such slope (negative), m/s^2 */
} hev_cycle_summary;

/* Fills s. HEV_ERR_ARG if the cycle has fewer than 2 samples. */
hev_status hev_cycle_stats(const hev_cycle *c, hev_cycle_summary *s);

/*
** EPA speed tolerance (40 CFR 86.115-78(b)(1)): at time t the upper limit
** is 2 mph above the HIGHEST point of the trace within 1 s of t, the lower
** limit 2 mph below the LOWEST point within 1 s of t (window [t-1, t+1],
** clipped to the trace's span; the piecewise-linear trace's extremes over the
** window are its values at the window ends and at samples inside).
*/
#define HEV_EPA_SPEED_TOL_MPS (2.0 * 0.44704) /* 2 mph */
#define HEV_EPA_TIME_TOL_S 1.0

/* Band at time t, m/s (lower may be negative near stops). */
void hev_cycle_epa_band(const hev_cycle *trace, double t, double *lower,
                        double *upper);
/* The band at n rising times t0 + j*dt (j = 0..n-1; dt >= 0) into lower[j]
** and upper[j]: hev_cycle_epa_band at each, bit for bit, with the trace's
** segments found by walking forward instead of a search per time. */
void hev_cycle_epa_band_series(const hev_cycle *trace, double t0, double dt, size_t n,
                               double *lower, double *upper);

typedef struct hev_trace_check {
    int points;             /* actual samples checked */
    int misses;             /* samples outside the band */
    double longest_miss_s;  /* longest run of consecutive misses, s (first to last miss time
                               + one sample spacing) */
    double max_shortfall_mps; /* largest (lower - v_actual) over samples, >= 0, m/s */
    double max_excess_mps;  /* largest (v_actual - upper), >= 0, m/s */
    double distance_trace_m;  /* trapezoidal distance of the trace over the actual's span, m */
    double distance_actual_m; /* trapezoidal distance of the actual series, m */
    double distance_error_m;  /* actual - trace, m */
    double distance_error_rel;/* distance_error_m / distance_trace_m (0 if trace distance 0) */
} hev_trace_check;

/*
** Checks an actual speed series (t[i], v[i], i < n, t increasing, s, m/s)
** against the trace. Does not apply the regulation's "< 2 s excursions are
** acceptable" allowance: every sample outside counts (longest_miss_s says
** how long the longest excursion lasted).
*/
hev_status hev_cycle_trace_check(const hev_cycle *trace, const double *t,
                                 const double *v, int n, hev_trace_check *out);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_CYCLE_H */
