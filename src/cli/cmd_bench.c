/* cmd_bench.c - `hevsim bench VEHICLE --cycle CYCLE [--forward|--dynamic]
** [--runs N] [--json]` (times in-process: one run, the charge-balanced
** result and loading, medians of repetitions) and `hevsim perf VEHICLE [--grade-speed-kmh V] [--json]`. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <time.h>

#include "cli.h"
#include "cli_opt.h"
#include "hevsim/soc_correct.h"
#include "hevsim/units.h"
#include "run_util.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* What bench times: one run, the charge-balanced result, or loading. */
typedef enum { BENCH_RUN, BENCH_BALANCED, BENCH_LOAD } bench_kind;

typedef struct bench_ctx {
    const char *vehicle;     /* for BENCH_LOAD: the name or file as given */
    const hev_vehicle *veh;
    const hev_cycle *cyc;
    const hev_sim_options *opt;
    hev_sim *sim;
    hev_results res;
} bench_ctx;

/* One timed piece of work: a run, a run and its balance (exactly as `run`
** reports it, hev_sim_balance), or reading the vehicle's files and creating
** its simulation. Runs start from a sim that has forgotten its earlier runs
** (hev_sim_forget), so each costs what it costs in one `hevsim run`. */
static hev_status bench_once(bench_ctx *c, bench_kind k, hev_error *err)
{
    if (k == BENCH_LOAD) {
        hev_vehicle *v = NULL;
        hev_sim *s = NULL;
        hev_status st = hev_vehicle_load_by_name(c->vehicle, &v, err);
        if (st == HEV_OK)
            st = hev_sim_create(v, c->cyc, c->opt, &s, err);
        hev_sim_free(s);
        hev_vehicle_free(v);
        return st;
    }
    hev_sim_forget(c->sim); /* as a fresh sim: what one `run` pays */
    hev_status st = hev_sim_run(c->sim, &c->res, err);
    if (st == HEV_OK && k == BENCH_BALANCED)
        st = hev_sim_balance(c->sim, c->veh, &c->res, err);
    return st;
}

/* The median wall time of n repetitions of bench_once, s (< 0: a failure,
** -2: out of memory). */
static double bench_median(bench_ctx *c, bench_kind k, int n, hev_error *err)
{
    double *t = malloc((size_t)n * sizeof *t);
    if (!t)
        return -2.0;
    for (int i = 0; i < n; ++i) {
        const double s0 = now_s();
        if (bench_once(c, k, err) != HEV_OK) {
            free(t);
            return -1.0;
        }
        t[i] = now_s() - s0;
    }
    qsort(t, (size_t)n, sizeof *t, cmp_d);
    const double med = n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
    free(t);
    return med;
}

/* Repetitions for about `budget` s of work that took `one` s once. */
static int bench_reps(int given, double one, double budget)
{
    if (given > 0)
        return given;
    int n = one > 0.0 ? (int)(budget / one) : 1000;
    return n < 5 ? 5 : (n > 2000 ? 2000 : n);
}

static void bench_print(const bench_ctx *c, bool json, const double med[3], const int reps[3])
{
    const int steps = hev_sim_steps(c->sim);
    if (json) {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "vehicle", c->veh->name);
        cJSON_AddStringToObject(o, "cycle", c->cyc->name);
        cJSON_AddStringToObject(o, "mode", cli_mode_name(c->opt->mode));
        cli_json_num(o, "dt_s", c->opt->dt);
        cli_json_num(o, "us_per_cycle", med[BENCH_RUN] * 1e6);
        cli_json_num(o, "us_per_balanced", med[BENCH_BALANCED] * 1e6);
        cli_json_num(o, "us_load", med[BENCH_LOAD] * 1e6);
        cJSON_AddNumberToObject(o, "steps", steps);
        cJSON_AddNumberToObject(o, "runs", reps[BENCH_RUN]);
        cJSON_AddNumberToObject(o, "runs_balanced", reps[BENCH_BALANCED]);
        cJSON_AddNumberToObject(o, "runs_load", reps[BENCH_LOAD]);
        cli_json_num(o, "ns_per_step", med[BENCH_RUN] * 1e9 / steps);
        cli_json_num(o, "fuel_l_per_100km", c->res.fuel_l_per_100km);
        cli_print_json(o);
        return;
    }
    printf("%s on %s (%s, dt %g s), medians:\n"
           "  one run          %10.1f us (%d runs), %d steps, %.0f ns per step\n"
           "  balanced result  %10.1f us (%d repetitions; the figure `run` reports)\n"
           "  load + prepare   %10.1f us (%d repetitions)\n",
           c->veh->name, c->cyc->name, cli_mode_name(c->opt->mode), c->opt->dt,
           med[BENCH_RUN] * 1e6, reps[BENCH_RUN], steps, med[BENCH_RUN] * 1e9 / steps,
           med[BENCH_BALANCED] * 1e6, reps[BENCH_BALANCED], med[BENCH_LOAD] * 1e6,
           reps[BENCH_LOAD]);
}

