/* run_util.h - shared by `hevsim run`, `bench`, `perf` and the vehicle examples. */
#ifndef HEVSIM_CLI_RUN_UTIL_H
#define HEVSIM_CLI_RUN_UTIL_H

#include <stdbool.h>

#include "cli.h"
#include "cli_opt.h"
#include "hevsim/cycle.h"
#include "hevsim/results.h"
#include "hevsim/sim.h"
#include "hevsim/vehicle.h"

/* bench --runs: at most this many timed repetitions (their times are kept). */
#define CLI_BENCH_MAX_RUNS 1000000
#define CLI_STR_(x) #x
#define CLI_STR(x) CLI_STR_(x)

typedef struct cli_run_args {
    cli_opts o;
    const char *vehicle; /* name or file */
    const char *cycle;   /* name or file (default udds) */
    const char *ems;     /* NULL: the vehicle's */
    bool forward;
    bool dynamic;        /* --dynamic: the seed's component dynamics (HEV_SIM_DYNAMIC) */
    double dt;           /* < 0: default (1 s backward, 0.1 s forward, 0.01 s dynamic) */
    double soc;          /* < 0: the vehicle's */
    int runs;            /* bench: repetitions (0: default) */
    const char *plot;    /* run: --plot FIG.svg|.png|.pdf (plot.h), or NULL */
    bool cold;           /* --cold: engine coolant starts at the vehicle's ambient */
    bool has_engine_temp;/* --engine-temp-c given */
    double engine_temp_c;/* --engine-temp-c T: coolant start temperature, degC */
} cli_run_args;

/* The --dt S option of run and sweep: a step in (0, 10] s into *dt. */
cli_opt cli_run_dt_opt(double *dt);
/* The --cycle NAME|FILE, --ems NAME and --soc X options of run, balance,
** bench, report and label (one text each, so the help and the man page agree). */
cli_opt cli_cycle_opt(const char **cycle);
cli_opt cli_ems_opt(const char **ems);
cli_opt cli_soc_opt(double *soc);
/* The --forward and --dynamic flags of run, balance, bench, sweep and
** optimize, and the check that not both are given (-1: fine, else the
** usage error's exit code, message printed). */
cli_opt cli_forward_opt(bool *forward);
cli_opt cli_dynamic_opt(bool *dynamic);
int cli_mode_check(const char *cmd, bool forward, bool dynamic);
/* The option spec of a command that takes one vehicle (name or file). */
cli_optspec cli_vehicle_spec(const char *cmd, const cli_opt *opts);
/* The mode of --forward / --dynamic (dynamic if both: refused by the
** callers' parse), its name ("backward", "forward", "dynamic") and default
** step (1, 0.1, 0.01 s). */
hev_sim_mode cli_mode(bool forward, bool dynamic);
const char *cli_mode_name(hev_sim_mode mode);
double cli_default_dt(hev_sim_mode mode);
/* The simulation options of --forward / --dynamic, --dt (<= 0: the mode's
** default), --ems (NULL: the vehicle's) and --soc (< 0: the vehicle's). */
hev_sim_options cli_sim_options(bool forward, bool dynamic, double dt, const char *ems,
                                double soc);
/* The start of run, balance and bench (cmd): parses the options into a,
** loads the vehicle and the cycle, fills the simulation options. Returns -1
** on success (free *veh and *cyc), else the exit code (message printed;
** nothing to free). */
int cli_run_begin(int argc, char **argv, const char *cmd, cli_run_args *a, hev_vehicle **veh,
                  hev_cycle *cyc, hev_sim_options *opt);
/* Creates the simulation (*sim: free it either way) and runs it once into res.
** Returns CLI_EXIT_OK, else the exit status of cli_exit_status (message
** printed): creating is checking input (2, or 3 for a resource limit), a
** failure of the run itself is 1 (the audit; 3 for a resource limit). */
int cli_run_sim(const hev_vehicle *veh, const hev_cycle *cyc, const hev_sim_options *opt,
                hev_sim **sim, hev_results *res);
/* Replaces res' SOC-corrected figure by the charge-balanced one of the
** library (hev_sim_balance, soc_correct.h) for hybrids; reruns sim (write
** its series first). Returns CLI_EXIT_OK, or the exit status of a fatal
** failure (out of memory, a resource limit; message printed). */
int cli_soc_correct(const hev_vehicle *veh, hev_sim *sim, hev_results *res);
const char *cli_ems_name(const hev_vehicle *veh, const char *ems);
/* The results as `run --json` prints them: the library's hev_results_to_json
** (results_json.h), as text (free with hev_free) or parsed (to add keys). */
char *cli_results_json_text(const hev_vehicle *veh, const char *cycle, const char *ems,
                            hev_sim_mode mode, const hev_results *r);
cJSON *cli_results_json(const hev_vehicle *veh, const char *cycle, const char *ems,
                        hev_sim_mode mode, const hev_results *r);
void cli_results_print(const hev_vehicle *veh, const char *cycle, const char *ems, hev_sim_mode mode,
                       const hev_results *r);

#endif /* HEVSIM_CLI_RUN_UTIL_H */
