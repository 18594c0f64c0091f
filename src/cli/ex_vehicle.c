/*
** ex_vehicle.c - the seed's whole-vehicle examples:
**   3.3  the series HEV (data/vehicles/seed-series.yaml) on UDDS: fuel
**        economy, bus demand range (motor + accessories: what Fig. 3.9 calls the engine-shaft demand), operating line
**        (Fig. 3.10); the seed's 1.06 L / 12 km = 8.85 L/100 km. The file's
**        line is a calibration toward 8.85; the best-BSFC line's result is
**        reported beside it;
**   3.4  the traction motor's bus current over US06 at 375 V with Table 3.2
**        efficiencies (Eqs. 3.35-3.36), from the series vehicle's motor
**        speed and demand-torque trace (Figs 3.14-3.15); Fig. 3.17 shows
**        about -150...+200 A.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "examples.h"
#include "hevsim/csv.h"
#include "hevsim/cycle.h"
#include "hevsim/io.h"
#include "hevsim/motor.h"
#include "hevsim/sim.h"
#include "hevsim/units.h"
#include "hevsim/vehicle.h"
#include "run_util.h"

#define SEED_3_3_L_PER_100KM 8.85

static int load_vc(const char *vname, const char *cname, hev_vehicle **veh, hev_cycle *cyc)
{
    hev_error err;
    memset(cyc, 0, sizeof *cyc);
    if (hev_vehicle_load_by_name(vname, veh, &err) != HEV_OK)
        return cli_fail(&err);
    if (hev_cycle_load(cname, cyc, &err) != HEV_OK) {
        hev_vehicle_free(*veh);
        return cli_fail(&err);
    }
    return -1;
}

/* One UDDS run of the series HEV with its current operating line (ems: a
** strategy name, NULL = the vehicle's own): results
** SOC-corrected, the line sampled at 0, 5, ..., 45 kW (rpm); the series CSV
** written to out when given. Returns CLI_EXIT_OK or the exit status
** (message printed). */
static int run_line(hev_vehicle *veh, const hev_cycle *cyc, const char *ems, const char *out,
                    hev_results *r, double line_rpm[10])
{
    hev_sim_options opt = hev_sim_options_default();
    opt.ems = ems;
    hev_sim *sim = NULL;
    hev_error err;
    int rc = cli_run_sim(veh, cyc, &opt, &sim, r);
    if (rc == CLI_EXIT_OK && out && hev_sim_write_csv(sim, out, &err) != HEV_OK)
        rc = cli_fail(&err);
    if (rc == CLI_EXIT_OK)
        cli_soc_correct(veh, sim, r);
    hev_sim_free(sim);
    for (int i = 0; i <= 9; ++i)
        line_rpm[i] = hev_table1d_eval(&veh->op_line, 5e3 * i) * HEV_RADS_TO_RPM;
    return rc;
}

static cJSON *json_line(cJSON *j, const char *key, const double rpm[10])
{
    cJSON *ol = cJSON_AddArrayToObject(j, key);
    for (int i = 0; i <= 9; ++i) {
        cJSON *pt = cJSON_CreateObject();
        cli_json_num(pt, "power_w", 5e3 * i);
        cli_json_num(pt, "speed_rpm", rpm[i]);
        cJSON_AddItemToArray(ol, pt);
    }
    return ol;
}

static void print_line(const char *label, const double rpm[10])
{
    printf("  %s:\n    power kW :", label);
    for (int i = 0; i <= 9; ++i)
        printf(" %5.0f", 5.0 * i);
    printf("\n    speed rpm:");
    for (int i = 0; i <= 9; ++i)
        printf(" %5.0f", rpm[i]);
    printf("\n");
}

