/* cmd_run.c - `hevsim run VEHICLE --cycle CYCLE [--forward] [--ems NAME]
** [--dt S] [--soc S] [--cold | --engine-temp-c T] [--out results.csv]
** [--plot FIG.svg] [--json]`. */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_opt.h"
#include "cli_out.h"
#include "hevsim/cycle.h"
#include "hevsim/label.h"
#include "hevsim/results_json.h"
#include "hevsim/sim.h"
#include "hevsim/soc_correct.h"
#include "hevsim/units.h"
#include "hevsim/vehicle.h"
#include "plot.h"
#include "run_util.h"

/* The library's results JSON (results_json.h) with the run's context. NULL
** when out of memory (message printed). */
char *cli_results_json_text(const hev_vehicle *veh, const char *cycle, const char *ems,
                            hev_sim_mode mode, const hev_results *r)
{
    hev_json_options jo = hev_json_options_default();
    jo.vehicle = veh;
    jo.cycle = cycle;
    jo.ems = ems;
    jo.mode = mode;
    hev_error err;
    char *s = hev_results_to_json(r, &jo, &err);
    if (!s)
        cli_fail_run(&err);
    return s;
}

cJSON *cli_results_json(const hev_vehicle *veh, const char *cycle, const char *ems,
                        hev_sim_mode mode, const hev_results *r)
{
    char *s = cli_results_json_text(veh, cycle, ems, mode, r);
    cJSON *o = s ? cJSON_Parse(s) : NULL;
    hev_free(s);
    return o;
}

