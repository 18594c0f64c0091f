/*
** ex_engine.c - the seed's Examples 3.1 (cranking) and 3.2 (idle governor)
** on the built-in seed diesel (hev_engine_def_default).
*/
#include <math.h>
#include <string.h>

#include "hevsim/csv.h"
#include "examples.h"
#include "hevsim/engine.h"
#include "hevsim/io.h"
#include "hevsim/units.h"

#define EX_DT 1e-3           /* s, simulation step (the governor samples at Ts = 0.01 s) */
#define EX_STARTER_NM 50.0   /* Example 3.1: cranking torque of the motor/generator */
#define EX_T_ROOM (20.0 + HEV_CELSIUS_K)

typedef struct ex_run {
    int n;
    double t[20001], rpm[20001], tau_gen[20001], tau_cct[20001], tau_acc[20001];
    hev_engine_mode mode[20001];
    double fire_time; /* s, interpolated crossing of the firing speed; NAN if never */
} ex_run;

/* Cranks from rest with the starter until firing, then idles, for t_end s. */
static void simulate(const hev_engine_def *def, double t_end, ex_run *r)
{
    hev_engine_state st;
    hev_engine_state_init(def, &st, EX_T_ROOM);
    hev_engine_inputs in;
    memset(&in, 0, sizeof in);
    in.run = true;
    in.starter_torque = EX_STARTER_NM;
    in.ambient_temp = EX_T_ROOM;
    const int steps = (int)lround(t_end / EX_DT);
    r->fire_time = NAN;
    r->n = 0;
    r->t[0] = 0.0;
    r->rpm[0] = 0.0;
    r->tau_gen[0] = r->tau_cct[0] = r->tau_acc[0] = 0.0;
    r->mode[0] = st.mode;
    r->n = 1;
    for (int k = 1; k <= steps && k < 20001; ++k) {
        hev_engine_outputs out;
        const double w0 = st.speed;
        hev_engine_step(def, &st, &in, EX_DT, &out);
        const double t = k * EX_DT;
        if (out.fired) { /* linear interpolation of the crossing inside the step */
            const double f = (def->w_fire - w0) / (out.speed - w0);
            r->fire_time = t - EX_DT + f * EX_DT;
        }
        r->t[k] = t;
        r->rpm[k] = out.speed * HEV_RADS_TO_RPM;
        r->tau_gen[k] = out.torque_gen;
        r->tau_cct[k] = out.torque_cct;
        r->tau_acc[k] = out.torque_access;
        r->mode[k] = out.mode;
        r->n = k + 1;
    }
}

static int write_csv(const char *path, const ex_run *r)
{
    hev_outfile o;
    hev_error err;
    hev_error_clear(&err);
    if (hev_outfile_open(&o, path, &err) != HEV_OK)
        return cli_fail(&err);
    const hev_csv_meta m = {"engine (examples 3.1, 3.2)", NULL, NULL, NULL, EX_DT};
    hev_csv_write_meta(o.f, &m);
    fprintf(o.f, "time_s,speed_rpm,mode,torque_gen_nm,torque_cct_nm,torque_access_nm\n");
    for (int k = 0; k < r->n; ++k)
        fprintf(o.f, "%.4f,%.6f,%s,%.6f,%.6f,%.6f\n", r->t[k], r->rpm[k],
                hev_engine_mode_str(r->mode[k]), r->tau_gen[k], r->tau_cct[k], r->tau_acc[k]);
    if (hev_outfile_commit(&o, &err) != HEV_OK)
        return cli_fail(&err);
    return CLI_EXIT_OK;
}

static ex_run run_buf; /* large; one example at a time (CLI only) */

int ex_engine_cranking(const cli_opts *o)
{
    const hev_engine_def def = hev_engine_def_default();
    ex_run *r = &run_buf;
    simulate(&def, 1.0, r);
    const double speed_1s = r->rpm[r->n - 1];
    int rc = o->out ? write_csv(o->out, r) : CLI_EXIT_OK;
    if (rc != CLI_EXIT_OK)
        return rc;
    if (o->json) {
        cJSON *j = cJSON_CreateObject();
        cli_json_num(j, "fire_time_s", r->fire_time);
        cli_json_num(j, "speed_1s_rpm", speed_1s);
        cli_json_num(j, "firing_speed_rpm", def.w_fire * HEV_RADS_TO_RPM);
        cli_json_num(j, "idle_target_rpm", def.w_idle * HEV_RADS_TO_RPM);
        cli_json_num(j, "starter_torque_nm", EX_STARTER_NM);
        cli_json_num(j, "dt_s", EX_DT);
        cli_print_json(j);
        return CLI_EXIT_OK;
    }
    printf("Example 3.1: cranking the 1.8 L diesel (J = %.2f kg m^2, starter %.0f N m,\n"
           "  breakaway %.1f N m, accessories per Fig. 3.6(a), w_max %.0f rpm)\n",
           def.inertia, EX_STARTER_NM, hev_engine_breakaway_torque(&def, EX_T_ROOM),
           def.w_max * HEV_RADS_TO_RPM);
    printf("  fire_time_s   %.4f   (reaches %.0f rpm; seed Fig. 3.6(b): ~0.2-0.3 s)\n",
           r->fire_time, def.w_fire * HEV_RADS_TO_RPM);
    printf("  speed_1s_rpm  %.1f  (idle target %.0f rpm)\n", speed_1s,
           def.w_idle * HEV_RADS_TO_RPM);
    if (o->out)
        printf("  time series written to %s\n", o->out);
    return CLI_EXIT_OK;
}

