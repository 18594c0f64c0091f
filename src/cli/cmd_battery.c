/*
** cmd_battery.c - `hevsim battery FILE [peak-power|round-trip|summary]
** [--soc S] [--temp-c T] [--c-rate C] [--pulse-s P] [--soc-lo A] [--soc-hi B]
** [--dt H] [--json]`: characterization of a battery pack by simulation.
** FILE is a `kind: battery` file (searched under data/ too) or "default" for
** the built-in Table 3.3 pack.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "hevsim/battery.h"
#include "hevsim/units.h"

static int num_arg(int argc, char **argv, int *i, double lo, double hi, double *out)
{
    if (*i + 1 >= argc)
        return cli_usage_error("battery: %s needs a value", argv[*i]);
    char *end;
    double v = strtod(argv[*i + 1], &end);
    if (end == argv[*i + 1] || *end || !isfinite(v) || v < lo || v > hi)
        return cli_usage_error("battery: %s: '%s' is not a number in [%g, %g]", argv[*i],
                               argv[*i + 1], lo, hi);
    *out = v;
    ++*i;
    return CLI_EXIT_OK;
}

int cmd_battery(int argc, char **argv)
{
    cli_opts o = {0};
    const char *file = NULL, *what = "summary";
    double soc = 0.5, temp_c = 25.0, c_rate = 1.0, pulse = 10.0, lo = 0.2, hi = 0.8, dt = 0.1;
    for (int i = 1; i < argc; ++i) {
        int rc = CLI_EXIT_OK;
        if (cli_common_opt(argc, argv, &i, &o))
            continue;
        if (!strcmp(argv[i], "--soc")) rc = num_arg(argc, argv, &i, 0.0, 1.0, &soc);
        else if (!strcmp(argv[i], "--temp-c")) rc = num_arg(argc, argv, &i, -100.0, 200.0, &temp_c);
        else if (!strcmp(argv[i], "--c-rate")) rc = num_arg(argc, argv, &i, 1e-6, 1e3, &c_rate);
        else if (!strcmp(argv[i], "--pulse-s")) rc = num_arg(argc, argv, &i, 1e-3, 1e5, &pulse);
        else if (!strcmp(argv[i], "--soc-lo")) rc = num_arg(argc, argv, &i, 0.0, 1.0, &lo);
        else if (!strcmp(argv[i], "--soc-hi")) rc = num_arg(argc, argv, &i, 0.0, 1.0, &hi);
        else if (!strcmp(argv[i], "--dt")) rc = num_arg(argc, argv, &i, 1e-6, 100.0, &dt);
        else if (argv[i][0] == '-') return cli_usage_error("battery: unknown option '%s'", argv[i]);
        else if (!file) file = argv[i];
        else if (!strcmp(argv[i], "peak-power") || !strcmp(argv[i], "round-trip") ||
                 !strcmp(argv[i], "summary")) what = argv[i];
        else return cli_usage_error("battery: unknown report '%s' (peak-power, round-trip, summary)",
                                    argv[i]);
        if (rc != CLI_EXIT_OK)
            return rc;
    }
    if (!file)
        return cli_usage_error("battery: give a battery file (or 'default')");
    if (!(hi > lo))
        return cli_usage_error("battery: --soc-hi must exceed --soc-lo");
    if (o.out)
        return cli_usage_error("battery: --out is not used by this command");
    static hev_battery_def def; /* large */
    hev_error err;
    hev_error_clear(&err);
    if (!strcmp(file, "default"))
        def = hev_battery_def_default();
    else if (hev_battery_def_load(file, &def, &err) != HEV_OK)
        return cli_fail(&err);
    const double T = temp_c + HEV_CELSIUS_K;
    cJSON *j = o.json ? cJSON_CreateObject() : NULL;
    if (j) {
        cJSON_AddStringToObject(j, "battery", def.name);
        cJSON_AddStringToObject(j, "report", what);
        cli_json_num(j, "soc", soc);
        cli_json_num(j, "temp_c", temp_c);
    } else {
        printf("battery %s (%d s x %d p cells), %s\n", def.name, def.n_series, def.n_parallel, what);
    }
    if (!strcmp(what, "peak-power")) {
        double pc, pd;
        if (hev_battery_peak_power(&def, soc, T, pulse, dt, &pc, &pd) != HEV_OK) {
            cJSON_Delete(j);
            return cli_usage_error("battery: peak-power: bad arguments");
        }
        if (j) {
            cli_json_num(j, "pulse_s", pulse);
            cli_json_num(j, "p_charge_peak_kw", pc / HEV_KW);
            cli_json_num(j, "p_discharge_peak_kw", pd / HEV_KW);
        } else {
            printf("  %.0f-s pulse at SOC %.0f %%, %.1f degC (constant power, from rest)\n", pulse,
                   100 * soc, temp_c);
            printf("  peak charge power     %10.3f kW\n", pc / HEV_KW);
            printf("  peak discharge power  %10.3f kW\n", pd / HEV_KW);
        }
    } else if (!strcmp(what, "round-trip")) {
        hev_battery_round_trip_result r;
        if (hev_battery_round_trip(&def, lo, hi, c_rate, T, dt, &r) != HEV_OK) {
            cJSON_Delete(j);
            return cli_usage_error("battery: round-trip: bad arguments");
        }
        if (j) {
            cli_json_num(j, "c_rate", c_rate);
            cli_json_num(j, "soc_lo", lo);
            cli_json_num(j, "soc_hi", hi);
            cli_json_num(j, "round_trip_efficiency", r.efficiency);
            cli_json_num(j, "energy_in_wh", r.e_in / HEV_WH_J);
            cli_json_num(j, "energy_out_wh", r.e_out / HEV_WH_J);
            cJSON_AddBoolToObject(j, "within_limits", r.limit_flags == 0);
        } else {
            printf("  %.2fC between SOC %.0f %% and %.0f %%, %.1f degC\n", c_rate, 100 * lo,
                   100 * hi, temp_c);
            printf("  energy out (discharge) %9.2f Wh\n", r.e_out / HEV_WH_J);
            printf("  energy in  (charge)    %9.2f Wh\n", r.e_in / HEV_WH_J);
            printf("  round-trip efficiency  %9.2f %%%s\n", 100 * r.efficiency,
                   r.limit_flags ? "  (a voltage/current limit was crossed)" : "");
        }
    } else {
        hev_battery_summary s;
        if (hev_battery_summarize(&def, soc, T, pulse, c_rate, lo, hi, dt, &s) != HEV_OK) {
            cJSON_Delete(j);
            return cli_usage_error("battery: summary: bad arguments");
        }
        if (j) {
            cli_json_num(j, "capacity_ah", s.capacity_ah);
            cli_json_num(j, "energy_wh", s.energy_wh);
            cli_json_num(j, "v_nominal_v", s.v_nominal);
            cli_json_num(j, "mass_kg", s.mass_kg);
            cli_json_num(j, "pulse_s", pulse);
            cli_json_num(j, "p_charge_peak_kw", s.p_chg_peak_w / HEV_KW);
            cli_json_num(j, "p_discharge_peak_kw", s.p_dis_peak_w / HEV_KW);
            cli_json_num(j, "pe_ratio_per_h", s.pe_ratio_per_h);
            cli_json_num(j, "specific_energy_wh_kg", s.specific_energy_wh_kg);
            cli_json_num(j, "specific_power_w_kg", s.specific_power_w_kg);
            if (s.volume_l > 0.0) {
                cli_json_num(j, "volume_l", s.volume_l);
                cli_json_num(j, "energy_density_wh_l", s.energy_density_wh_l);
                cli_json_num(j, "power_density_w_l", s.power_density_w_l);
            }
            cli_json_num(j, "c_rate", c_rate);
            cli_json_num(j, "round_trip_efficiency", s.round_trip);
        } else {
            printf("  capacity               %9.3f A*h\n", s.capacity_ah);
            printf("  nominal energy         %9.1f Wh (nominal voltage %.1f V)\n", s.energy_wh,
                   s.v_nominal);
            printf("  mass                   %9.2f kg\n", s.mass_kg);
            printf("  peak charge power      %9.2f kW (%.0f-s pulse, SOC %.0f %%, %.1f degC)\n",
                   s.p_chg_peak_w / HEV_KW, pulse, 100 * soc, temp_c);
            printf("  peak discharge power   %9.2f kW\n", s.p_dis_peak_w / HEV_KW);
            printf("  P/E ratio              %9.1f 1/h\n", s.pe_ratio_per_h);
            printf("  specific energy        %9.1f Wh/kg\n", s.specific_energy_wh_kg);
            printf("  specific power         %9.0f W/kg\n", s.specific_power_w_kg);
            if (s.volume_l > 0.0) {
                printf("  energy density         %9.1f Wh/L\n", s.energy_density_wh_l);
                printf("  power density          %9.0f W/L\n", s.power_density_w_l);
            } else {
                printf("  energy/power density   (no cell volume given)\n");
            }
            printf("  round trip (%.2fC, SOC %.0f-%.0f %%) %6.2f %%\n", c_rate, 100 * lo, 100 * hi,
                   100 * s.round_trip);
        }
    }
    if (j)
        cli_print_json(j);
    return CLI_EXIT_OK;
}
