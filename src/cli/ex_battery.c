/*
** ex_battery.c - Example 3.5: the Table 3.3 pack driven by a Fig. 3.22-like
** current profile (hev_battery_example35_current, + = charge); terminal
** voltage (Fig. 3.23) and SOC (Fig. 3.24).
*/
#include <math.h>
#include <string.h>

#include "hevsim/csv.h"
#include "examples.h"
#include "hevsim/battery.h"
#include "hevsim/io.h"
#include "hevsim/units.h"

int ex_battery_profile(const cli_opts *o)
{
    static hev_battery_def def; /* large: static storage, read-only after init */
    def = hev_battery_def_default();
    const double dt = 0.1, t_end = HEV_EXAMPLE35_DURATION;
    const long n = (long)llround(t_end / dt);
    hev_battery_state st = hev_battery_state_init(HEV_EXAMPLE35_SOC0, 25.0 + HEV_CELSIUS_K);
    hev_outfile of;
    hev_error err;
    hev_error_clear(&err);
    if (o->out) {
        if (hev_outfile_open(&of, o->out, &err) != HEV_OK)
            return cli_fail(&err);
        const hev_csv_meta m = {"Table 3.3 pack (example 3.5)", "Fig. 3.22-like current profile",
                                NULL, NULL, dt};
        hev_csv_write_meta(of.f, &m);
        fprintf(of.f, "time_s,current_a,v_terminal_v,v_oc_v,v_dyn_v,soc_pct,temp_c\n");
    }
    double vmin = INFINITY, vmax = -INFINITY, smin = st.soc, smax = st.soc;
    double i_min = INFINITY, i_max = -INFINITY, e_res = 0.0, e_abs = 0.0;
    unsigned flags = 0;
    hev_store_out out;
    double vlo, vhi;
    hev_battery_voltage_limits(&def, &vlo, &vhi);
    for (long k = 0; k <= n; ++k) {
        const double t = (double)k * dt;
        const double i = k < n ? hev_battery_example35_current(t + 0.5 * dt) : 0.0;
        /* V_t at the start of the interval with its current (Eq. 3.37). */
        hev_battery_params p;
        bool chg = i > 0.0 || (i == 0.0 && st.v_dyn > 0.0);
        hev_battery_params_at(&def, st.soc, st.temperature, chg, &p);
        const double vt = p.v_oc + i * p.r_ohm + st.v_dyn;
        vmin = fmin(vmin, vt);
        vmax = fmax(vmax, vt);
        smin = fmin(smin, st.soc);
        smax = fmax(smax, st.soc);
        i_min = fmin(i_min, i);
        i_max = fmax(i_max, i);
        if (o->out && k % 10 == 0)
            fprintf(of.f, "%.1f,%.6g,%.6f,%.6f,%.6f,%.6f,%.4f\n", t, i, vt, p.v_oc, st.v_dyn,
                    100.0 * st.soc, st.temperature - HEV_CELSIUS_K);
        if (k == n)
            break;
        hev_battery_step_current(&def, &st, i, dt, &out);
        flags |= out.limit_flags;
        e_res += out.e_terminal - (out.e_stored + out.e_ohmic + out.e_rc_heat + out.e_rc_cap +
                                   out.e_coulombic + out.e_leak);
        e_abs += fabs(out.e_terminal);
    }
    if (o->out && hev_outfile_commit(&of, &err) != HEV_OK)
        return cli_fail(&err);
    const double audit = e_abs > 0.0 ? e_res / e_abs : 0.0;
    if (o->json) {
        cJSON *j = cJSON_CreateObject();
        cli_json_num(j, "v_terminal_min_v", vmin);
        cli_json_num(j, "v_terminal_max_v", vmax);
        cli_json_num(j, "soc_min", smin);
        cli_json_num(j, "soc_max", smax);
        cli_json_num(j, "soc_initial", HEV_EXAMPLE35_SOC0);
        cli_json_num(j, "soc_final", st.soc);
        cli_json_num(j, "current_min_a", i_min);
        cli_json_num(j, "current_max_a", i_max);
        cli_json_num(j, "duration_s", t_end);
        cli_json_num(j, "dt_s", dt);
        cli_json_num(j, "temp_final_c", st.temperature - HEV_CELSIUS_K);
        cli_json_num(j, "energy_audit_rel", audit);
        cJSON_AddBoolToObject(j, "within_voltage_limits",
                              (flags & (HEV_STORE_LIM_V_MAX | HEV_STORE_LIM_V_MIN)) == 0);
        cli_print_json(j);
    } else {
        printf("Table 3.3 pack (40 x 4.4 A*h cells), %.0f s profile like Fig. 3.22, dt %.1f s\n",
               t_end, dt);
        printf("  current            %8.1f .. %6.1f A (+ = charge)\n", i_min, i_max);
        printf("  terminal voltage   %8.2f .. %6.2f V   (seed Fig. 3.23: ~130-160 V)\n", vmin, vmax);
        printf("  SOC                %8.2f .. %6.2f %%   (seed Fig. 3.24: ~45-80 %%)\n",
               100.0 * smin, 100.0 * smax);
        printf("  SOC start / end    %8.2f / %5.2f %%\n", 100.0 * HEV_EXAMPLE35_SOC0, 100.0 * st.soc);
        printf("  pack limits        %8.1f .. %6.1f V: %s\n", vlo, vhi,
               (flags & (HEV_STORE_LIM_V_MAX | HEV_STORE_LIM_V_MIN)) ? "CROSSED" : "respected");
        printf("  energy audit       %8.1e (relative residual)\n", audit);
        if (o->out)
            printf("  wrote %s\n", o->out);
    }
    return CLI_EXIT_OK;
}
