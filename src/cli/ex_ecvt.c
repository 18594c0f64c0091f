/*
** ex_ecvt.c - `hevsim example ecvt`: power-split operating sweep of the
** Prius-like one-mode input-split ECVT (data/ecvt/prius_like.yaml).
**
** Engine held at 2000 rpm and 20 kW (a light-load point near the Prius
** engine's efficient region; chosen for illustration). For vehicle speeds
** 0-120 km/h (step 10) the wheels take the whole engine power (battery
** neutral with lossless machines), except at standstill where the wheel
** demand is zero and all engine power charges the battery (series). Machine
** torque/speed limits are not applied: this shows the kinematics and the
** split of power between the mechanical and the electrical path.
*/
#include <math.h>
#include <string.h>

#include "hevsim/csv.h"
#include "examples.h"
#include "hevsim/ecvt.h"
#include "hevsim/io.h"
#include "hevsim/units.h"

#define EX_ECVT_RPM 2000.0
#define EX_ECVT_KW 20.0

/* Round-off residue (a battery-neutral point's p_batt ~ 1e-12 W) prints as 0. */
static double tidy(double x, double scale)
{
    return fabs(x) <= 1e-9 * scale ? 0.0 : x;
}

int ex_ecvt_sweep(const cli_opts *o)
{
    hev_error err;
    hev_ecvt_def d = hev_ecvt_def_default();
    if (hev_ecvt_def_load("ecvt/prius_like.yaml", &d, &err) != HEV_OK)
        return cli_fail(&err);
    const double w_eng = EX_ECVT_RPM * HEV_RPM_TO_RADS;
    const double p_eng = EX_ECVT_KW * HEV_KW;
    enum { N = 13 };
    hev_ecvt_result r[N];
    double v_kmh[N];
    for (int k = 0; k < N; ++k) {
        v_kmh[k] = 10.0 * k;
        double w_wheel = v_kmh[k] * HEV_KMH_TO_MPS / d.wheel_radius;
        hev_ecvt_input in = {w_eng, p_eng / w_eng, w_wheel, k ? p_eng / w_wheel : 0.0, false};
        if (hev_ecvt_solve(&d, NULL, &in, &r[k]) != HEV_OK) {
            fprintf(stderr, "hevsim: example ecvt: solve failed at %.0f km/h\n", v_kmh[k]);
            return CLI_EXIT_FAIL;
        }
        hev_ecvt_result *q = &r[k];
        double sc = p_eng;
        q->p_batt = tidy(q->p_batt, sc);
        q->p_mg2 = tidy(q->p_mg2, sc);
        q->p_mech = tidy(q->p_mech, sc);
        q->tau_mg2 = tidy(q->tau_mg2, q->tau_eng);
    }
    if (o->out) {
        hev_outfile of;
        if (hev_outfile_open(&of, o->out, &err) != HEV_OK)
            return cli_fail(&err);
        const hev_csv_meta m = {"ECVT power split (example ecvt)", "speed sweep 0-120 km/h",
                                NULL, NULL, 0.0};
        hev_csv_write_meta(of.f, &m);
        fprintf(of.f, "v_kmh,mode,engine_rpm,engine_nm,ring_rpm,mg1_rpm,mg1_nm,mg2_rpm,mg2_nm,"
                      "p_mech_kw,p_elec_kw,elec_share_pct,p_mg1_kw,p_mg2_kw,p_batt_kw\n");
        for (int k = 0; k < N; ++k)
            fprintf(of.f, "%.0f,%s,%.1f,%.4f,%.3f,%.3f,%.4f,%.3f,%.4f,%.5f,%.5f,%.4f,%.5f,%.5f,%.5f\n",
                    v_kmh[k], hev_ecvt_mode_name(r[k].mode), r[k].w_eng * HEV_RADS_TO_RPM,
                    r[k].tau_eng, r[k].w_ring * HEV_RADS_TO_RPM, r[k].w_mg1 * HEV_RADS_TO_RPM,
                    r[k].tau_mg1, r[k].w_mg2 * HEV_RADS_TO_RPM, r[k].tau_mg2,
                    r[k].p_mech / HEV_KW, r[k].p_split / HEV_KW, 100.0 * r[k].elec_share,
                    r[k].p_mg1 / HEV_KW, r[k].p_mg2 / HEV_KW, r[k].p_batt / HEV_KW);
        if (hev_outfile_commit(&of, &err) != HEV_OK)
            return cli_fail(&err);
    }
    /* mechanical point: MG1 at rest, w_ring = (N_S+N_R)/N_R * w_eng */
    double v_mech = (d.n_sun + d.n_ring) / d.n_ring * w_eng / d.fd_ratio * d.wheel_radius;
    if (o->json) {
        cJSON *j = cJSON_CreateObject();
        cli_json_num(j, "engine_rpm", EX_ECVT_RPM);
        cli_json_num(j, "engine_kw", EX_ECVT_KW);
        cli_json_num(j, "n_sun", d.n_sun);
        cli_json_num(j, "n_ring", d.n_ring);
        cli_json_num(j, "final_drive", d.fd_ratio);
        cli_json_num(j, "mg2_ratio", d.mg2_ratio);
        cli_json_num(j, "wheel_radius_m", d.wheel_radius);
        cli_json_num(j, "mechanical_point_kmh", v_mech * HEV_MPS_TO_KMH);
        cJSON *a = cJSON_AddArrayToObject(j, "points");
        for (int k = 0; k < N; ++k) {
            cJSON *p = cJSON_CreateObject();
            cli_json_num(p, "v_kmh", v_kmh[k]);
            cJSON_AddStringToObject(p, "mode", hev_ecvt_mode_name(r[k].mode));
            cli_json_num(p, "mg1_rpm", r[k].w_mg1 * HEV_RADS_TO_RPM);
            cli_json_num(p, "mg1_nm", r[k].tau_mg1);
            cli_json_num(p, "mg2_rpm", r[k].w_mg2 * HEV_RADS_TO_RPM);
            cli_json_num(p, "mg2_nm", r[k].tau_mg2);
            cli_json_num(p, "p_mech_kw", r[k].p_mech / HEV_KW);
            cli_json_num(p, "p_elec_kw", r[k].p_split / HEV_KW);
            cli_json_num(p, "elec_share", r[k].elec_share);
            cli_json_num(p, "p_batt_kw", r[k].p_batt / HEV_KW);
            cJSON_AddItemToArray(a, p);
        }
        cli_print_json(j);
        return CLI_EXIT_OK;
    }
    printf("One-mode input-split ECVT (sun %.0f / ring %.0f teeth, final drive %.3f, MG2 ratio "
           "%.3f, wheel radius %.2f m)\n",
           d.n_sun, d.n_ring, d.fd_ratio, d.mg2_ratio, d.wheel_radius);
    printf("engine held at %.0f rpm, %.0f kW (%.1f N*m); wheels take the engine power, "
           "lossless machines, no machine limits\n",
           EX_ECVT_RPM, EX_ECVT_KW, p_eng / w_eng);
    printf("%6s %-13s %8s %8s %8s %8s %8s %8s %7s %8s\n", "km/h", "mode", "MG1 rpm", "MG1 N*m",
           "MG2 rpm", "MG2 N*m", "mech kW", "elec kW", "elec %", "batt kW");
    for (int k = 0; k < N; ++k)
        printf("%6.0f %-13s %8.0f %8.2f %8.0f %8.2f %8.2f %8.2f %7.1f %8.2f\n", v_kmh[k],
               hev_ecvt_mode_name(r[k].mode), r[k].w_mg1 * HEV_RADS_TO_RPM, r[k].tau_mg1,
               r[k].w_mg2 * HEV_RADS_TO_RPM, r[k].tau_mg2, r[k].p_mech / HEV_KW,
               r[k].p_split / HEV_KW, 100.0 * r[k].elec_share, r[k].p_batt / HEV_KW);
    printf("mechanical point (MG1 at rest): %.1f km/h; above it MG1 motors and the electrical "
           "path carries power backwards (elec %% < 0)\n",
           v_mech * HEV_MPS_TO_KMH);
    if (o->out)
        printf("wrote %s\n", o->out);
    return CLI_EXIT_OK;
}