void cli_results_print(const hev_vehicle *veh, const char *cycle, const char *ems, hev_sim_mode mode,
                       const hev_results *r)
{
    printf("vehicle %s (%s) on %s, %s%s, dt %g s, energy management %s\n", veh->name,
           hev_arch_name(veh->arch), cycle, cli_mode_name(mode),
           mode == HEV_SIM_DYNAMIC ? "" : "-looking", r->dt, ems);
    printf("  distance            %10.3f km (trace %.3f km)\n", r->distance_m / 1e3,
           r->distance_trace_m / 1e3);
    if (veh->has_engine) {
        printf("  fuel                %10.4f L  (%.4f kg)\n", r->fuel_l, r->fuel_kg);
        printf("  fuel economy        %10.3f L/100 km  %.1f mpg (US)\n", r->fuel_l_per_100km,
               r->mpg_us);
        printf("  SOC-corrected       %10.3f L/100 km\n", r->fuel_l_per_100km_soc_corrected);
        const double gge = hev_results_mpgge(r, veh);
        if (isfinite(gge))
            printf("  gasoline equivalent %10.2f mpgge (%g kWh of fuel per gallon%s)\n", gge,
                   HEV_KWH_PER_GGE, (r->soc_correction == HEV_SOCCOR_ITERATED || r->soc_correction == HEV_SOCCOR_LINEAR)
                       ? "; the charge-balanced fuel"
                       : "");
        printf("  CO2                 %10.1f g/km\n", r->co2_g_per_km);
        printf("  CO / HC / NOx / PM  %10.4f / %.4f / %.4f / %.5f g/km\n",
               r->emis_g_per_km[HEV_SPECIES_CO], r->emis_g_per_km[HEV_SPECIES_HC],
               r->emis_g_per_km[HEV_SPECIES_NOX], r->emis_g_per_km[HEV_SPECIES_PM]);
        printf("  engine on           %10.1f s, %d starts\n", r->engine_on_s, r->engine_starts);
        printf("  engine coolant      %10.1f -> %.1f degC (%s start",
               r->engine_temp_initial - HEV_CELSIUS_K, r->engine_temp_final - HEV_CELSIUS_K,
               r->cold_start ? "cold" : "hot");
        if (r->cold_start)
            printf(", cold penalty %.4f L",
                   r->cold_fuel_extra_kg / veh->engine.fuel.density_kg_per_l);
        printf(")\n");
        if (r->map_extrapolated_s > 0.0)
            printf("  fuel map            extrapolated above its top power row for %.1f s\n",
                   r->map_extrapolated_s);
    }
    if (veh->has_store) {
        printf("  SOC                 %10.4f -> %.4f (min %.4f, max %.4f)\n", r->soc_initial,
               r->soc_final, r->soc_min, r->soc_max);
        printf("  store energy out    %10.1f Wh/km\n", r->elec_wh_per_km);
        printf("  store current       %10.1f ... %.1f A (> 0 charges)\n", r->store_current_min_a,
               r->store_current_max_a);
        printf("  store voltage       %10.1f ... %.1f V\n", r->store_voltage_min_v,
               r->store_voltage_max_v);
        printf("  store temperature   %10.2f -> %.2f degC (max %.2f)\n",
               r->store_temp_initial - HEV_CELSIUS_K, r->store_temp_final - HEV_CELSIUS_K,
               r->store_temp_max - HEV_CELSIUS_K);
    }
    if (veh->has_engine) {
        printf("  engine power range  %10.1f ... %.1f kW while on\n", r->engine_power_min_w / 1e3,
               r->engine_power_max_w / 1e3);
        printf("  engine states       off %.1f s, cranking %.2f s, idle %.1f s, on %.1f s; "
               "starts cost %.2f g fuel, %.1f kJ crank energy\n",
               r->engine_state_s[0], r->engine_state_s[1], r->engine_state_s[2],
               r->engine_state_s[3], r->engine_start_fuel_g, r->engine_start_energy_j / 1e3);
    }
    if (veh->has_motor)
        printf("  bus demand range    %10.1f ... %.1f kW (motor + accessories)\n",
               r->bus_demand_min_w / 1e3, r->bus_demand_max_w / 1e3);
    if (veh->has_gearbox)
        printf("  gear shifts         %10d\n", r->gear_shifts);
    if (r->motor_syncs > 0)
        printf("  motor syncs         %10d, %.2f s without traction (clutch mode changes)%s\n",
               r->motor_syncs, r->motor_sync_s,
               r->motor_sync_forced > 0 ? "; some closed on a speed difference" : "");
    printf("  time in mode       ");
    for (int i = 0; i < HEV_MODE_COUNT; ++i)
        if (r->time_in_mode_s[i] > 0.0)
            printf(" %s %.0f s", hev_mode_name((hev_mode)i), r->time_in_mode_s[i]);
    printf("\n");
    if (r->infeasible_s > 0.0)
        printf("  demand not met      %10.1f s (the vehicle fell behind the trace)\n",
               r->infeasible_s);
    if (r->store_depleted_s >= 0.0)
        printf("  store depleted      at t = %.1f s (the demand went unmet from then on; %.1f kJ "
               "of accessory load shed)\n", r->store_depleted_s, r->accessory_unmet_j / 1e3);
    printf("  trace               %s (%d samples outside the EPA band, largest shortfall "
           "%.2f m/s, distance error %.1f m)\n",
           r->trace_miss ? "MISSED" : "followed", r->trace_miss_samples,
           r->max_speed_shortfall_mps, r->distance_error_m);
    const hev_audit *a = &r->audit;
    printf("  energy audit        fuel %.1f kJ + store %.1f kJ + starter %.1f kJ = road %.1f kJ "
           "(aero %.1f, rolling %.1f, grade %.1f) + kinetic %.1f kJ + rotating %.1f kJ + losses "
           "%.1f kJ; residual %.2e\n",
           a->fuel_j / 1e3, a->store_j / 1e3, a->starter_j / 1e3,
           (a->aero_j + a->rolling_j + a->grade_j) / 1e3, a->aero_j / 1e3, a->rolling_j / 1e3,
           a->grade_j / 1e3, a->kinetic_j / 1e3, a->rotating_j / 1e3,
           (a->loss_engine_j + a->loss_generator_j + a->loss_motor_j + a->loss_transmission_j +
            a->loss_converter_j + a->loss_final_drive_j + a->loss_brake_j + a->loss_store_j +
            a->accessory_j) / 1e3,
           a->residual_rel);
    printf("    losses kJ: engine %.1f, generator %.1f, motor %.1f, transmission %.1f, "
           "converter %.1f, final drive %.1f, brakes %.1f, store %.1f, accessories %.1f\n",
           a->loss_engine_j / 1e3, a->loss_generator_j / 1e3, a->loss_motor_j / 1e3,
           a->loss_transmission_j / 1e3, a->loss_converter_j / 1e3, a->loss_final_drive_j / 1e3,
           a->loss_brake_j / 1e3, a->loss_store_j / 1e3, a->accessory_j / 1e3);
}