/* Example 3.3's results: r with the vehicle file's line (a calibration
** when given there), b with the best-BSFC line of the map, same strategy;
** t with that line and the thermostat (engine only at its best point). */
static void print_3_3(const hev_vehicle *veh, bool calibrated, const hev_results *r,
                      const double *rl, const hev_results *b, const double *bl,
                      const hev_results *t, bool json)
{
    double dev = r->fuel_l_per_100km / SEED_3_3_L_PER_100KM - 1.0;
    if (json) {
        cJSON *j = cJSON_CreateObject();
        cli_json_num(j, "fuel_l_per_100km", r->fuel_l_per_100km);
        cli_json_num(j, "fuel_l_per_100km_soc_corrected", r->fuel_l_per_100km_soc_corrected);
        cli_json_num(j, "fuel_l", r->fuel_l);
        cli_json_num(j, "distance_km", r->distance_m / 1e3);
        cli_json_num(j, "bus_demand_min_w", r->bus_demand_min_w);
        cli_json_num(j, "bus_demand_max_w", r->bus_demand_max_w);
        cli_json_num(j, "soc_initial", r->soc_initial);
        cli_json_num(j, "soc_final", r->soc_final);
        cli_json_num(j, "seed_fuel_l_per_100km", SEED_3_3_L_PER_100KM);
        cli_json_num(j, "deviation_rel", dev);
        cli_json_num(j, "audit_residual_rel", r->audit.residual_rel);
        cJSON_AddBoolToObject(j, "operating_line_calibrated", calibrated);
        json_line(j, "operating_line", rl);
        cJSON *bj = cJSON_AddObjectToObject(j, "best_bsfc_line");
        cli_json_num(bj, "fuel_l_per_100km", b->fuel_l_per_100km);
        cli_json_num(bj, "fuel_l_per_100km_soc_corrected", b->fuel_l_per_100km_soc_corrected);
        cli_json_num(bj, "fuel_l", b->fuel_l);
        cli_json_num(bj, "soc_final", b->soc_final);
        cli_json_num(bj, "bus_demand_min_w", b->bus_demand_min_w);
        cli_json_num(bj, "bus_demand_max_w", b->bus_demand_max_w);
        cli_json_num(bj, "audit_residual_rel", b->audit.residual_rel);
        json_line(bj, "operating_line", bl);
        cJSON *tj = cJSON_AddObjectToObject(bj, "thermostat");
        cli_json_num(tj, "fuel_l_per_100km", t->fuel_l_per_100km);
        cli_json_num(tj, "fuel_l_per_100km_soc_corrected", t->fuel_l_per_100km_soc_corrected);
        cli_json_num(tj, "soc_final", t->soc_final);
        cli_print_json(j);
        return;
    }
    printf("Series HEV (%s) on UDDS, backward-looking, %s\n", veh->name,
           hev_ems_kind_name(veh->ems.kind));
    printf("  %s line: fuel %.3f L over %.2f km = %.2f L/100 km (%+.1f %% vs the seed's 8.85); "
           "SOC %.3f -> %.3f, SOC-corrected %.2f L/100 km\n",
           calibrated ? "calibrated" : "best-BSFC", r->fuel_l, r->distance_m / 1e3,
           r->fuel_l_per_100km, 100.0 * dev, r->soc_initial, r->soc_final,
           r->fuel_l_per_100km_soc_corrected);
    printf("  best-BSFC line of Table 3.1, same strategy: fuel %.3f L = %.2f L/100 km; "
           "SOC %.3f -> %.3f, SOC-corrected %.2f L/100 km\n",
           b->fuel_l, b->fuel_l_per_100km, b->soc_initial, b->soc_final,
           b->fuel_l_per_100km_soc_corrected);
    printf("  best-BSFC line with the thermostat (engine only at its best point): "
           "%.2f L/100 km, SOC-corrected %.2f L/100 km\n",
           t->fuel_l_per_100km, t->fuel_l_per_100km_soc_corrected);
    printf("  bus demand (motor + accessories; Fig. 3.9's engine-shaft demand): %.1f ... %.1f kW\n",
           r->bus_demand_min_w / 1e3, r->bus_demand_max_w / 1e3);
    print_line(calibrated ? "operating line used (Fig. 3.10, a CALIBRATION given in the vehicle "
                            "file: set to land near the seed's 8.85)"
                          : "operating line used (Fig. 3.10, best BSFC of the map)",
               rl);
    print_line("best-BSFC operating line of the map", bl);
    printf("  energy audit residual %.2e / %.2e (relative)\n", r->audit.residual_rel,
           b->audit.residual_rel);
}

