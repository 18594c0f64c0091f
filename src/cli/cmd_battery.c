/*
** cmd_battery.c - `hevsim battery FILE [peak-power|round-trip|summary]
** [--soc S] [--temp-c T] [--c-rate C] [--pulse-s P] [--soc-lo A] [--soc-hi B]
** [--dt H] [--json]`: characterization of a battery pack by simulation.
** FILE is a `kind: battery` file (searched under data/ too) or "default" for
** the built-in Table 3.3 pack.
*/
#include <string.h>

#include "cli.h"
#include "cli_opt.h"
#include "hevsim/battery.h"
#include "hevsim/units.h"

typedef struct battery_args {
    cli_opts o;
    const char *file, *what;
    double soc, temp_c, c_rate, pulse, lo, hi, dt;
} battery_args;

/* The positional arguments: FILE, then report names (the last one counts). */
static int report_arg(int k, const char *arg)
{
    if (k == 0 || !strcmp(arg, "peak-power") || !strcmp(arg, "round-trip") ||
        !strcmp(arg, "summary"))
        return CLI_EXIT_OK;
    return cli_usage_error("battery: unknown report '%s' (peak-power, round-trip, summary)", arg);
}

/* Returns -1 when parsed, else the exit code (message printed). */
static int parse(int argc, char **argv, battery_args *a)
{
    *a = (battery_args){.what = "summary", .soc = 0.5, .temp_c = 25.0, .c_rate = 1.0,
                        .pulse = 10.0, .lo = 0.2, .hi = 0.8, .dt = 0.1};
    const cli_opt opts[] = {
        CLI_OPT_JSON_ONLY(&a->o), /* --out is refused below */
        {.name = "soc", .kind = CLI_OPT_DOUBLE, .d = &a->soc, .lo = 0.0, .hi = 1.0,
         .unit = "fraction", .def = "0.5", .help = "state of charge of the peak-power pulse"},
        {.name = "temp-c", .kind = CLI_OPT_DOUBLE, .d = &a->temp_c, .lo = -100.0, .hi = 200.0,
         .unit = "degC", .def = "25", .help = "cell temperature"},
        {.name = "c-rate", .kind = CLI_OPT_DOUBLE, .d = &a->c_rate, .lo = 1e-6, .hi = 1e3,
         .unit = "C", .def = "1", .help = "round-trip current (1C: the capacity in one hour)"},
        {.name = "pulse-s", .kind = CLI_OPT_DOUBLE, .d = &a->pulse, .lo = 1e-3, .hi = 1e5,
         .unit = "s", .def = "10", .help = "peak-power pulse length"},
        {.name = "soc-lo", .kind = CLI_OPT_DOUBLE, .d = &a->lo, .lo = 0.0, .hi = 1.0,
         .unit = "fraction", .def = "0.2", .help = "round trip: lower SOC"},
        {.name = "soc-hi", .kind = CLI_OPT_DOUBLE, .d = &a->hi, .lo = 0.0, .hi = 1.0,
         .unit = "fraction", .def = "0.8", .help = "round trip: upper SOC"},
        {.name = "dt", .kind = CLI_OPT_DOUBLE, .d = &a->dt, .lo = 1e-6, .hi = 100.0,
         .unit = "s", .def = "0.1", .help = "simulation step"},
        {.name = NULL},
    };
    const cli_optspec spec = {.cmd = "battery", .opts = opts, .min_pos = 1,
                              .too_few = "give a battery file (or 'default')", .max_pos = -1,
                              .check_pos = report_arg};
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0)
        return rc;
    a->file = pos.v[0];
    if (pos.n > 1)
        a->what = pos.v[pos.n - 1]; /* the last report named */
    if (!(a->hi > a->lo))
        return cli_usage_error("battery: --soc-hi must exceed --soc-lo");
    if (a->o.out)
        return cli_usage_error("battery: --out is not used by this command");
    return -1;
}

/* A report that failed with status s: the message and exit status (the
** options are checked, so a refusal of their combination is bad usage). */
static int report_failed(const char *what, hev_status s)
{
    fprintf(stderr, "hevsim: battery: %s: %s\n", what,
            s == HEV_ERR_ARG ? "bad arguments" : hev_status_str(s));
    return cli_exit_status(s, false);
}

/* The reports: each adds its figures to j (--json) or prints them. */
static int peak_power(const hev_battery_def *def, const battery_args *a, double T, cJSON *j)
{
    double pc, pd;
    hev_status s = hev_battery_peak_power(def, a->soc, T, a->pulse, a->dt, &pc, &pd);
    if (s != HEV_OK)
        return report_failed("peak-power", s);
    if (j) {
        cli_json_num(j, "pulse_s", a->pulse);
        cli_json_num(j, "p_charge_peak_kw", pc / HEV_KW);
        cli_json_num(j, "p_discharge_peak_kw", pd / HEV_KW);
    } else {
        printf("  %.0f-s pulse at SOC %.0f %%, %.1f degC (constant power, from rest)\n",
               a->pulse, 100 * a->soc, a->temp_c);
        printf("  peak charge power     %10.3f kW\n", pc / HEV_KW);
        printf("  peak discharge power  %10.3f kW\n", pd / HEV_KW);
    }
    return CLI_EXIT_OK;
}