cli_opt cli_run_dt_opt(double *dt)
{
    return (cli_opt){.name = "dt", .kind = CLI_OPT_DOUBLE, .d = dt, .lo = 0.0, .hi = 10.0,
                     .flags = CLI_OPT_OPEN_LO, .bad = " needs a step in (0, 10] s, got '%s'",
                     .unit = "s", .def = "1 backward, 0.1 forward, 0.01 dynamic",
                     .help = "time step"};
}

cli_opt cli_cycle_opt(const char **cycle)
{
    return (cli_opt){.name = "cycle", .kind = CLI_OPT_STRING, .s = cycle, .unit = "NAME|FILE",
                     .def = "udds", .help = "drive cycle"};
}

cli_opt cli_ems_opt(const char **ems)
{
    return (cli_opt){.name = "ems", .kind = CLI_OPT_STRING, .s = ems, .unit = "NAME",
                     .def = "the vehicle's", .help = "energy management strategy"};
}

cli_opt cli_soc_opt(double *soc)
{
    return (cli_opt){.name = "soc", .kind = CLI_OPT_DOUBLE, .d = soc, .lo = 0.0, .hi = 1.0,
                     .bad = " needs a fraction in [0, 1], got '%s'", .unit = "fraction",
                     .def = "the vehicle's", .help = "initial state of charge"};
}

cli_opt cli_forward_opt(bool *forward)
{
    return (cli_opt){.name = "forward", .kind = CLI_OPT_FLAG, .b = forward,
                     .help = "forward-looking simulation (driver model) instead of backward"};
}

int cli_mode_check(const char *cmd, bool forward, bool dynamic)
{
    if (forward && dynamic)
        return cli_usage_error("%s: give --forward or --dynamic, not both (a dynamic run is "
                               "forward-looking)", cmd);
    return -1;
}

cli_optspec cli_vehicle_spec(const char *cmd, const cli_opt *opts)
{
    return (cli_optspec){.cmd = cmd, .opts = opts, .min_pos = 1, .max_pos = 1,
                         .too_few = "give a vehicle (name or file; see 'hevsim list')"};
}

cli_opt cli_dynamic_opt(bool *dynamic)
{
    return (cli_opt){.name = "dynamic", .kind = CLI_OPT_FLAG, .b = dynamic,
                     .help = "dynamic simulation: forward, with the engine's start, idle and "
                             "inertia, the converter and the shift controller in the loop "
                             "(docs/dynamic.md)"};
}

hev_sim_mode cli_mode(bool forward, bool dynamic)
{
    return dynamic ? HEV_SIM_DYNAMIC : forward ? HEV_SIM_FORWARD : HEV_SIM_BACKWARD;
}

const char *cli_mode_name(hev_sim_mode mode)
{
    return mode == HEV_SIM_DYNAMIC ? "dynamic" : mode == HEV_SIM_FORWARD ? "forward" : "backward";
}

double cli_default_dt(hev_sim_mode mode)
{
    return mode == HEV_SIM_DYNAMIC ? 0.01 : mode == HEV_SIM_FORWARD ? 0.1 : 1.0;
}

/* run --plot FIG: the format is checked as the option is met (the rest of
** the path before the run, cli_out.h). */
static int plot_opt(const cli_opt *opt, const char *value)
{
    if (!cli_plot_format_ok(value))
        return cli_usage_error("run: --plot '%s': give a .svg, .png or .pdf file", value);
    *(const char **)opt->ctx = value;
    return CLI_EXIT_OK;
}