/*
** Example 3.3: the vehicle file's operating line is a calibration (Fig.
** 3.10's curve did not survive the extraction; docs/vehicles.md); the run
** is repeated with the best-BSFC line the map implies (the file's line
** dropped, the vehicle re-prepared), which for the same shaft powers is the
** fuel-optimal line, and both are reported. --out: the calibrated run's series.
*/
int ex_series_udds(const cli_opts *o)
{
    hev_vehicle *veh = NULL;
    hev_cycle cyc;
    int rc = load_vc("seed-series", "udds", &veh, &cyc);
    if (rc >= 0)
        return rc;
    hev_results r, b, t;
    double rl[10], bl[10], tl[10];
    hev_error err;
    const bool calibrated = veh->op_line_given;
    if ((rc = run_line(veh, &cyc, NULL, o->out, &r, rl)) != CLI_EXIT_OK)
        goto done;
    veh->op_line_given = false;
    if (hev_vehicle_prepare(veh, &err) != HEV_OK) {
        rc = cli_fail(&err);
        goto done;
    }
    if ((rc = run_line(veh, &cyc, NULL, NULL, &b, bl)) != CLI_EXIT_OK ||
        (rc = run_line(veh, &cyc, "thermostat", NULL, &t, tl)) != CLI_EXIT_OK)
        goto done;
    print_3_3(veh, calibrated, &r, rl, &b, bl, &t, o->json);
    rc = CLI_EXIT_OK;
done:
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
    return rc;
}

/* Example 3.4's series, one value a second of the resampled cycle. */
typedef struct bus_trace {
    int n;
    double *w, *tau, *cur, *pe, *tq; /* motor speed, demand torque, bus current, power, torque */
    unsigned char *lim;              /* 1: clipped to the envelope */
    double wmax, tmin, tmax, imin, imax;
    int nlim;
} bus_trace;

static void trace_free(bus_trace *t)
{
    free(t->w);
    free(t->tau);
    free(t->cur);
    free(t->pe);
    free(t->tq);
    free(t->lim);
}

/*
** The motor's speed and demand torque from the trace: wheel demand of each
** step (road load + inertia, Section 7) reflected through the final drive
** (Figs 3.14-3.15); Eqs. 3.35-3.36 then clip it to the envelope and give the
** bus current at vbus. Returns CLI_EXIT_OK or the exit status, message
** printed (t to be freed).
*/
static int trace_run(const hev_vehicle *veh, const hev_cycle *cyc, double vbus, bus_trace *t)
{
    const int n = t->n = cyc->n - 1;
    t->w = calloc((size_t)n, sizeof *t->w);
    t->tau = calloc((size_t)n, sizeof *t->tau);
    t->cur = calloc((size_t)n, sizeof *t->cur);
    t->pe = calloc((size_t)n, sizeof *t->pe);
    t->tq = calloc((size_t)n, sizeof *t->tq);
    t->lim = calloc((size_t)n, 1);
    if (!t->w || !t->tau || !t->cur || !t->pe || !t->tq || !t->lim)
        return cli_nomem("example 3.4", "the bus-current trace");
    for (int k = 0; k < n; ++k) {
        hev_demand d;
        hev_demand_from_speeds(veh, k * 1.0, 1.0, cyc->v[k], cyc->v[k + 1], 0.0, &d);
        t->w[k] = veh->motor_ratio * hev_driveline_shaft_speed(&veh->driveline, d.v);
        t->tau[k] =
            hev_driveline_shaft_torque(&veh->driveline, d.wheel_torque) / veh->motor_ratio;
        if (t->w[k] > t->wmax)
            t->wmax = t->w[k];
        if (t->tau[k] < t->tmin)
            t->tmin = t->tau[k];
        if (t->tau[k] > t->tmax)
            t->tmax = t->tau[k];
    }
    hev_status s = hev_motor_bus_current_trace(&veh->motor, n, t->w, t->tau, vbus, t->cur,
                                               t->pe, t->tq, t->lim);
    if (s != HEV_OK) {
        fprintf(stderr, "hevsim: example 3.4: bus current trace: %s\n", hev_status_str(s));
        return cli_exit_status(s, true);
    }
    for (int k = 0; k < n; ++k) {
        if (t->cur[k] < t->imin)
            t->imin = t->cur[k];
        if (t->cur[k] > t->imax)
            t->imax = t->cur[k];
        t->nlim += t->lim[k] ? 1 : 0;
    }
    return CLI_EXIT_OK;
}