static int round_trip(const hev_battery_def *def, const battery_args *a, double T, cJSON *j)
{
    hev_battery_round_trip_result r;
    hev_status s = hev_battery_round_trip(def, a->lo, a->hi, a->c_rate, T, a->dt, &r);
    if (s != HEV_OK)
        return report_failed("round-trip", s);
    if (j) {
        cli_json_num(j, "c_rate", a->c_rate);
        cli_json_num(j, "soc_lo", a->lo);
        cli_json_num(j, "soc_hi", a->hi);
        cli_json_num(j, "round_trip_efficiency", r.efficiency);
        cli_json_num(j, "energy_in_wh", r.e_in / HEV_WH_J);
        cli_json_num(j, "energy_out_wh", r.e_out / HEV_WH_J);
        cJSON_AddBoolToObject(j, "within_limits", r.limit_flags == 0);
    } else {
        printf("  %.2fC between SOC %.0f %% and %.0f %%, %.1f degC\n", a->c_rate, 100 * a->lo,
               100 * a->hi, a->temp_c);
        printf("  energy out (discharge) %9.2f Wh\n", r.e_out / HEV_WH_J);
        printf("  energy in  (charge)    %9.2f Wh\n", r.e_in / HEV_WH_J);
        printf("  round-trip efficiency  %9.2f %%%s\n", 100 * r.efficiency,
               r.limit_flags ? "  (a voltage/current limit was crossed)" : "");
    }
    return CLI_EXIT_OK;
}

static void summary_json(const hev_battery_summary *s, const battery_args *a, cJSON *j)
{
    cli_json_num(j, "capacity_ah", s->capacity_ah);
    cli_json_num(j, "energy_wh", s->energy_wh);
    cli_json_num(j, "v_nominal_v", s->v_nominal);
    cli_json_num(j, "mass_kg", s->mass_kg);
    cli_json_num(j, "pulse_s", a->pulse);
    cli_json_num(j, "p_charge_peak_kw", s->p_chg_peak_w / HEV_KW);
    cli_json_num(j, "p_discharge_peak_kw", s->p_dis_peak_w / HEV_KW);
    cli_json_num(j, "pe_ratio_per_h", s->pe_ratio_per_h);
    cli_json_num(j, "specific_energy_wh_kg", s->specific_energy_wh_kg);
    cli_json_num(j, "specific_power_w_kg", s->specific_power_w_kg);
    if (s->volume_l > 0.0) {
        cli_json_num(j, "volume_l", s->volume_l);
        cli_json_num(j, "energy_density_wh_l", s->energy_density_wh_l);
        cli_json_num(j, "power_density_w_l", s->power_density_w_l);
    }
    cli_json_num(j, "c_rate", a->c_rate);
    cli_json_num(j, "round_trip_efficiency", s->round_trip);
}

static void summary_print(const hev_battery_summary *s, const battery_args *a)
{
    printf("  capacity               %9.3f A*h\n", s->capacity_ah);
    printf("  nominal energy         %9.1f Wh (nominal voltage %.1f V)\n", s->energy_wh,
           s->v_nominal);
    printf("  mass                   %9.2f kg\n", s->mass_kg);
    printf("  peak charge power      %9.2f kW (%.0f-s pulse, SOC %.0f %%, %.1f degC)\n",
           s->p_chg_peak_w / HEV_KW, a->pulse, 100 * a->soc, a->temp_c);
    printf("  peak discharge power   %9.2f kW\n", s->p_dis_peak_w / HEV_KW);
    printf("  P/E ratio              %9.1f 1/h\n", s->pe_ratio_per_h);
    printf("  specific energy        %9.1f Wh/kg\n", s->specific_energy_wh_kg);
    printf("  specific power         %9.0f W/kg\n", s->specific_power_w_kg);
    if (s->volume_l > 0.0) {
        printf("  energy density         %9.1f Wh/L\n", s->energy_density_wh_l);
        printf("  power density          %9.0f W/L\n", s->power_density_w_l);
    } else {
        printf("  energy/power density   (no cell volume given)\n");
    }
    printf("  round trip (%.2fC, SOC %.0f-%.0f %%) %6.2f %%\n", a->c_rate, 100 * a->lo,
           100 * a->hi, 100 * s->round_trip);
}

static int summary(const hev_battery_def *def, const battery_args *a, double T, cJSON *j)
{
    hev_battery_summary s;
    hev_status st =
        hev_battery_summarize(def, a->soc, T, a->pulse, a->c_rate, a->lo, a->hi, a->dt, &s);
    if (st != HEV_OK)
        return report_failed("summary", st);
    if (j)
        summary_json(&s, a, j);
    else
        summary_print(&s, a);
    return CLI_EXIT_OK;
}

int cmd_battery(int argc, char **argv)
{
    battery_args a;
    int rc = parse(argc, argv, &a);
    if (rc >= 0)
        return rc;
    static hev_battery_def def; /* large */
    hev_error err;
    hev_error_clear(&err);
    if (!strcmp(a.file, "default"))
        def = hev_battery_def_default();
    else if (hev_battery_def_load(a.file, &def, &err) != HEV_OK)
        return cli_fail(&err);
    const double T = a.temp_c + HEV_CELSIUS_K;
    cJSON *j = a.o.json ? cJSON_CreateObject() : NULL;
    if (j) {
        cJSON_AddStringToObject(j, "battery", def.name);
        cJSON_AddStringToObject(j, "report", a.what);
        cli_json_num(j, "soc", a.soc);
        cli_json_num(j, "temp_c", a.temp_c);
    } else {
        printf("battery %s (%d s x %d p cells), %s\n", def.name, def.n_series, def.n_parallel,
               a.what);
    }
    if (!strcmp(a.what, "peak-power"))
        rc = peak_power(&def, &a, T, j);
    else if (!strcmp(a.what, "round-trip"))
        rc = round_trip(&def, &a, T, j);
    else
        rc = summary(&def, &a, T, j);
    if (rc != CLI_EXIT_OK)
        cJSON_Delete(j);
    else if (j)
        cli_print_json(j);
    return rc;
}
