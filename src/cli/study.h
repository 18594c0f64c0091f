/*
** study.h - design studies shared by `hevsim sweep` and `hevsim optimize`
** (docs/sweep.md): the variables of a study (--set lists, --range
** intervals), its design (full-factorial grid, Latin hypercube, random),
** the variants it enumerates, and the evaluation of one variant (load the
** vehicle with the variant's overrides, run it, optionally the performance
** tests) into named result keys.
**
** Everything here may be called from several threads at once: a study is
** read-only once set up, and each evaluation owns its vehicle and
** simulation (the library's thread-safety note: hevsim/hevsim.h).
*/
#ifndef HEVSIM_CLI_STUDY_H
#define HEVSIM_CLI_STUDY_H

#include <stdbool.h>
#include <stdint.h>

#include "cli.h"
#include "hevsim/cycle.h"
#include "hevsim/results.h"
#include "hevsim/sim.h"
#include "hevsim/vehicle.h"

#define STUDY_MAX_SETS 8     /* --set options */
#define STUDY_MAX_RANGES 8   /* --range / --vary options */
#define STUDY_MAX_KEYS (STUDY_MAX_SETS + STUDY_MAX_RANGES)
#define STUDY_MAX_VALUES 64  /* values of one --set list */
#define STUDY_MAX_LIST 16    /* cycles, strategies */
#define STUDY_MAX_SAMPLES 100000000L /* --design lhs:N / random:N */
#define STUDY_VALUE_LEN 40

typedef enum study_design { STUDY_GRID = 0, STUDY_LHS, STUDY_RANDOM } study_design;

/* One variable: a list of values (--set) or an interval (--range LO:HI,
** or LO:HI:int for the whole numbers LO..HI). */
typedef struct study_key {
    char key[128];
    bool is_range;
    int n;                          /* list: number of values */
    char *value[STUDY_MAX_VALUES];  /* list: the texts */
    double lo, hi;                  /* range */
    bool integer;                   /* range of whole numbers */
} study_key;

typedef struct study {
    const char *vehicle;
    char *cycle_name[STUDY_MAX_LIST];
    hev_cycle cycle[STUDY_MAX_LIST]; /* loaded by study_load_cycles */
    int n_cycles;
    char *ems[STUDY_MAX_LIST];       /* NULL: the vehicle's own */
    int n_ems;
    study_key key[STUDY_MAX_KEYS];   /* in the order given */
    int n_keys;
    study_design design;
    long n_samples;                  /* LHS / random: points */
    uint64_t seed;
    bool forward;
    bool dynamic;                    /* --dynamic (HEV_SIM_DYNAMIC) */
    double dt;                       /* < 0: 1 s backward, 0.1 s forward, 0.01 s dynamic */
    bool perf;                       /* also the performance tests */
    long n_grid;                     /* product of the list lengths */
    long n_points;                   /* n_grid x n_samples (or n_grid) */
    long n_variants;                 /* n_cycles x n_ems x n_points */
    char *buffers[2 + STUDY_MAX_KEYS]; /* option texts split in place */
    int n_buffers;
} study;

/* The values of one design point: texts and the overrides pointing at them. */
typedef struct study_values {
    char text[STUDY_MAX_KEYS][STUDY_VALUE_LEN];
    hev_override ov[STUDY_MAX_KEYS];
    int n;
} study_values;

/* An empty study (grid, seed 1, vehicle's strategy, udds once parsed). */
void study_init(study *st);

void study_free(study *st);

/* Option handlers (message printed, exit status returned; CLI_EXIT_OK). */
int study_add_list(study *st, const char *cmd, const char *opt, const char *value); /* --cycle, --ems */
int study_add_set(study *st, const char *cmd, const char *kv);     /* --set KEY=V1,V2 */
int study_add_range(study *st, const char *cmd, const char *opt, const char *kv); /* KEY=LO:HI */
int study_set_design(study *st, const char *cmd, const char *text); /* grid, lhs:N, random:N */
int study_set_seed(study *st, const char *cmd, const char *text);

/* Defaults (udds, the vehicle's strategy), consistency of design and keys,
** the counts. Returns CLI_EXIT_OK or the exit status (message printed). */
int study_finish(study *st, const char *cmd);
/* Loads the cycles. CLI_EXIT_OK or the exit status (message printed). */
int study_load_cycles(study *st);

/* Variant k (0 <= k < n_variants): cycle outermost, then strategy, then point. */
void study_variant(const study *st, long k, int *cycle, int *ems, long *point);
/* The values of point p (grid index outer, sample inner). */
void study_point_values(const study *st, long p, study_values *v);

/* ---- the designs' numbers (study_design.c) ---------------------------- */
/* splitmix64's output function applied to x (Steele, Lea, Flood 2014). */
uint64_t study_mix64(uint64_t x);
/* A uniform number in [0, 1) that depends only on (seed, a, b). */
double study_uniform(uint64_t seed, uint64_t a, uint64_t b);
/* A permutation of 0..n-1 evaluated at i (a keyed Feistel network with
** cycle walking): the LHS bin of point i for key `stream`. */
uint64_t study_permute(uint64_t seed, uint64_t stream, uint64_t i, uint64_t n);

/*
** The values a check loads for variable k before any run: the list's
** values, or a range's two ends and, for a real range, an interior value
** that is not a whole number (so that a whole-number key given a real range
** fails at once). Returns the count (texts in t).
*/
int study_probe_values(const study_key *k, char t[][STUDY_VALUE_LEN], int max);

/* ---- one evaluation (study_eval.c) ------------------------------------- */
typedef struct study_result {
    int status;          /* CLI_EXIT_OK, else the exit status of the failure */
    bool in_run;         /* the failure came from running (not from loading) */
    char error[480];     /* its message */
    hev_results r;       /* the cycle's results (status OK) */
    bool has_perf;
    hev_perf perf;
    double mass_kg;      /* the vehicle's test mass (after any scaling) */
    bool has_engine, has_store; /* what the vehicle has (a row leaves the rest empty) */
    double mpgge;        /* hev_results_mpgge of r with the vehicle (NAN without fuel) */
    char ems[32];        /* the strategy's name */
} study_result;

/*
** Loads the vehicle with n overrides, runs it on cyc with strategy ems
** (NULL: the vehicle's) and the charge-balanced figure, and the performance
** tests when perf. *veh_out (may be NULL) receives the vehicle when it
** loaded (free it). Prints nothing; failures are in out->status/error.
*/
void study_eval(const study *st, const hev_override *ov, int n, const hev_cycle *cyc,
                const char *ems, bool perf, study_result *out, hev_vehicle **veh_out);

/* A result key's value ("fuel_l_per_100km", "t_0_60mph_s", ...): true when
** known; *needs_perf tells whether it is a performance figure. */
bool study_result_value(const study_result *r, const char *key, double *v);
bool study_key_known(const char *key, bool *needs_perf);
/* The known result keys, comma separated (for messages). */
const char *study_keys_list(void);

#endif /* HEVSIM_CLI_STUDY_H */