/* --out: the series as CSV. */
static int trace_write_csv(const char *path, const bus_trace *t)
{
    hev_outfile f;
    hev_error err;
    if (hev_outfile_open(&f, path, &err) != HEV_OK)
        return cli_fail(&err);
    const hev_csv_meta m = {"seed traction motor (example 3.4)", "us06", "backward", NULL, 1.0};
    hev_csv_write_meta(f.f, &m);
    fprintf(f.f, "time_s,motor_speed_rpm,torque_demand_nm,torque_nm,elec_power_w,"
                 "bus_current_a,limited\n");
    for (int k = 0; k < t->n; ++k)
        fprintf(f.f, "%d,%.6g,%.6g,%.6g,%.6g,%.6g,%d\n", k, t->w[k] * HEV_RADS_TO_RPM, t->tau[k],
                t->tq[k], t->pe[k], t->cur[k], t->lim[k] ? 1 : 0);
    if (hev_outfile_commit(&f, &err) != HEV_OK)
        return cli_fail(&err);
    return CLI_EXIT_OK;
}

/* The key figures as JSON or text. */
static void trace_print(const hev_vehicle *veh, double vbus, const bus_trace *t, bool json)
{
    if (json) {
        cJSON *j = cJSON_CreateObject();
        cli_json_num(j, "current_min_a", t->imin);
        cli_json_num(j, "current_max_a", t->imax);
        cli_json_num(j, "bus_voltage_v", vbus);
        cli_json_num(j, "motor_speed_max_rpm", t->wmax * HEV_RADS_TO_RPM);
        cli_json_num(j, "torque_demand_min_nm", t->tmin);
        cli_json_num(j, "torque_demand_max_nm", t->tmax);
        cJSON_AddNumberToObject(j, "limited_steps", t->nlim);
        cJSON_AddNumberToObject(j, "steps", t->n);
        cli_print_json(j);
        return;
    }
    printf("Traction motor of %s on US06 at %.0f V (Eqs. 3.35-3.36, Table 3.2)\n", veh->name,
           vbus);
    printf("  motor speed 0 ... %.0f rpm (Fig. 3.14); demand torque %.0f ... %.0f N*m "
           "(Fig. 3.15), clipped to the envelope in %d of %d s\n",
           t->wmax * HEV_RADS_TO_RPM, t->tmin, t->tmax, t->nlim, t->n);
    printf("  bus current %.1f ... %.1f A (Fig. 3.17: about -150 ... +200 A)\n", t->imin,
           t->imax);
}

int ex_series_us06_current(const cli_opts *o)
{
    hev_vehicle *veh = NULL;
    hev_cycle raw, cyc;
    int rc = load_vc("seed-series", "us06", &veh, &raw);
    if (rc >= 0)
        return rc;
    memset(&cyc, 0, sizeof cyc);
    const double vbus = 375.0;
    bus_trace t = {0};
    hev_status s = hev_cycle_resample(&raw, 1.0, &cyc);
    if (s != HEV_OK) {
        fprintf(stderr, "hevsim: example 3.4: cannot resample US06: %s\n", hev_status_str(s));
        rc = cli_exit_status(s, true);
    } else if ((rc = trace_run(veh, &cyc, vbus, &t)) == CLI_EXIT_OK &&
             (!o->out || (rc = trace_write_csv(o->out, &t)) == CLI_EXIT_OK))
        trace_print(veh, vbus, &t, o->json);
    trace_free(&t);
    hev_cycle_free(&cyc);
    hev_cycle_free(&raw);
    hev_vehicle_free(veh);
    return rc;
}
