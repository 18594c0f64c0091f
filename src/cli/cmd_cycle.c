/* cmd_cycle.c - `hevsim cycle NAME|FILE [--json] [--dt S] [--out FILE]`:
** load a drive cycle (by name through the search path, or by path), print
** its statistics, optionally write it resampled as CSV. */
#include "hevsim/csv.h"
#include "cli.h"
#include "cli_opt.h"
#include "cli_out.h"

#include <math.h>

#include "hevsim/cycle.h"
#include "hevsim/limits.h"
#include "hevsim/io.h"
#include "hevsim/units.h"

/*
** raw resampled to dt into *c (dt <= 0: *c takes raw as it is). The step
** count is checked against the limits (limits.h) before anything is
** allocated. raw is consumed either way; returns CLI_EXIT_OK or the exit
** status, the message printed.
*/
static int resample_within_limits(hev_cycle *raw, double dt, hev_cycle *c)
{
    if (!(dt > 0.0)) {
        *c = *raw;
        return CLI_EXIT_OK;
    }
    hev_error err;
    hev_limits lim;
    double steps = hev_cycle_resample_steps(raw, dt);
    if (hev_limits_from_env(&lim, &err) != HEV_OK) {
        hev_cycle_free(raw);
        return cli_fail(&err);
    }
    if (!(steps <= (double)lim.max_steps)) {
        hev_cycle_free(raw);
        fprintf(stderr, "hevsim: cycle: --dt %g: resampling needs %.15g steps, which exceeds "
                "the limit of %lld steps (%s raises it)\n", dt, steps, lim.max_steps,
                HEV_LIMITS_ENV_STEPS);
        return cli_exit_status(HEV_ERR_RESOURCE, false);
    }
    hev_status s = hev_cycle_resample(raw, dt, c);
    hev_cycle_free(raw);
    if (s != HEV_OK) {
        fprintf(stderr, "hevsim: cycle: --dt %g: cannot resample the cycle: %s\n", dt,
                hev_status_str(s));
        return cli_exit_status(s, false);
    }
    return CLI_EXIT_OK;
}

int cmd_cycle(int argc, char **argv)
{
    cli_opts o = {0};
    double dt = 0.0;
    const cli_opt opts[] = {
        CLI_OPT_JSON_OUT_AS(&o, "FILE.csv", "write the (resampled) cycle as CSV"),
        {.name = "dt", .kind = CLI_OPT_DOUBLE, .d = &dt, .lo = 0.0, .hi = HUGE_VAL,
         .flags = CLI_OPT_OPEN_LO, .bad = ": '%s' is not a positive number of seconds",
         .unit = "s", .def = "the file's own points", .help = "resample to this step"},
        {.name = NULL},
    };
    const cli_optspec spec = {.cmd = "cycle", .opts = opts, .min_pos = 1,
                              .too_few = "give a cycle name (e.g. udds) or a file", .max_pos = 1,
                              .too_many = "give one cycle name or file", .dash_pos = true};
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0)
        return rc;
    const char *src = pos.v[0];
    if (o.out && (rc = cli_out_check("cycle", "out", o.out, NULL)) != CLI_EXIT_OK)
        return rc;

    hev_error err;
    hev_error_clear(&err);
    hev_cycle raw = {0}, c = {0};
    if (hev_cycle_load(src, &raw, &err) != HEV_OK)
        return cli_fail_lookup(&err, CLI_NAME_CYCLE, src);
    if ((rc = resample_within_limits(&raw, dt, &c)) != CLI_EXIT_OK)
        return rc;
    hev_cycle_summary st;
    hev_cycle_stats(&c, &st);

    if (o.out) {
        hev_outfile of;
        if (hev_outfile_open(&of, o.out, &err) != HEV_OK) {
            hev_cycle_free(&c);
            return cli_fail(&err);
        }
        const hev_csv_meta m = {NULL, c.name, NULL, NULL, dt};
        hev_csv_write_meta(of.f, &m);
        fprintf(of.f, "time_s,speed_mps,grade_rad\n");
        for (int k = 0; k < c.n; ++k)
            fprintf(of.f, "%.10g,%.10g,%.10g\n", c.t[k], c.v[k], c.grade[k]);
        if (hev_outfile_commit(&of, &err) != HEV_OK) {
            hev_cycle_free(&c);
            return cli_fail(&err);
        }
    }
    if (o.json) {
        cJSON *j = cJSON_CreateObject();
        cJSON_AddStringToObject(j, "name", c.name);
        cJSON_AddStringToObject(j, "path", c.path);
        cJSON_AddNumberToObject(j, "points", st.points);
        if (dt > 0.0)
            cli_json_num(j, "dt_s", dt);
        cli_json_num(j, "duration_s", st.duration_s);
        cli_json_num(j, "distance_km", st.distance_m / 1000.0);
        cli_json_num(j, "distance_mi", st.distance_m / HEV_MILE_M);
        cli_json_num(j, "max_speed_kmh", st.max_speed_mps * HEV_MPS_TO_KMH);
        cli_json_num(j, "max_speed_mph", st.max_speed_mps / HEV_MPH_TO_MPS);
        cli_json_num(j, "avg_speed_kmh", st.avg_speed_mps * HEV_MPS_TO_KMH);
        cli_json_num(j, "idle_fraction", st.idle_fraction);
        cli_json_num(j, "max_accel_mps2", st.max_accel_mps2);
        cli_json_num(j, "max_decel_mps2", st.max_decel_mps2);
        cli_print_json(j);
    } else {
        printf("cycle         %s\n", c.name);
        printf("file          %s\n", c.path);
        if (dt > 0.0)
            printf("resampled     dt = %g s\n", dt);
        printf("points        %d\n", st.points);
        printf("duration      %.1f s\n", st.duration_s);
        printf("distance      %.4f km (%.3f mi)\n", st.distance_m / 1000.0,
               st.distance_m / HEV_MILE_M);
        printf("max speed     %.2f km/h (%.2f mph)\n", st.max_speed_mps * HEV_MPS_TO_KMH,
               st.max_speed_mps / HEV_MPH_TO_MPS);
        printf("avg speed     %.2f km/h (stops included)\n", st.avg_speed_mps * HEV_MPS_TO_KMH);
        printf("idle          %.3f of samples at 0\n", st.idle_fraction);
        printf("max accel     %.3f m/s^2\n", st.max_accel_mps2);
        printf("max decel     %.3f m/s^2\n", st.max_decel_mps2);
    }
    hev_cycle_free(&c);
    return CLI_EXIT_OK;
}