/* Settling time (2 % band, from t = 0) and steady error over the last second. */
static void settle(const ex_run *r, double target_rpm, double *t_settle, double *err_rpm)
{
    int last_out = -1;
    for (int k = 0; k < r->n; ++k)
        if (fabs(r->rpm[k] - target_rpm) > 0.02 * target_rpm)
            last_out = k;
    *t_settle = last_out + 1 < r->n ? r->t[last_out + 1] : NAN;
    double sum = 0.0;
    int cnt = 0;
    for (int k = 0; k < r->n; ++k)
        if (r->t[k] >= r->t[r->n - 1] - 1.0) {
            sum += target_rpm - r->rpm[k];
            ++cnt;
        }
    *err_rpm = cnt ? sum / cnt : NAN;
}

int ex_engine_idle(const cli_opts *o)
{
    hev_engine_def def = hev_engine_def_default();
    const double target = def.w_idle * HEV_RADS_TO_RPM, t_end = 5.0;
    double ts, es, ts_noff, es_noff;
    ex_run *r = &run_buf;
    /* Without the Eq. 3.8 feed-forward: the literal gains alone. */
    def.gov_feedforward = false;
    simulate(&def, t_end, r);
    settle(r, target, &ts_noff, &es_noff);
    /* P-only estimate of that error: kp e = tau_access + tau_cct at w_idle - e. */
    double e_p = 0.0;
    for (int i = 0; i < 100; ++i) {
        const double w = def.w_idle - e_p;
        e_p = (hev_engine_access_torque(&def, w) + hev_engine_cct(&def, w, EX_T_ROOM)) / def.gov_kp;
    }
    const double e_p_rpm = e_p * HEV_RADS_TO_RPM;
    def.gov_feedforward = true;
    simulate(&def, t_end, r);
    settle(r, target, &ts, &es);
    int rc = o->out ? write_csv(o->out, r) : CLI_EXIT_OK;
    if (rc != CLI_EXIT_OK)
        return rc;
    if (o->json) {
        cJSON *j = cJSON_CreateObject();
        cli_json_num(j, "settle_time_s", ts);
        cli_json_num(j, "steady_error_rpm", es);
        cJSON_AddBoolToObject(j, "settled_no_feedforward", isfinite(ts_noff));
        if (isfinite(ts_noff)) /* absent when it never enters the 2 % band */
            cli_json_num(j, "settle_time_no_feedforward_s", ts_noff);
        cli_json_num(j, "steady_error_no_feedforward_rpm", es_noff);
        cli_json_num(j, "steady_error_p_only_estimate_rpm", e_p_rpm);
        cli_json_num(j, "idle_target_rpm", target);
        cli_json_num(j, "kp", def.gov_kp);
        cli_json_num(j, "ki", def.gov_ki);
        cli_json_num(j, "kd", def.gov_kd);
        cli_json_num(j, "ts_s", def.gov_ts);
        cli_print_json(j);
        return CLI_EXIT_OK;
    }
    printf("Example 3.2: idle governor (Eq. 3.21, Ts = %.2f s, kp = %g, ki = %g, kd = %g),\n"
           "  target %.0f rpm, cranked from rest as in Example 3.1, %.0f s simulated\n",
           def.gov_ts, def.gov_kp, def.gov_ki, def.gov_kd, target, t_end);
    printf("  with feed-forward tau_ref = tau_access + tau_cct (Eq. 3.8):\n");
    printf("    settle_time_s     %.3f  (within 2 %%, from the start of cranking)\n", ts);
    printf("    steady_error_rpm  %.4f  (mean over the last second)\n", es);
    printf("  literal PID gains only (no feed-forward):\n");
    if (isfinite(ts_noff))
        printf("    settle_time_s     %.3f\n", ts_noff);
    else
        printf("    settle_time_s     never within 2 %%\n");
    printf("    steady_error_rpm  %.2f  (P-only balance kp e = tau_access + tau_cct gives %.2f;\n"
           "                      ki = %g removes it with a time constant kp/ki = %.0f s)\n",
           es_noff, e_p_rpm, def.gov_ki, def.gov_kp / def.gov_ki);
    if (o->out)
        printf("  time series (with feed-forward) written to %s\n", o->out);
    return CLI_EXIT_OK;
}
