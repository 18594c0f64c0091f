/*
** study_eval.c - one evaluation of a study's variant (study.h): the vehicle
** loaded with the variant's overrides, one run with its charge-balanced
** figure, the performance tests when asked; and the result keys a study
** reports, minimises or constrains. Prints nothing (it runs in worker
** threads); a failure is a status and a message.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hevsim/label.h"
#include "hevsim/units.h"
#include "run_util.h"
#include "study.h"

/* Performance tests' step (as `hevsim perf`) and gradeability speed. */
#define STUDY_PERF_DT 0.05
#define STUDY_GRADE_SPEED_KMH 50.0
/* A 0-60 mph / 0-100 km/h time that was not reached in the test's 60 s is
** counted as this (s), so that a constraint on it is violated, not missing. */
#define STUDY_NOT_REACHED_S 100.0

static void fail(study_result *out, const hev_error *err, bool in_run)
{
    out->status = cli_exit_status(err->status, in_run);
    out->in_run = in_run;
    hev_error_format(err, out->error, sizeof out->error);
}

void study_eval(const study *st, const hev_override *ov, int n, const hev_cycle *cyc,
                const char *ems, bool perf, study_result *out, hev_vehicle **veh_out)
{
    memset(out, 0, sizeof *out);
    if (veh_out)
        *veh_out = NULL;
    hev_error err;
    hev_vehicle *veh = NULL;
    if (hev_vehicle_load_with(st->vehicle, ov, n, &veh, &err) != HEV_OK) {
        fail(out, &err, false);
        snprintf(out->ems, sizeof out->ems, "%s", ems ? ems : "-");
        return;
    }
    snprintf(out->ems, sizeof out->ems, "%s", cli_ems_name(veh, ems));
    out->mass_kg = veh->body.mass;
    out->has_engine = veh->has_engine;
    out->has_store = veh->has_store;
    hev_sim_options opt = cli_sim_options(st->forward, st->dynamic, st->dt, ems, -1.0);
    hev_sim *sim = NULL;
    if (hev_sim_create(veh, cyc, &opt, &sim, &err) != HEV_OK)
        fail(out, &err, false);
    else if (hev_sim_run(sim, &out->r, &err) != HEV_OK)
        fail(out, &err, true);
    else
        cli_soc_correct(veh, sim, &out->r);
    out->mpgge = hev_results_mpgge(&out->r, veh);
    hev_sim_free(sim);
    if (out->status == CLI_EXIT_OK && perf) {
        if (hev_perf_run(veh, STUDY_PERF_DT, STUDY_GRADE_SPEED_KMH * HEV_KMH_TO_MPS, &out->perf,
                         &err) != HEV_OK)
            fail(out, &err, true);
        else
            out->has_perf = true;
    }
    if (veh_out)
        *veh_out = veh;
    else
        hev_vehicle_free(veh);
}

typedef enum key_src { K_RES, K_PERF } key_src;

typedef struct result_key {
    const char *name;
    key_src src;
} result_key;

static const result_key result_keys[] = {
    {"fuel_l_per_100km", K_RES},    {"fuel_l_per_100km_soc_corrected", K_RES},
    {"mpg_us", K_RES},              {"mpgge", K_RES},
    {"co2_g_per_km", K_RES},
    {"elec_wh_per_km", K_RES},      {"soc_final", K_RES},
    {"distance_km", K_RES},         {"max_speed_shortfall_mps", K_RES},
    {"engine_starts", K_RES},       {"engine_start_fuel_g", K_RES},
    {"gear_shifts", K_RES},         {"mass_kg", K_RES},
    {"t_0_60mph_s", K_PERF},        {"zero_to_60_mph_s", K_PERF},
    {"t_0_100kmh_s", K_PERF},       {"top_speed_kmh", K_PERF},
    {"gradeability_pct", K_PERF},
};
static const int n_result_keys = (int)(sizeof result_keys / sizeof result_keys[0]);

const char *study_keys_list(void)
{
    return "fuel_l_per_100km, fuel_l_per_100km_soc_corrected, mpg_us, mpgge, co2_g_per_km, "
           "elec_wh_per_km, soc_final, distance_km, max_speed_shortfall_mps, engine_starts, "
           "engine_start_fuel_g, gear_shifts, "
           "mass_kg, t_0_60mph_s (zero_to_60_mph_s), t_0_100kmh_s, top_speed_kmh, "
           "gradeability_pct";
}

bool study_key_known(const char *key, bool *needs_perf)
{
    for (int i = 0; i < n_result_keys; ++i)
        if (!strcmp(key, result_keys[i].name)) {
            *needs_perf = result_keys[i].src == K_PERF;
            return true;
        }
    return false;
}

static double reached(double t)
{
    return t >= 0.0 ? t : STUDY_NOT_REACHED_S;
}

bool study_result_value(const study_result *res, const char *key, double *v)
{
    const hev_results *r = &res->r;
    const hev_perf *p = &res->perf;
    bool perf;
    if (!study_key_known(key, &perf) || (perf && !res->has_perf))
        return false;
    *v = !strcmp(key, "fuel_l_per_100km")                 ? r->fuel_l_per_100km
         : !strcmp(key, "fuel_l_per_100km_soc_corrected") ? r->fuel_l_per_100km_soc_corrected
         : !strcmp(key, "mpg_us")                         ? r->mpg_us
         : !strcmp(key, "mpgge")                          ? res->mpgge
         : !strcmp(key, "co2_g_per_km")                   ? r->co2_g_per_km
         : !strcmp(key, "elec_wh_per_km")                 ? r->elec_wh_per_km
         : !strcmp(key, "soc_final")                      ? r->soc_final
         : !strcmp(key, "distance_km")                    ? r->distance_m / 1000.0
         : !strcmp(key, "max_speed_shortfall_mps")        ? r->max_speed_shortfall_mps
         : !strcmp(key, "engine_starts")                  ? (double)r->engine_starts
         : !strcmp(key, "engine_start_fuel_g")            ? r->engine_start_fuel_g
         : !strcmp(key, "gear_shifts")                    ? (double)r->gear_shifts
         : !strcmp(key, "mass_kg")                        ? res->mass_kg
         : !strcmp(key, "t_0_100kmh_s")                   ? reached(p->t_0_100kmh_s)
         : !strcmp(key, "top_speed_kmh")                  ? p->top_speed_mps * HEV_MPS_TO_KMH
         : !strcmp(key, "gradeability_pct")               ? p->gradeability * 100.0
                                                          : reached(p->t_0_60mph_s);
    return isfinite(*v);
}
