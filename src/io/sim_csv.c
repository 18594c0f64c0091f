/*
** sim_csv.c - a run's time series as CSV (hev_sim_write_csv, sim.h).
**
** The writer of the simulation's results lives with the other writers in
** io/: it reads the run through the public series accessor only, and writes
** through hev_outfile so that a failure leaves no file. The header names
** each column with its unit; speeds in rpm and temperatures in degC here
** only (SI inside).
*/
#include <stdio.h>

#include "hevsim/io.h"
#include "hevsim/powertrain.h"
#include "hevsim/sim.h"
#include "hevsim/units.h"

/* One sample's row (temperatures 0 where the vehicle has no such part). */
static void write_row(FILE *f, const hev_sim_series *r, int j)
{
    fprintf(f, "%.3f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,"
               "%.6f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%s\n",
            r->t[j], r->v_trace[j], r->v[j], r->wheel_force[j], r->p_engine[j],
            r->eng_speed[j] * HEV_RADS_TO_RPM, r->eng_torque[j], r->mot_speed[j] * HEV_RADS_TO_RPM,
            r->mot_torque[j], r->gen_speed[j] * HEV_RADS_TO_RPM, r->gen_torque[j], r->p_batt[j],
            r->i_batt[j], r->v_batt[j], r->soc[j],
            r->store_temp[j] > 0.0 ? r->store_temp[j] - HEV_CELSIUS_K : 0.0, r->store_heat[j],
            r->fuel_g_s[j], r->fuel_cum_l[j],
            r->eng_temp[j] > 0.0 ? r->eng_temp[j] - HEV_CELSIUS_K : 0.0, r->brake_force[j],
            r->gear[j], hev_mode_name((hev_mode)r->mode[j]));
}

hev_status hev_sim_write_csv(const hev_sim *sim, const char *path, hev_error *err)
{
    hev_sim_series r = hev_sim_get_series(sim);
    if (r.n == 0)
        return hev_error_set(err, HEV_ERR_ARG, path, 0, 0, NULL, "no run to write");
    hev_outfile o;
    hev_status s = hev_outfile_open(&o, path, err);
    if (s != HEV_OK)
        return s;
    fprintf(o.f, "time_s,speed_trace_mps,speed_mps,wheel_force_n,engine_power_w,"
                 "engine_speed_rpm,engine_torque_nm,motor_speed_rpm,motor_torque_nm,"
                 "generator_speed_rpm,generator_torque_nm,store_power_w,store_current_a,"
                 "store_voltage_v,soc,store_temp_c,store_heat_w,fuel_rate_g_per_s,fuel_cum_l,"
                 "engine_temp_c,brake_force_n,gear,mode\n");
    for (int j = 0; j < r.n; ++j)
        write_row(o.f, &r, j);
    return hev_outfile_commit(&o, err);
}