/*
** The options of run, balance and bench (cmd): one table, --plot for run
** only; balance refuses --out after the parse. Returns -1 when parsed, else
** the exit code (message printed).
*/
static int run_parse(int argc, char **argv, cli_run_args *a, const char *cmd)
{
    memset(a, 0, sizeof *a);
    a->dt = -1.0;
    a->soc = -1.0;
    a->engine_temp_c = NAN; /* stays NAN unless given */
    cli_opt opts[] = {
        CLI_OPT_JSON_OUT(&a->o),
        cli_cycle_opt(&a->cycle),
        cli_forward_opt(&a->forward),
        cli_dynamic_opt(&a->dynamic),
        cli_ems_opt(&a->ems),
        cli_run_dt_opt(&a->dt),
        cli_soc_opt(&a->soc),
        {.name = "cold", .kind = CLI_OPT_FLAG, .b = &a->cold,
         .help = "engine coolant starts at the vehicle's ambient temperature"},
        {.name = "engine-temp-c", .kind = CLI_OPT_DOUBLE, .d = &a->engine_temp_c,
         .lo = -HEV_CELSIUS_K, .hi = 500.0, .flags = CLI_OPT_OPEN_LO,
         .bad = " needs a temperature in degC above absolute zero and <= 500, got '%s'",
         .unit = "degC", .def = "hot (the engine's own warm temperature)",
         .help = "engine coolant start temperature"},
        {.name = "runs", .kind = CLI_OPT_INT, .i = &a->runs, .lo = 1, .hi = CLI_BENCH_MAX_RUNS,
         .bad = " needs a whole number of runs in [1, " CLI_STR(CLI_BENCH_MAX_RUNS) "], got '%s'",
         .def = "about 1 s of runs",
         .help = "bench: repetitions"},
        {.name = "plot", .kind = CLI_OPT_CALL, .ctx = &a->plot, .call = plot_opt,
         .unit = "FIG.svg|.png|.pdf", .help = "draw the run's series"}, /* run only */
    };
    /* the table of cmd: --plot for run only, --runs for bench only; --out
    ** is run's (balance and bench refuse it with their own message) */
    const bool is_run = !strcmp(cmd, "run"), is_bench = !strcmp(cmd, "bench");
    cli_opt table[sizeof opts / sizeof opts[0] + 1];
    size_t n = 0;
    for (size_t i = 0; i < sizeof opts / sizeof opts[0]; ++i) {
        if ((!strcmp(opts[i].name, "plot") && !is_run) ||
            (!strcmp(opts[i].name, "runs") && !is_bench))
            continue;
        table[n] = opts[i];
        if (!strcmp(opts[i].name, "out") && !is_run)
            table[n].flags |= CLI_OPT_HIDDEN;
        if (!strcmp(opts[i].name, "out"))
            table[n].unit = "FILE.csv", table[n].help = "write the time series as CSV";
        ++n;
    }
    table[n] = (cli_opt){.name = NULL};
    const cli_optspec spec = cli_vehicle_spec(cmd, table);
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0)
        return rc;
    a->vehicle = pos.v[0];
    a->has_engine_temp = !isnan(a->engine_temp_c);
    if (a->cold && a->has_engine_temp)
        return cli_usage_error("%s: give --cold or --engine-temp-c, not both", cmd);
    if ((rc = cli_mode_check(cmd, a->forward, a->dynamic)) >= 0)
        return rc;
    if (!a->cycle)
        a->cycle = "udds";
    if (a->o.out && strcmp(cmd, "run") != 0)
        return cli_usage_error("%s: --out is not supported (use 'hevsim run')", cmd);
    return -1;
}

/* The largest sample spacing of the cycle's own trace, s. */
static double trace_step(const hev_cycle *c)
{
    double h = 0.0;
    for (int k = 1; k < c->n; ++k)
        h = fmax(h, c->t[k] - c->t[k - 1]);
    return h;
}