/*
** `hevsim bench`: the medians of one run (us_per_cycle), of the
** charge-balanced result as `run` computes it (us_per_balanced) and of
** loading and preparing the vehicle (us_load). Each is warmed up once,
** which also sizes its repetitions to about a second of work (or --runs).
*/
int cmd_bench(int argc, char **argv)
{
    cli_run_args a;
    hev_vehicle *veh;
    hev_cycle cyc;
    hev_sim_options opt;
    int rc = cli_run_begin(argc, argv, "bench", &a, &veh, &cyc, &opt);
    if (rc >= 0)
        return rc;
    opt.record = true;
    hev_error err;
    bench_ctx c = {a.vehicle, veh, &cyc, &opt, NULL, {0}};
    double med[3];
    int reps[3];
    if (hev_sim_create(veh, &cyc, &opt, &c.sim, &err) != HEV_OK) {
        rc = cli_fail_lookup(&err, CLI_NAME_EMS, opt.ems);
        goto done;
    }
    for (int k = BENCH_RUN; k <= BENCH_LOAD; ++k) {
        const double t0 = now_s();
        if (bench_once(&c, (bench_kind)k, &err) != HEV_OK) { /* warm-up */
            rc = k == BENCH_LOAD ? cli_fail_lookup(&err, CLI_NAME_VEHICLE, a.vehicle)
                                 : cli_fail_run(&err);
            goto done;
        }
        reps[k] = bench_reps(a.runs, now_s() - t0, 1.0);
        med[k] = bench_median(&c, (bench_kind)k, reps[k], &err);
        if (med[k] < 0.0) {
            rc = med[k] < -1.5 ? cli_nomem("bench", "the run times") : cli_fail_run(&err);
            goto done;
        }
    }
    /* the results printed are one run's (the last bench_once was a load) */
    if (hev_sim_run(c.sim, &c.res, &err) != HEV_OK) {
        rc = cli_fail_run(&err);
        goto done;
    }
    bench_print(&c, a.o.json, med, reps);
    rc = CLI_EXIT_OK;
done:
    hev_sim_free(c.sim);
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
    return rc;
}

int cmd_perf(int argc, char **argv)
{
    cli_opts o = {0};
    double vg_kmh = 50.0;
    const cli_opt opts[] = {
        CLI_OPT_JSON_ONLY(&o), /* --out is refused below */
        {.name = "grade-speed-kmh", .kind = CLI_OPT_DOUBLE, .d = &vg_kmh, .lo = 0.0, .hi = 400.0,
         .flags = CLI_OPT_OPEN_LO | CLI_OPT_OPEN_HI, .bad = " needs a speed in (0, 400)",
         .unit = "km/h", .def = "50", .help = "speed of the gradeability figure"},
        {.name = NULL},
    };
    const cli_optspec spec = {.cmd = "perf", .opts = opts, .min_pos = 1,
                              .too_few = "give a vehicle (name or file)", .max_pos = 1,
                              .unknown = "unexpected argument '%s'"};
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0)
        return rc;
    if (o.out)
        return cli_usage_error("perf: --out is not used by this command");
    const char *name = pos.v[0];
    hev_error err;
    hev_vehicle *veh = NULL;
    if (hev_vehicle_load_by_name(name, &veh, &err) != HEV_OK)
        return cli_fail_lookup(&err, CLI_NAME_VEHICLE, name);
    hev_perf p;
    const double vg = vg_kmh * HEV_KMH_TO_MPS;
    if (hev_perf_run(veh, 0.05, vg, &p, &err) != HEV_OK) {
        hev_vehicle_free(veh);
        return cli_fail_run(&err);
    }
    if (o.json) {
        cJSON *j = cJSON_CreateObject();
        cJSON_AddStringToObject(j, "vehicle", veh->name);
        if (p.t_0_60mph_s >= 0.0)
            cli_json_num(j, "t_0_60mph_s", p.t_0_60mph_s);
        else
            cJSON_AddNullToObject(j, "t_0_60mph_s");
        if (p.t_0_100kmh_s >= 0.0)
            cli_json_num(j, "t_0_100kmh_s", p.t_0_100kmh_s);
        else
            cJSON_AddNullToObject(j, "t_0_100kmh_s");
        cli_json_num(j, "top_speed_kmh", p.top_speed_mps * HEV_MPS_TO_KMH);
        cli_json_num(j, "gradeability_pct", p.gradeability * 100.0);
        cli_json_num(j, "grade_speed_kmh", p.grade_speed_mps * HEV_MPS_TO_KMH);
        cli_print_json(j);
    } else {
        printf("%s performance (full accelerator, store at its initial SOC):\n", veh->name);
        if (p.t_0_60mph_s >= 0.0)
            printf("  0-60 mph      %6.2f s\n", p.t_0_60mph_s);
        else
            printf("  0-60 mph      not reached in 60 s\n");
        if (p.t_0_100kmh_s >= 0.0)
            printf("  0-100 km/h    %6.2f s\n", p.t_0_100kmh_s);
        else
            printf("  0-100 km/h    not reached in 60 s\n");
        printf("  top speed     %6.1f km/h\n", p.top_speed_mps * HEV_MPS_TO_KMH);
        printf("  gradeability  %6.1f %% at %.0f km/h\n", p.gradeability * 100.0,
               p.grade_speed_mps * HEV_MPS_TO_KMH);
    }
    hev_vehicle_free(veh);
    return CLI_EXIT_OK;
}
