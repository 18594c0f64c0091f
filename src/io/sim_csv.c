/*
** sim_csv.c - a run's time series as CSV (hev_sim_write_csv, sim.h).
**
** The writer of the simulation's results lives with the other writers in
** io/: it reads the run through the public series accessor only, and writes
** through hev_outfile so that a failure leaves no file. It opens with the
** comment lines of every hevsim CSV (hev_csv_write_meta: version, vehicle,
** cycle, mode, strategy, step); the header names each column with its unit;
** speeds in rpm and temperatures in degC here only (SI inside). A quantity
** the vehicle does not have is an empty field (results.h): a BEV's engine
** columns and fuel, a conventional car's store columns.
*/
#include <stdio.h>

#include "hevsim/csv.h"
#include "hevsim/cycle.h"
#include "hevsim/io.h"
#include "hevsim/powertrain.h"
#include "hevsim/sim.h"
#include "hevsim/units.h"
#include "hevsim/vehicle.h"

/* ",%.6g" (fmt) of v, or "," alone when the vehicle has no such quantity. */
static void field(FILE *f, const char *fmt, double v, bool has)
{
    if (has)
        fprintf(f, fmt, v);
    else
        fputc(',', f);
}

/* One sample's row; eng, sto: the vehicle has an engine, a store. */
static void write_row(FILE *f, const hev_sim_series *r, int j, bool eng, bool sto, bool tc,
                      bool pg)
{
    fprintf(f, "%.3f,%.6g,%.6g,%.6g", r->t[j], r->v_trace[j], r->v[j], r->wheel_force[j]);
    field(f, ",%.6g", r->p_engine[j], eng);
    field(f, ",%.6g", r->eng_speed[j] * HEV_RADS_TO_RPM, eng);
    field(f, ",%.6g", r->eng_torque[j], eng);
    fprintf(f, ",%.6g,%.6g,%.6g,%.6g", r->mot_speed[j] * HEV_RADS_TO_RPM, r->mot_torque[j],
            r->gen_speed[j] * HEV_RADS_TO_RPM, r->gen_torque[j]);
    field(f, ",%.6g", r->p_batt[j], sto);
    field(f, ",%.6g", r->i_batt[j], sto);
    field(f, ",%.6g", r->v_batt[j], sto);
    field(f, ",%.6f", r->soc[j], sto);
    field(f, ",%.6g", r->store_temp[j] - HEV_CELSIUS_K, sto);
    field(f, ",%.6g", r->store_heat[j], sto);
    field(f, ",%.6g", r->fuel_g_s[j], eng);
    field(f, ",%.6g", r->fuel_cum_l[j], eng);
    field(f, ",%.6g", r->eng_temp[j] - HEV_CELSIUS_K, eng);
    fprintf(f, ",%.6g,%d,%s", r->brake_force[j], r->gear[j], hev_mode_name((hev_mode)r->mode[j]));
    field(f, ",%.0f", (double)r->engine_state[j], eng);
    field(f, ",%.6g", r->pump_speed[j] * HEV_RADS_TO_RPM, tc);
    field(f, ",%.6g", r->turbine_speed[j] * HEV_RADS_TO_RPM, tc);
    field(f, ",%.0f", (double)r->clutch[j], pg);
    fputc('\n', f);
}

hev_status hev_sim_write_csv(const hev_sim *sim, const char *path, hev_error *err)
{
    hev_sim_series r = hev_sim_get_series(sim);
    if (r.n == 0)
        return hev_error_set(err, HEV_ERR_ARG, path, 0, 0, NULL, "no run to write");
    const hev_sim_info in = hev_sim_get_info(sim);
    const bool eng = in.vehicle->has_engine, sto = in.vehicle->has_store;
    hev_outfile o;
    hev_status s = hev_outfile_open(&o, path, err);
    if (s != HEV_OK)
        return s;
    const hev_csv_meta m = {in.vehicle->name, in.cycle->name,
                            in.mode == HEV_SIM_DYNAMIC   ? "dynamic"
                            : in.mode == HEV_SIM_FORWARD ? "forward"
                                                         : "backward",
                            in.ems, in.dt};
    hev_csv_write_meta(o.f, &m);
    fprintf(o.f, "time_s,speed_trace_mps,speed_mps,wheel_force_n,engine_power_w,"
                 "engine_speed_rpm,engine_torque_nm,motor_speed_rpm,motor_torque_nm,"
                 "generator_speed_rpm,generator_torque_nm,store_power_w,store_current_a,"
                 "store_voltage_v,soc,store_temp_c,store_heat_w,fuel_rate_g_per_s,fuel_cum_l,"
                 "engine_temp_c,brake_force_n,gear,mode,engine_state,pump_speed_rpm,"
                 "turbine_speed_rpm,clutch\n");
    const bool tc = in.vehicle->has_torque_converter, pg = in.vehicle->has_planetary;
    for (int j = 0; j < r.n; ++j)
        write_row(o.f, &r, j, eng, sto, tc, pg);
    return hev_outfile_commit(&o, err);
}