/*
** Warnings (stderr; the exit status is unchanged) for values the options
** accept but that lie outside what this vehicle or cycle makes sensible:
** an initial SOC outside the vehicle's own SOC window (the strategy spends
** the run steering back, and the SOC-corrected figure is found from
** inside the window anyway), --soc or a coolant temperature for a part the
** vehicle does not have, a step longer than the trace's own samples (the
** trace between them is not followed), a forward step above 1 s (the driver
** model's speed loop is tuned for 0.1 s).
*/
static void run_warnings(const char *cmd, const cli_run_args *a, const hev_vehicle *veh,
                         const hev_cycle *cyc)
{
    if (a->soc >= 0.0 && !veh->has_store)
        fprintf(stderr, "hevsim: %s: warning: %s has no store; --soc %g is not used\n", cmd,
                veh->name, a->soc);
    else if (a->soc >= 0.0 && (a->soc < veh->soc_min || a->soc > veh->soc_max))
        fprintf(stderr, "hevsim: %s: warning: --soc %g is outside %s's SOC window %.2f-%.2f "
                        "(the energy management steers back into it)\n",
                cmd, a->soc, veh->name, veh->soc_min, veh->soc_max);
    if ((a->cold || a->has_engine_temp) && !veh->has_engine)
        fprintf(stderr, "hevsim: %s: warning: %s has no engine; --%s is not used\n", cmd,
                veh->name, a->cold ? "cold" : "engine-temp-c");
    const double h = trace_step(cyc);
    if (a->dt > 0.0 && h > 0.0 && a->dt > h * (1.0 + 1e-9))
        fprintf(stderr, "hevsim: %s: warning: --dt %g s is longer than the cycle's own samples "
                        "(%g s): the trace between steps is not followed\n", cmd, a->dt, h);
    if (a->forward && a->dt > 1.0)
        fprintf(stderr, "hevsim: %s: warning: --dt %g s with --forward: the driver model is "
                        "made for steps of about 0.1 s\n", cmd, a->dt);
    if (a->dynamic && a->dt > 0.05)
        fprintf(stderr, "hevsim: %s: warning: --dt %g s with --dynamic: the engine's start "
                        "and the shifts last tenths of a second; steps of 0.01 s resolve them\n",
                cmd, a->dt);
}

hev_sim_options cli_sim_options(bool forward, bool dynamic, double dt, const char *ems,
                                double soc)
{
    hev_sim_options opt = hev_sim_options_default();
    opt.mode = cli_mode(forward, dynamic);
    opt.dt = dt > 0.0 ? dt : cli_default_dt(opt.mode);
    opt.ems = ems;
    opt.soc_initial = soc;
    return opt;
}

int cli_run_begin(int argc, char **argv, const char *cmd, cli_run_args *a, hev_vehicle **veh,
                  hev_cycle *cyc, hev_sim_options *opt)
{
    *veh = NULL;
    int rc = run_parse(argc, argv, a, cmd);
    if (rc >= 0)
        return rc;
    hev_error err;
    if (hev_vehicle_load_by_name(a->vehicle, veh, &err) != HEV_OK)
        return cli_fail_lookup(&err, CLI_NAME_VEHICLE, a->vehicle);
    memset(cyc, 0, sizeof *cyc);
    if (hev_cycle_load(a->cycle, cyc, &err) != HEV_OK) {
        hev_vehicle_free(*veh);
        *veh = NULL;
        return cli_fail_lookup(&err, CLI_NAME_CYCLE, a->cycle);
    }
    run_warnings(cmd, a, *veh, cyc);
    *opt = cli_sim_options(a->forward, a->dynamic, a->dt, a->ems, a->soc);
    if (a->cold)
        opt->engine_start_temp = (*veh)->temperature; /* the vehicle's ambient_temp_c */
    else if (a->has_engine_temp)
        opt->engine_start_temp = a->engine_temp_c + HEV_CELSIUS_K;
    return -1;
}

int cli_soc_correct(const hev_vehicle *veh, hev_sim *sim, hev_results *res)
{
    hev_error err;
    if (hev_sim_balance(sim, veh, res, &err) != HEV_OK)
        return cli_fail_run(&err); /* out of memory, a resource limit */
    return CLI_EXIT_OK;
}

