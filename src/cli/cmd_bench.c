/* cmd_bench.c - `hevsim bench VEHICLE --cycle CYCLE [--forward] [--runs N]
** [--json]` (times the simulation in-process, after loading: median of
** repeated runs) and `hevsim perf VEHICLE [--grade-speed-kmh V] [--json]`. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <time.h>

#include "cli.h"
#include "cli_opt.h"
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
    hev_sim *sim = NULL;
    hev_results res;
    int runs = a.runs > 0 ? a.runs : 0;
    double *t = NULL;
    if (hev_sim_create(veh, &cyc, &opt, &sim, &err) != HEV_OK) {
        rc = cli_fail_lookup(&err, CLI_NAME_EMS, opt.ems);
        goto done;
    }
    /* warm-up run, also sizes the repetition count to about 1 s */
    double t0 = now_s();
    if (hev_sim_run(sim, &res, &err) != HEV_OK) {
        rc = cli_fail_run(&err);
        goto done;
    }
    double one = now_s() - t0;
    if (runs == 0) {
        runs = one > 0.0 ? (int)(1.0 / one) : 1000;
        runs = runs < 5 ? 5 : (runs > 2000 ? 2000 : runs);
    }
    t = malloc((size_t)runs * sizeof *t);
    if (!t) {
        rc = cli_nomem("bench", "the run times");
        goto done;
    }
    for (int i = 0; i < runs; ++i) {
        double s0 = now_s();
        hev_sim_run(sim, &res, &err);
        t[i] = now_s() - s0;
    }
    qsort(t, (size_t)runs, sizeof *t, cmp_d);
    double med = runs % 2 ? t[runs / 2] : 0.5 * (t[runs / 2 - 1] + t[runs / 2]);
    if (a.o.json) {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "vehicle", veh->name);
        cJSON_AddStringToObject(o, "cycle", cyc.name);
        cJSON_AddStringToObject(o, "mode", cli_mode_name(opt.mode));
        cli_json_num(o, "dt_s", opt.dt);
        cli_json_num(o, "us_per_cycle", med * 1e6);
        cJSON_AddNumberToObject(o, "steps", hev_sim_steps(sim));
        cJSON_AddNumberToObject(o, "runs", runs);
        cli_json_num(o, "ns_per_step", med * 1e9 / hev_sim_steps(sim));
        cli_json_num(o, "fuel_l_per_100km", res.fuel_l_per_100km);
        cli_print_json(o);
    } else {
        printf("%s on %s (%s, dt %g s): %.1f us per cycle (median of %d runs), %d steps, "
               "%.0f ns per step\n",
               veh->name, cyc.name, cli_mode_name(opt.mode), opt.dt, med * 1e6, runs,
               hev_sim_steps(sim), med * 1e9 / hev_sim_steps(sim));
    }
    rc = CLI_EXIT_OK;
done:
    free(t);
    hev_sim_free(sim);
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
