/*
** ex_launch.c - `hevsim example launch`: the dynamic run (docs/dynamic.md)
** on two launches, at 10 ms steps:
**  - the conventional car from rest to 100 km/h in 12 s: the engine starts
**    (starter, Eq. 3.1) and idles (Eq. 3.21), the converter slips at launch
**    and locks up (Eqs. 3.65-3.73, 3.84), the gears shift (Eqs. 3.80-3.83);
**  - the power-split car from rest to 90 km/h in 25 s: electric first, then
**    MG1 cranks the engine through the gear set, which fires and takes load.
** Prints the events; with --out FILE.csv it also writes both series (FILE.csv
** and FILE-start.csv) and draws each as a PNG beside it (PLplot).
*/
#include <stdio.h>
#include <string.h>

#include "examples.h"
#include "hevsim/cycle.h"
#include "hevsim/sim.h"
#include "hevsim/units.h"
#include "hevsim/vehicle.h"
#include "plot.h"

#define LAUNCH_DT 0.01

/* 5 s standing, a linear ramp to v_kmh over ramp_s, v_kmh held for hold_s. */
static hev_status launch_cycle(double v_kmh, double ramp_s, double hold_s, hev_cycle *c,
                               hev_error *err)
{
    const double t[4] = {0.0, 5.0, 5.0 + ramp_s, 5.0 + ramp_s + hold_s};
    const double v[4] = {0.0, 0.0, v_kmh * HEV_KMH_TO_MPS, v_kmh * HEV_KMH_TO_MPS};
    return hev_cycle_from_arrays(4, t, v, NULL, "launch", c, err);
}

/* The events of a run's series: starts, shifts, lock-up, as text or JSON. */
static void report(cJSON *j, const hev_vehicle *veh, const hev_sim_series *s,
                   const hev_results *r)
{
    const char *name = veh->name;
    const bool gears = veh->has_gearbox;
    int prev_gear = s->gear[0], prev_state = s->engine_state[0], shifts = 0;
    double t_fire = -1.0, t_lock = -1.0, t_60 = -1.0;
    for (int k = 1; k < s->n; ++k) {
        if (t_fire < 0.0 && prev_state == HEV_ENGINE_CRANKING && s->engine_state[k] >= 2)
            t_fire = s->t[k];
        if (t_lock < 0.0 && s->pump_speed[k] > 0.0 && s->pump_speed[k] == s->turbine_speed[k])
            t_lock = s->t[k];
        if (t_60 < 0.0 && s->v[k] >= 60.0 * HEV_KMH_TO_MPS)
            t_60 = s->t[k] - 5.0;
        if (gears && s->gear[k] != prev_gear && !j)
            printf("    %6.2f s  gear %d -> %d at %5.1f km/h, engine %4.0f rpm\n", s->t[k],
                   prev_gear, s->gear[k], s->v[k] / HEV_KMH_TO_MPS,
                   s->eng_speed[k] * HEV_RADS_TO_RPM);
        shifts += gears && s->gear[k] != prev_gear;
        prev_gear = s->gear[k];
        prev_state = s->engine_state[k];
    }
    if (j) {
        cJSON *o = cJSON_AddObjectToObject(j, name);
        cli_json_num(o, "engine_fires_s", t_fire);
        cli_json_num(o, "converter_locks_s", t_lock);
        cli_json_num(o, "zero_to_60_kmh_s", t_60);
        cli_json_num(o, "gear_shifts", shifts);
        cli_json_num(o, "engine_starts", r->engine_starts);
        cli_json_num(o, "engine_start_energy_j", r->engine_start_energy_j);
        cli_json_num(o, "engine_start_fuel_g", r->engine_start_fuel_g);
        cli_json_num(o, "audit_residual_rel", r->audit.residual_rel);
        return;
    }
    printf("    engine fires at %.2f s", t_fire);
    if (veh->has_torque_converter)
        printf("; converter first locked at %.2f s", t_lock);
    printf("; 0-60 km/h %.2f s after the launch; %d start(s), %.1f kJ crank energy, %.3f g "
           "start fuel; audit residual %.1e\n",
           t_60, r->engine_starts, r->engine_start_energy_j / 1e3, r->engine_start_fuel_g,
           r->audit.residual_rel);
}

/* One launch: run, report, and with a csv path write and draw it. */
static int one_launch(const char *vehicle, double v_kmh, double ramp_s, const char *csv,
                      const char *panels, cJSON *j)
{
    hev_error err;
    hev_vehicle *veh = NULL;
    hev_cycle cyc;
    memset(&cyc, 0, sizeof cyc);
    hev_sim *sim = NULL;
    int rc = CLI_EXIT_OK;
    hev_sim_options opt = hev_sim_options_default();
    opt.mode = HEV_SIM_DYNAMIC;
    opt.dt = LAUNCH_DT;
    hev_results r;
    if (hev_vehicle_load_by_name(vehicle, &veh, &err) != HEV_OK ||
        launch_cycle(v_kmh, ramp_s, 10.0, &cyc, &err) != HEV_OK ||
        hev_sim_create(veh, &cyc, &opt, &sim, &err) != HEV_OK || hev_sim_run(sim, &r, &err) != HEV_OK) {
        rc = cli_fail(&err);
        goto done;
    }
    if (!j)
        printf("  %s, 0 -> %.0f km/h in %.0f s, dynamic at %.0f ms:\n", vehicle, v_kmh, ramp_s,
               LAUNCH_DT * 1e3);
    hev_sim_series s = hev_sim_get_series(sim);
    report(j, veh, &s, &r);
    if (csv) {
        if (hev_sim_write_csv(sim, csv, &err) != HEV_OK) {
            rc = cli_fail(&err);
            goto done;
        }
        char png[1024], title[160];
        snprintf(png, sizeof png, "%.*s.png", (int)(strlen(csv) - 4), csv);
        snprintf(title, sizeof title, "%s: a launch, dynamic run (%s)", vehicle,
                 veh->has_torque_converter ? "engine states, converter, shifts"
                                           : "engine start by MG1, engine states");
        const plot_opts po = {png, NULL, "time_s", panels, title};
        rc = cli_plot_csv(csv, &po);
    }
done:
    hev_sim_free(sim);
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
    return rc;
}

int ex_launch(const cli_opts *o)
{
    char start[1024] = "";
    if (o->out) {
        size_t n = strlen(o->out);
        if (n < 5 || strcmp(o->out + n - 4, ".csv"))
            return cli_usage_error("example launch: --out needs a FILE.csv (FILE-start.csv and the "
                                   ".png figures are written beside it)");
        snprintf(start, sizeof start, "%.*s-start.csv", (int)(n - 4), o->out);
    }
    cJSON *j = o->json ? cJSON_CreateObject() : NULL;
    int rc = one_launch("conventional", 100.0, 12.0, o->out,
                        "speed_mps+speed_trace_mps,engine_speed_rpm+pump_speed_rpm+turbine_speed_rpm,"
                        "gear,engine_torque_nm,engine_state",
                        j);
    if (rc == CLI_EXIT_OK)
        rc = one_launch("power-split", 90.0, 25.0, o->out ? start : NULL,
                        "speed_mps+speed_trace_mps,engine_speed_rpm+generator_speed_rpm,"
                        "engine_state,engine_torque_nm+generator_torque_nm,store_power_w",
                        j);
    if (j) {
        if (rc == CLI_EXIT_OK)
            cli_print_json(j);
        else
            cJSON_Delete(j);
    }
    return rc;
}