const char *cli_ems_name(const hev_vehicle *veh, const char *ems)
{
    return ems ? ems : hev_ems_kind_name(veh->ems.kind);
}

int cli_run_sim(const hev_vehicle *veh, const hev_cycle *cyc, const hev_sim_options *opt,
                hev_sim **sim, hev_results *res)
{
    hev_error err;
    if (hev_sim_create(veh, cyc, opt, sim, &err) != HEV_OK)
        return cli_fail_lookup(&err, CLI_NAME_EMS, opt->ems);
    if (hev_sim_run(*sim, res, &err) != HEV_OK)
        return cli_fail_run(&err); /* e.g. a failed audit */
    return CLI_EXIT_OK;
}

/*
** run's output files: the series (--out) and the figure (--plot), checked
** before the run (cli_out.h). *k_csv / *k_fig: their places in outs, -1 when
** not asked for. Returns CLI_EXIT_OK or the exit status (message printed).
*/
static int run_outputs(const cli_run_args *a, cli_outset *outs, int *k_csv, int *k_fig)
{
    cli_out_init(outs, "run");
    *k_csv = *k_fig = -1;
    int rc = CLI_EXIT_OK;
    if (a->o.out && (rc = cli_out_add(outs, "out", a->o.out, NULL)) == CLI_EXIT_OK)
        *k_csv = outs->n - 1;
    if (rc == CLI_EXIT_OK && a->plot &&
        (rc = cli_out_add(outs, "plot", a->plot, cli_out_fig_exts)) == CLI_EXIT_OK)
        *k_fig = outs->n - 1;
    return rc;
}

/* Writes the asked-for outputs of the run under their temporary names. */
static int run_write(const cli_run_args *a, const hev_sim *sim, const cli_outset *outs,
                     int k_csv, int k_fig, const hev_vehicle *veh, const char *cycle)
{
    hev_error err;
    const char *csv = k_csv >= 0 ? cli_out_tmp(outs, k_csv) : NULL;
    if (csv && hev_sim_write_csv(sim, csv, &err) != HEV_OK) {
        snprintf(err.file, sizeof err.file, "%s", a->o.out); /* the name asked for */
        return cli_fail(&err);
    }
    if (k_fig >= 0)
        return cli_plot_run(sim, csv, a->plot, cli_out_tmp(outs, k_fig), veh->name, cycle,
                            cli_ems_name(veh, a->ems), cli_mode_name(cli_mode(a->forward, a->dynamic)));
    return CLI_EXIT_OK;
}

int cmd_run(int argc, char **argv)
{
    cli_run_args a;
    hev_vehicle *veh;
    hev_cycle cyc;
    hev_sim_options opt;
    int rc = cli_run_begin(argc, argv, "run", &a, &veh, &cyc, &opt);
    if (rc >= 0)
        return rc;
    hev_sim *sim = NULL;
    hev_results res;
    cli_outset outs;
    int k_csv, k_fig;
    if ((rc = run_outputs(&a, &outs, &k_csv, &k_fig)) != CLI_EXIT_OK ||
        (rc = cli_run_sim(veh, &cyc, &opt, &sim, &res)) != CLI_EXIT_OK ||
        (rc = run_write(&a, sim, &outs, k_csv, k_fig, veh, cyc.name)) != CLI_EXIT_OK)
        goto done;
    if ((rc = cli_soc_correct(veh, sim, &res)) != CLI_EXIT_OK ||
        (rc = cli_out_commit(&outs)) != CLI_EXIT_OK)
        goto done;
    if (a.o.json) {
        char *js = cli_results_json_text(veh, cyc.name, cli_ems_name(veh, a.ems), opt.mode, &res);
        if (!js) {
            rc = CLI_EXIT_FAIL;
            goto done;
        }
        puts(js);
        hev_free(js);
    } else
        cli_results_print(veh, cyc.name, cli_ems_name(veh, a.ems), opt.mode, &res);
done:
    if (rc != CLI_EXIT_OK)
        cli_out_abort(&outs);
    hev_sim_free(sim);
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
    return rc;
}
