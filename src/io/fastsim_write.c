/*
** fastsim_write.c - a FASTSim vehicle (io/fastsim.h) as one hevsim vehicle
** file with its components inline, and hev_fastsim_import (fastsim.h).
** Every mapping is stated in docs/fastsim.md; the FASTSim rules used here
** were re-derived from NREL/fastsim (python/fastsim/vehicle.py,
** parameters.py, simdrive.py; rust/fastsim-core/src/vehicle.rs), cited there.
*/
#include "hevsim/fastsim.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hevsim/engine.h"
#include "hevsim/io.h"
#include "hevsim/units.h"
#include "io/fastsim.h"

/* FASTSim's defaults (python/fastsim/parameters.py). */
static const double k_fc_pwr_out_perc[12] = {0,    0.005, 0.015, 0.04, 0.06, 0.10,
                                             0.14, 0.20,  0.40,  0.60, 0.80, 1.00};
static const double k_eff_si[12] = {0.10, 0.12, 0.16, 0.22, 0.28, 0.33,
                                    0.35, 0.36, 0.35, 0.34, 0.32, 0.30};
static const double k_eff_atk[12] = {0.10, 0.12, 0.28, 0.35, 0.375, 0.39,
                                     0.40, 0.40, 0.38, 0.37, 0.36,  0.35};
static const double k_eff_diesel[12] = {0.10, 0.14, 0.20, 0.26, 0.32, 0.39,
                                        0.41, 0.42, 0.41, 0.38, 0.36, 0.34};
static const double k_eff_h2fc[12] = {0.10, 0.30, 0.36, 0.45, 0.50, 0.56,
                                      0.58, 0.60, 0.58, 0.57, 0.55, 0.54};
static const double k_mc_pwr_out_perc[11] = {0.00, 0.02, 0.04, 0.06, 0.08, 0.10,
                                             0.20, 0.40, 0.60, 0.80, 1.00};
static const double k_large_eff[11] = {0.83, 0.85, 0.87, 0.89, 0.90, 0.91,
                                       0.93, 0.94, 0.94, 0.93, 0.92};
static const double k_small_eff[11] = {0.12, 0.16, 0.21, 0.29, 0.35, 0.42,
                                       0.75, 0.92, 0.93, 0.93, 0.92};
static const double k_modern_max = 0.95;
#define FS_BUS_V 200.0 /* the store's open-circuit voltage (docs/fastsim.md) */
#define FS_MOTOR_RPM_MAX 10000.0
#define FS_ENGINE_RPM 3000.0

/* The quantities of one vehicle the file is written from. */
typedef struct fs_spec {
    char name[520], pt[16], fc_type[16];
    int selection;
    bool has_selection, h2fc, stop_start, conv, bev;
    double mass_kg, cd, area, crr, r_wheel, j_wheel, n_wheels, trans_eff, aux_kw, alt_eff;
    double fc_kw, mc_kw, ess_kw, ess_kwh, rte, soc_min, soc_max, max_regen;
    double fc_x[HEV_FS_MAX_LIST], fc_e[HEV_FS_MAX_LIST], mc_x[HEV_FS_MAX_LIST],
        mc_e[HEV_FS_MAX_LIST];
    int n_fc, n_mc;
    char fc_src[200], mc_src[200], mass_src[200];
    double mph_fc_on, kw_fc_on, t_min_on, accel_mph, accel_perc, chg_perc, dischg_perc,
        idle_kw, perc_high_acc, ess_ok_err;
    double ess_mass; /* FASTSim's battery mass, kg (0: not given) */
    double mu, axle_frac, cg, wheelbase; /* traction (0: blank, hevsim's defaults) */
} fs_spec;

/* Yaml double-quoted string. */
static void put_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; ++s) {
        if (*s == '"' || *s == '\\')
            fputc('\\', f);
        if ((unsigned char)*s >= 0x20)
            fputc(*s, f);
    }
    fputc('"', f);
}

static void put_list(FILE *f, const double *x, int n, double scale)
{
    fputc('[', f);
    for (int i = 0; i < n; ++i)
        fprintf(f, "%s%.10g", i ? ", " : "", x[i] * scale);
    fputc(']', f);
}

/* Linear interpolation in (x, y), held at the ends. */
static double interp(const double *x, const double *y, int n, double v)
{
    if (v <= x[0])
        return y[0];
    for (int i = 1; i < n; ++i)
        if (v <= x[i])
            return y[i - 1] + (y[i] - y[i - 1]) * (v - x[i - 1]) / (x[i] - x[i - 1]);
    return y[n - 1];
}

/*
** The fuel-converter curve: the row's fc_eff_map at fc_pwr_out_perc, or
** FASTSim's default of its fc_eff_type (parameters.py) when blank.
*/
static hev_status fc_curve(const hev_fs_vehicle *v, fs_spec *s, hev_error *err)
{
    hev_status st;
    int nx = 0;
    if ((st = hev_fs_list(v, "fc_pwr_out_perc", s->fc_x, &nx, err)) ||
        (st = hev_fs_list(v, "fc_eff_map", s->fc_e, &s->n_fc, err)))
        return st;
    const char *src = "the row's fc_eff_map";
    if (s->n_fc == 0) {
        const double *d = !strcmp(s->fc_type, "SI")       ? k_eff_si
                          : !strcmp(s->fc_type, "Atkinson") ? k_eff_atk
                          : !strcmp(s->fc_type, "H2FC")     ? k_eff_h2fc
                                                            : k_eff_diesel;
        memcpy(s->fc_e, d, sizeof k_eff_si);
        s->n_fc = 12;
        src = "FASTSim's default fc_eff_map for its fc_eff_type (python/fastsim/parameters.py)";
    }
    if (nx == 0) {
        memcpy(s->fc_x, k_fc_pwr_out_perc, sizeof k_fc_pwr_out_perc);
        nx = 12;
    }
    const hev_fs_value *c = hev_fs_get(v, "fc_eff_map");
    if (nx != s->n_fc)
        return hev_error_set(err, HEV_ERR_VALUE, v->file, c ? c->line : v->line,
                             c ? c->col : 1, "fc_eff_map", "%d values for %d fc_pwr_out_perc",
                             s->n_fc, nx);
    for (int i = 0; i < nx; ++i)
        if (!(s->fc_e[i] > 0.0 && s->fc_e[i] <= 1.0) || (i && !(s->fc_x[i] > s->fc_x[i - 1])))
            return hev_error_set(err, HEV_ERR_VALUE, v->file, c ? c->line : v->line,
                                 c ? c->col : 1, "fc_eff_map",
                                 "efficiencies in (0, 1] at increasing power fractions");
    snprintf(s->fc_src, sizeof s->fc_src, "%s", src);
    return HEV_OK;
}

/*
** The motor curve: the row's mc_eff_map at mc_pwr_out_perc, or FASTSim's
** blend (vehicle.py): x = clamp((mc_max_kw - 7.5)/(75 - 7.5), 0, 1),
** eff = x*(large + 0.95 - max(large)) + (1 - x)*small.
*/
static hev_status mc_curve(const hev_fs_vehicle *v, fs_spec *s, hev_error *err)
{
    hev_status st;
    int nx = 0;
    if ((st = hev_fs_list(v, "mc_pwr_out_perc", s->mc_x, &nx, err)) ||
        (st = hev_fs_list(v, "mc_eff_map", s->mc_e, &s->n_mc, err)))
        return st;
    if (nx == 0) {
        memcpy(s->mc_x, k_mc_pwr_out_perc, sizeof k_mc_pwr_out_perc);
        nx = 11;
    }
    snprintf(s->mc_src, sizeof s->mc_src, "the row's mc_eff_map");
    if (s->n_mc == 0) {
        double x = (s->mc_kw - 7.5) / (75.0 - 7.5);
        x = x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
        for (int i = 0; i < 11; ++i)
            s->mc_e[i] = x * (k_large_eff[i] + k_modern_max - 0.94) + (1.0 - x) * k_small_eff[i];
        s->n_mc = 11;
        snprintf(s->mc_src, sizeof s->mc_src,
                 "FASTSim's motor-map blend for mc_max_kw %g: %.4g x large + %.4g x small "
                 "(python/fastsim/vehicle.py, parameters.py)", s->mc_kw, x, 1.0 - x);
    }
    const hev_fs_value *c = hev_fs_get(v, "mc_eff_map");
    if (nx != s->n_mc)
        return hev_error_set(err, HEV_ERR_VALUE, v->file, c ? c->line : v->line,
                             c ? c->col : 1, "mc_eff_map", "%d values for %d mc_pwr_out_perc",
                             s->n_mc, nx);
    for (int i = 0; i < nx; ++i)
        if (!(s->mc_e[i] > 0.0 && s->mc_e[i] <= 1.0) || (i && !(s->mc_x[i] > s->mc_x[i - 1])))
            return hev_error_set(err, HEV_ERR_VALUE, v->file, c ? c->line : v->line,
                                 c ? c->col : 1, "mc_eff_map",
                                 "efficiencies in (0, 1] at increasing power fractions");
    return HEV_OK;
}

/* The test mass: veh_override_kg, else FASTSim's component sum
** (vehicle.py set_veh_mass). */
static hev_status mass(const hev_fs_vehicle *v, fs_spec *s, hev_error *err)
{
    bool given;
    double over;
    hev_status st = hev_fs_num(v, "veh_override_kg", false, 0.0, &over, &given, err);
    if (st)
        return st;
    double g, cargo, trans, cmm, ekg, ebase, pekw, pebase, fckw, fcbase, fskwh, fskg;
    if ((st = hev_fs_num(v, "glider_kg", !(given && over > 0.0), 0, &g, NULL, err)) ||
        (st = hev_fs_num(v, "cargo_kg", false, 136.0, &cargo, NULL, err)) ||
        (st = hev_fs_num(v, "trans_kg", false, 114.0, &trans, NULL, err)) ||
        (st = hev_fs_num(v, "comp_mass_multiplier", false, 1.4, &cmm, NULL, err)) ||
        (st = hev_fs_num(v, "ess_kg_per_kwh", false, 0, &ekg, NULL, err)) ||
        (st = hev_fs_num(v, "ess_base_kg", false, 0, &ebase, NULL, err)) ||
        (st = hev_fs_num(v, "mc_pe_kg_per_kw", false, 0, &pekw, NULL, err)) ||
        (st = hev_fs_num(v, "mc_pe_base_kg", false, 0, &pebase, NULL, err)) ||
        (st = hev_fs_num(v, "fc_kw_per_kg", false, 0, &fckw, NULL, err)) ||
        (st = hev_fs_num(v, "fc_base_kg", false, 0, &fcbase, NULL, err)) ||
        (st = hev_fs_num(v, "fs_kwh", false, 0, &fskwh, NULL, err)) ||
        (st = hev_fs_num(v, "fs_kwh_per_kg", false, 0, &fskg, NULL, err)))
        return st;
    double ess = s->ess_kwh > 0.0 && s->ess_kw > 0.0 ? (s->ess_kwh * ekg + ebase) * cmm : 0.0;
    double mc = s->mc_kw > 0.0 ? (pebase + pekw * s->mc_kw) * cmm : 0.0;
    double fsmax;
    if ((st = hev_fs_num(v, "fs_max_kw", false, 0, &fsmax, NULL, err)))
        return st;
    const char *zero = !(given && over > 0.0) && s->fc_kw > 0.0 && !(fckw > 0.0) ? "fc_kw_per_kg"
                       : !(given && over > 0.0) && fsmax > 0.0 && !(fskg > 0.0) ? "fs_kwh_per_kg"
                                                                               : NULL;
    if (zero) {
        const hev_fs_value *c = hev_fs_get(v, zero);
        return hev_error_set(err, HEV_ERR_VALUE, v->file, c ? c->line : v->line, c ? c->col : 1,
                             zero, "must be > 0 when veh_override_kg is blank (FASTSim divides "
                                   "by it in the mass)");
    }
    double fc = s->fc_kw > 0.0 && fckw > 0.0 ? (s->fc_kw / fckw + fcbase) * cmm : 0.0;
    double fs = fsmax > 0.0 && fskg > 0.0 ? fskwh / fskg * cmm : 0.0;
    s->ess_mass = ess;
    if (given && over > 0.0) {
        s->mass_kg = over;
        snprintf(s->mass_src, sizeof s->mass_src, "veh_override_kg");
        return HEV_OK;
    }
    s->mass_kg = cargo + g + trans * cmm + ess + mc + fc + fs;
    if (!(s->mass_kg > 0.0))
        return hev_error_set(err, HEV_ERR_VALUE, v->file, v->line, 1, "glider_kg",
                             "the component masses sum to %g kg", s->mass_kg);
    snprintf(s->mass_src, sizeof s->mass_src,
             "FASTSim's component sum (vehicle.py): cargo + glider + %g x (transmission + "
             "battery + motor + fuel converter + fuel store)", cmm);
    return HEV_OK;
}

/* Reads the vehicle's numbers, FASTSim's defaults for blank cells. */
static hev_status spec_read(const hev_fs_vehicle *v, fs_spec *s, hev_error *err)
{
    memset(s, 0, sizeof *s);
    const hev_fs_value *c = hev_fs_get(v, "Scenario name");
    if (!c)
        c = hev_fs_get(v, "scenario_name");
    snprintf(s->name, sizeof s->name, "%s", c ? c->text : "FASTSim vehicle");
    double sel = 0.0;
    hev_status st = hev_fs_num(v, "selection", false, 0.0, &sel, &s->has_selection, err);
    if (st)
        return st;
    s->selection = (int)sel;
    c = hev_fs_get(v, "veh_pt_type");
    if (!c)
        return hev_error_set(err, HEV_ERR_KEY, v->file, v->line, 1, "veh_pt_type",
                             "missing or blank");
    snprintf(s->pt, sizeof s->pt, "%.15s", c->text);
    s->conv = !strcmp(s->pt, "Conv");
    s->bev = !strcmp(s->pt, "BEV");
    if (strcmp(s->pt, "HEV") != 0 && !s->conv && !s->bev)
        return hev_error_set(err, HEV_ERR_VALUE, v->file, c->line, c->col, "veh_pt_type",
                             "'%s': Conv, HEV (fc_eff_type H2FC: fuel cell) and BEV are mapped; "
                             "PHEV is not (FASTSim's charge-depleting logic)",
                             c->text);
    c = hev_fs_get(v, "fc_eff_type");
    snprintf(s->fc_type, sizeof s->fc_type, "%.15s", c ? c->text : "SI");
    if (c && strcmp(c->text, "SI") && strcmp(c->text, "Atkinson") && strcmp(c->text, "Diesel") &&
        strcmp(c->text, "H2FC") && strcmp(c->text, "HD_Diesel"))
        return hev_error_set(err, HEV_ERR_VALUE, v->file, c->line, c->col, "fc_eff_type",
                             "'%s' is not SI, Atkinson, Diesel, H2FC or HD_Diesel", c->text);
    s->h2fc = !strcmp(s->fc_type, "H2FC");
    if ((st = hev_fs_num(v, "drag_coef", true, 0, &s->cd, NULL, err)) ||
        (st = hev_fs_num(v, "frontal_area_m2", true, 0, &s->area, NULL, err)) ||
        (st = hev_fs_num(v, "wheel_rr_coef", true, 0, &s->crr, NULL, err)) ||
        (st = hev_fs_num(v, "wheel_radius_m", true, 0, &s->r_wheel, NULL, err)) ||
        (st = hev_fs_num(v, "wheel_inertia_kg_m2", false, 0.815, &s->j_wheel, NULL, err)) ||
        (st = hev_fs_num(v, "num_wheels", false, 4, &s->n_wheels, NULL, err)) ||
        (st = hev_fs_num(v, "trans_eff", true, 0, &s->trans_eff, NULL, err)) ||
        (st = hev_fs_num(v, "aux_kw", true, 0, &s->aux_kw, NULL, err)) ||
        (st = hev_fs_num(v, "alt_eff", false, 1, &s->alt_eff, NULL, err)) ||
        (st = hev_fs_num(v, "fc_max_kw", !s->bev, 0, &s->fc_kw, NULL, err)) ||
        (st = hev_fs_num(v, "mc_max_kw", !s->conv, 0, &s->mc_kw, NULL, err)) ||
        (st = hev_fs_num(v, "ess_max_kw", !s->conv, 0, &s->ess_kw, NULL, err)) ||
        (st = hev_fs_num(v, "ess_max_kwh", !s->conv, 0, &s->ess_kwh, NULL, err)) ||
        (st = hev_fs_num(v, "ess_round_trip_eff", false, 0.97, &s->rte, NULL, err)) ||
        (st = hev_fs_num(v, "min_soc", true, 0, &s->soc_min, NULL, err)) ||
        (st = hev_fs_num(v, "max_soc", true, 0, &s->soc_max, NULL, err)) ||
        (st = hev_fs_num(v, "max_regen", false, 0.98, &s->max_regen, NULL, err)) ||
        (st = hev_fs_num(v, "mph_fc_on", false, 55, &s->mph_fc_on, NULL, err)) ||
        (st = hev_fs_num(v, "kw_demand_fc_on", false, 100, &s->kw_fc_on, NULL, err)) ||
        (st = hev_fs_num(v, "min_fc_time_on", false, 30, &s->t_min_on, NULL, err)) ||
        (st = hev_fs_num(v, "max_accel_buffer_mph", false, 60, &s->accel_mph, NULL, err)) ||
        (st = hev_fs_num(v, "max_accel_buffer_perc_of_useable_soc", false, 0.2, &s->accel_perc,
                         NULL, err)) ||
        (st = hev_fs_num(v, "perc_high_acc_buf", false, 0, &s->perc_high_acc, NULL, err)) ||
        (st = hev_fs_num(v, "ess_chg_to_fc_max_eff_perc", false, 0, &s->chg_perc, NULL, err)) ||
        (st = hev_fs_num(v, "ess_dischg_to_fc_max_eff_perc", false, 0, &s->dischg_perc, NULL,
                         err)) ||
        (st = hev_fs_num(v, "idle_fc_kw", false, 0, &s->idle_kw, NULL, err)) ||
        (st = hev_fs_num(v, "ess_to_fuel_ok_error", false, 0.005, &s->ess_ok_err, NULL, err)) ||
        (st = hev_fs_bool(v, "stop_start", false, &s->stop_start, err)) ||
        (st = hev_fs_num(v, "wheel_coef_of_fric", false, 0, &s->mu, NULL, err)) ||
        (st = hev_fs_num(v, "drive_axle_weight_frac", false, 0, &s->axle_frac, NULL, err)) ||
        (st = hev_fs_num(v, "veh_cg_m", false, 0, &s->cg, NULL, err)) ||
        (st = hev_fs_num(v, "wheel_base_m", false, 0, &s->wheelbase, NULL, err)))
        return st;
    struct {
        const char *key;
        double x, lo, hi;
    } rng[] = {{"drag_coef", s->cd, 1e-3, 3},         {"frontal_area_m2", s->area, 0.1, 20},
               {"wheel_rr_coef", s->crr, 0, 0.1},      {"wheel_radius_m", s->r_wheel, 0.1, 2},
               {"trans_eff", s->trans_eff, 0.3, 1},
               {"fc_max_kw", s->bev ? 1 : s->fc_kw, 1, 5000},
               {"mc_max_kw", s->conv ? 1 : s->mc_kw, 1, 5000},
               {"ess_max_kw", s->conv ? 1 : s->ess_kw, 0.1, 1e5},
               {"ess_max_kwh", s->conv ? 1 : s->ess_kwh, 0.01, 1e4},
               {"ess_round_trip_eff", s->rte, 0.3, 1},
               {"alt_eff", s->alt_eff, 0.01, 1},
               {"min_soc", s->soc_min, 0, 1},         {"max_soc", s->soc_max, 0, 1},
               {"aux_kw", s->aux_kw, 0, 100},         {"max_regen", s->max_regen, 0, 1}};
    for (size_t i = 0; i < sizeof rng / sizeof rng[0]; ++i)
        if (!(rng[i].x >= rng[i].lo && rng[i].x <= rng[i].hi)) {
            c = hev_fs_get(v, rng[i].key);
            return hev_error_set(err, HEV_ERR_VALUE, v->file, c ? c->line : v->line,
                                 c ? c->col : 1, rng[i].key, "%g is outside [%g, %g]",
                                 rng[i].x, rng[i].lo, rng[i].hi);
        }
    if (!(s->soc_max > s->soc_min)) {
        c = hev_fs_get(v, "max_soc");
        return hev_error_set(err, HEV_ERR_VALUE, v->file, c->line, c->col, "max_soc",
                             "must exceed min_soc");
    }
    if ((!s->bev && (st = fc_curve(v, s, err))) || (!s->conv && (st = mc_curve(v, s, err))))
        return st;
    return mass(v, s, err);
}

/* The engine (or fuel cell): fuel by brake power, speed-independent. */
static void put_engine(FILE *f, const fs_spec *s)
{
    hev_fuel fuel;
    hev_fuel_by_name(s->h2fc ? "hydrogen" : "gasoline", &fuel);
    const double lhv = fuel.lhv * 1e-6; /* MJ/kg */
    fprintf(f, "engine:\n  name: ");
    put_str(f, s->h2fc ? "FASTSim fuel cell" : "FASTSim fuel converter");
    fprintf(f, "\n  source: ");
    char src[1200];
    snprintf(src, sizeof src,
             "FASTSim fuel converter, fc_max_kw %g, fc_eff_type %s; efficiency by output-power "
             "fraction from %s; fuel = P / (eff(P / fc_max_kw) * LHV), the same at every speed "
             "(FASTSim models no engine speed). No fuel at zero power, no friction, no "
             "accessories (FASTSim's fc_kw_in is 0 at 0 kW). displacement_l only scales the "
             "closed-throttle drag, zero here.",
             s->fc_kw, s->fc_type, s->fc_src);
    put_str(f, src);
    fprintf(f, "\n  fuel: %s\n  displacement_l: 1.0\n  inertia_kg_m2: 0.1\n",
            s->h2fc ? "hydrogen" : "gasoline");
    fprintf(f, "  idle_speed_rpm: 1000\n  firing_speed_rpm: 300\n  max_speed_rpm: 6000\n");
    fprintf(f, "  accessories: {speed_rpm: [0], power_w: [0]}\n");
    fprintf(f, "  max_torque:\n    source: \"fc_max_kw at every speed from 1000 rpm\"\n");
    fprintf(f, "    speed_rpm: [1000, 2000, 3000, 4000, 5000, 6000]\n    torque_nm: [");
    for (int i = 1; i <= 6; ++i)
        fprintf(f, "%s%.8g", i > 1 ? ", " : "", s->fc_kw * 1e3 / (i * 1000.0 * HEV_RPM_TO_RADS));
    fprintf(f, "]\n  fuel_model: table\n");
    fprintf(f, "  closed_throttle:\n    temp_c: [20, 90]\n    static_nm: [0, 0]\n"
               "    coulomb_nm: [0, 0]\n    viscous_nm: [0, 0]\n    compression_nm: [0, 0]\n");
    fprintf(f, "  fuel_map:\n    power_kw: ");
    double p[HEV_FS_MAX_LIST];
    for (int i = 0; i < s->n_fc; ++i)
        p[i] = s->fc_x[i] * s->fc_kw;
    put_list(f, p, s->n_fc, 1.0);
    fprintf(f, "\n    speed_rpm: [1000, 6000]\n    fuel_g_s:\n");
    for (int i = 0; i < s->n_fc; ++i) {
        double g = p[i] / (s->fc_e[i] * lhv);
        fprintf(f, "      - [%.10g, %.10g]\n", g, g);
    }
    if (s->h2fc) /* water only: not the default engine-out indices of a petrol engine */
        fprintf(f, "  emissions:\n    index_g_per_kg:\n      source: \"a hydrogen fuel cell "
                   "emits no CO, HC, NOx or PM\"\n      co: 0\n      hc: 0\n      nox: 0\n"
                   "      pm: 0\n");
}

/* The motor: efficiency by output-power fraction at every speed. */
static void put_motor(FILE *f, const char *key, const fs_spec *s, double p_kw, bool lossless)
{
    const double wmax = FS_MOTOR_RPM_MAX * HEV_RPM_TO_RADS;
    const double w_corner = 0.05 * wmax; /* constant power from 500 rpm */
    const double t_peak = p_kw * 1e3 / w_corner;
    fprintf(f, "%s:\n  name: ", key);
    put_str(f, lossless ? "fuel-cell coupling (lossless)" : "FASTSim motor");
    char src[600];
    if (lossless)
        snprintf(src, sizeof src,
                 "Not a machine: FASTSim's fuel cell feeds the bus directly, so the series "
                 "generator that carries its power is lossless (100 %%), rated fc_max_kw %g.",
                 p_kw);
    else
        snprintf(src, sizeof src,
                 "FASTSim motor, mc_max_kw %g; efficiency by output-power fraction from %s, "
                 "the same curve motoring and generating (simdrive.py); constant power "
                 "from 500 rpm; no inertia (FASTSim has none).",
                 p_kw, s->mc_src);
    fprintf(f, "\n  source: ");
    put_str(f, src);
    fprintf(f, "\n  inertia_kgm2: 0\n  max_speed_rpm: %g\n", FS_MOTOR_RPM_MAX);
    fprintf(f, "  max_torque: {peak_torque_nm: %.8g, max_power_kw: %.8g}\n", t_peak, p_kw);
    /* speeds: the fixed ideal_parallel speed (half the maximum) is on the
    ** grid, and the torques are the curve's power fractions there, so the
    ** curve is exact at that speed; one more torque covers full power at
    ** the corner speed (elsewhere: bilinear in the fraction tau*w/P) */
    const double rpm[6] = {500, 1000, 2500, 5000, 7500, 10000};
    const double w5 = 0.5 * FS_MOTOR_RPM_MAX * HEV_RPM_TO_RADS;
    double tq[HEV_FS_MAX_LIST + 1];
    int nt = 0;
    for (int j = 1; j < s->n_mc; ++j) /* without the 0 point: torques must be > 0 */
        tq[nt++] = s->mc_x[j] * p_kw * 1e3 / w5;
    tq[nt++] = t_peak * 1.0001;
    fprintf(f, "  efficiency:\n    speed_rpm: [500, 1000, 2500, 5000, 7500, 10000]\n");
    fprintf(f, "    torque_nm: ");
    put_list(f, tq, nt, 1.0);
    fprintf(f, "\n    efficiency_pct:\n");
    for (int i = 0; i < 6; ++i) {
        fprintf(f, "      - [");
        for (int j = 0; j < nt; ++j) {
            double frac = tq[j] * rpm[i] * HEV_RPM_TO_RADS / (p_kw * 1e3);
            double e = lossless ? 1.0 : interp(s->mc_x, s->mc_e, s->n_mc, frac);
            fprintf(f, "%s%.6g", j ? ", " : "", 100.0 * e);
        }
        fprintf(f, "]\n");
    }
}

/* The store: FASTSim's energy bucket with sqrt(rte) each way, as a flat
** open-circuit voltage without resistance and a charge-side coulombic
** efficiency of rte (the same round trip over a balanced cycle). */
static void put_store(FILE *f, const fs_spec *s)
{
    const double ah = s->ess_kwh * 1e3 / FS_BUS_V;
    const double i_max = s->ess_kw * 1e3 / FS_BUS_V;
    fprintf(f, "store:\n  kind: battery\n  name: \"FASTSim ESS\"\n  source: ");
    char src[500];
    snprintf(src, sizeof src,
             "FASTSim ESS: ess_max_kwh %g, ess_max_kw %g, ess_round_trip_eff %g. Energy bucket: "
             "flat %g V, no resistance, coulombic efficiency on charge = round trip (FASTSim "
             "takes its square root each way; over a charge-balanced cycle both give the same "
             "loss).", s->ess_kwh, s->ess_kw, s->rte, FS_BUS_V);
    put_str(f, src);
    fprintf(f, "\n  n_series: 1\n  n_parallel: 1\n  capacity_ah: %.10g\n", ah);
    fprintf(f, "  tables:\n    level: pack\n    soc_pct: [0, 100]\n    temp_c: [25]\n"
               "    out_of_range: clamp\n    v_oc_v: [%g, %g]\n", FS_BUS_V, FS_BUS_V);
    fprintf(f, "    r_ohm_chg_ohm: [1e-5, 1e-5]\n    r_ohm_dis_ohm: [1e-5, 1e-5]\n"
               "    r_dyn_chg_ohm: [1e-5, 1e-5]\n    r_dyn_dis_ohm: [1e-5, 1e-5]\n"
               "    c_dyn_chg_f: [1000, 1000]\n    c_dyn_dis_f: [1000, 1000]\n");
    fprintf(f, "    coulombic_efficiency: %.10g\n", s->rte);
    fprintf(f, "  limits:\n    v_cell_min_v: %g\n    v_cell_max_v: %g\n", 0.5 * FS_BUS_V,
            1.5 * FS_BUS_V);
    fprintf(f, "    i_cell_max_chg_a: %.10g\n    i_cell_max_dis_a: %.10g\n", i_max, i_max);
    fprintf(f, "    soc_min_pct: 0\n    soc_max_pct: 100\n");
    if (s->ess_mass > 0.0) /* FASTSim's battery mass, already in the test mass */
        fprintf(f, "  mass:\n    note: \"FASTSim's battery mass (ess_kg_per_kwh, ess_base_kg, "
                   "comp_mass_multiplier); the vehicle's test mass holds it\"\n"
                   "    cell_mass_kg: %.10g\n", s->ess_mass);
    fprintf(f, "  thermal:\n    note: \"FASTSim has no battery thermal model: isothermal\"\n"
               "    specific_heat_j_kgk: 1000\n    h_w_k: 10\n    coolant_temp_c: 25\n"
               "    d_entropy_j_molk: 0\n");
}

/*
** FASTSim's max_fc_eff_kw (vehicle.py): the power of the first maximum of
** the efficiency interpolated onto its fine power-fraction grid
** fc_perc_out_array (0.1 % steps to 3 %, 0.5 % to 7 %, 1 % to 60 %, 5 % to
** 100 %).
*/
static double max_fc_eff_kw(const fs_spec *s)
{
    double best = -1.0, at = 0.0;
    for (int k = 0; k <= 140; ++k) {
        double pc = k < 30 ? 0.1 * k : k < 38 ? 3.0 + 0.5 * (k - 30) : k < 91 ? 7.0 + (k - 38)
                                                                               : 60.0 + 5.0 * (k - 91);
        if (pc > 100.0 + 1e-9)
            break;
        double e = interp(s->fc_x, s->fc_e, s->n_fc, pc / 100.0);
        if (e > best + 1e-12) {
            best = e;
            at = pc / 100.0 * s->fc_kw;
        }
    }
    return at;
}

/* FASTSim's mc_peak_eff: the best of the motor curve. */
static double mc_peak(const fs_spec *s)
{
    double m = 0.0;
    for (int i = 0; i < s->n_mc; ++i)
        m = s->mc_e[i] > m ? s->mc_e[i] : m;
    return m;
}

/* Body, driveline, brakes, the numbers and the ems mapping. */
static void put_vehicle(FILE *f, const hev_fs_vehicle *v, const fs_spec *s)
{
    fprintf(f, "architecture: %s\n", s->bev ? "bev" : s->h2fc ? "series" : "ideal_parallel");
    fprintf(f, "body:\n  mass_kg: %.10g\n  cd: %.10g\n  frontal_area_m2: %.10g\n"
               "  crr: %.10g\n  air_density_kg_per_m3: 1.2\n",
            s->mass_kg, s->cd, s->area, s->crr);
    /* FASTSim's traction limit mu f m g / (1 + h mu / L), h < 0 for RWD/AWD:
    ** hevsim's front-axle form, or its rear-axle form with |h| */
    if (s->mu > 0.0 && s->axle_frac > 0.0 && s->axle_frac <= 1.0 && s->wheelbase > 0.0)
        fprintf(f, "  tire_friction: %.10g\n  driven_axle: %s\n  driven_axle_load_share: %.10g\n"
                   "  cg_height_m: %.10g\n  wheelbase_m: %.10g\n",
                s->mu, s->cg < 0.0 ? "rear" : "front", s->axle_frac, fabs(s->cg), s->wheelbase);
    fprintf(f, "driveline:\n  ratio: 1\n  efficiency: %.10g\n  wheel_radius_m: %.10g\n"
               "  wheel_inertia_kgm2: %.10g\n",
            s->trans_eff, s->r_wheel, s->j_wheel * s->n_wheels);
    /* FASTSim's regen share max_regen / (1 + 500 exp(-0.99 (mph + 1))) is half
    ** its top at 5.28 mph: a linear fade to 2 x 5.28 mph has that midpoint */
    fprintf(f, "brakes:\n  max_torque_nm: 20000\n  blending: parallel\n"
               "  regen_share: %.10g\n  regen_fade_speed_kmh: %.6g\n",
            s->max_regen, 2.0 * (log(500.0) / 0.99 - 1.0) * HEV_MPH_TO_MPS * HEV_MPS_TO_KMH);
    if (s->conv) {
        put_engine(f, s);
        fprintf(f, "operating_line: {power_kw: [0, %.10g], speed_rpm: [%g, %g]}\n", s->fc_kw,
                FS_ENGINE_RPM, FS_ENGINE_RPM);
        fprintf(f, "accessory_power_w: %.10g\nalternator_efficiency: %.10g\n"
                   "ambient_temp_c: 25\nems:\n  strategy: engine\n",
                s->aux_kw * 1e3, s->alt_eff);
        return;
    }
    if (s->bev) {
        fprintf(f, "motor_ratio: %.8g\n", 0.8 * FS_MOTOR_RPM_MAX * HEV_RPM_TO_RADS * s->r_wheel / 45.0);
        put_motor(f, "motor", s, s->mc_kw, false);
        put_store(f, s);
        fprintf(f, "accessory_power_w: %.10g\n", s->aux_kw * 1e3);
        fprintf(f, "soc_initial: %.10g\nsoc_min: %.10g\nsoc_max: %.10g\nambient_temp_c: 25\n"
                   "ems:\n  strategy: electric\n",
                s->soc_max, s->soc_min, s->soc_max);
        return;
    }
    put_engine(f, s);
    if (s->h2fc) {
        put_motor(f, "generator", s, s->fc_kw, true);
        /* the traction motor geared so 45 m/s turns it at 80 % of its maximum */
        fprintf(f, "generator_ratio: 1\nmotor_ratio: %.8g\n",
                0.8 * FS_MOTOR_RPM_MAX * HEV_RPM_TO_RADS * s->r_wheel / 45.0);
    }
    put_motor(f, "motor", s, s->mc_kw, false);
    put_store(f, s);
    fprintf(f, "operating_line: {power_kw: [0, %.10g], speed_rpm: [%g, %g]}\n", s->fc_kw,
            FS_ENGINE_RPM, FS_ENGINE_RPM);
    fprintf(f, "accessory_power_w: %.10g\n", s->aux_kw * 1e3);
    double mid = 0.5 * (s->soc_min + s->soc_max);
    fprintf(f, "soc_initial: %.10g\nsoc_min: %.10g\nsoc_max: %.10g\nambient_temp_c: 25\n", mid,
            s->soc_min, s->soc_max);
    fprintf(f, "ems:\n  strategy: %s\n  soc_target: %.10g\n  soc_low: %.10g\n"
               "  soc_high: %.10g\n  soc_ev_min: %.10g\n",
            s->h2fc ? "power_follower" : "fastsim", mid, s->soc_min + 0.05 * (s->soc_max - s->soc_min),
            s->soc_max - 0.05 * (s->soc_max - s->soc_min), s->soc_min + 0.1 * (s->soc_max - s->soc_min));
    fprintf(f, "  v_engine_on_kmh: %.10g\n  p_on_threshold_kw: %.10g\n  p_off_threshold_kw: %.10g\n"
               "  t_min_on_s: %.10g\n  k_soc_kw: %.10g\n",
            s->mph_fc_on * HEV_MPH_TO_MPS * HEV_MPS_TO_KMH, s->kw_fc_on, 0.5 * s->kw_fc_on, s->t_min_on,
            s->fc_kw * 2.0);
    fprintf(f, "  fastsim:\n    accel_buffer_mph: %.10g\n    accel_buffer_soc_share: %.10g\n"
               "    high_acc_buffer_soc: %.10g\n    chg_to_fc_max_eff: %.10g\n"
               "    dischg_to_fc_max_eff: %.10g\n    idle_fc_kw: %.10g\n    max_regen: %.10g\n"
               "    ess_to_fuel_ok_error: %.10g\n    stop_start: %s\n"
               "    max_fc_eff_kw: %.10g\n    mc_peak_eff: %.10g\n    ess_max_kwh: %.10g\n",
            s->accel_mph, s->accel_perc, s->perc_high_acc, s->chg_perc, s->dischg_perc,
            s->idle_kw, s->max_regen, s->ess_ok_err, s->stop_start ? "true" : "false",
            max_fc_eff_kw(s), mc_peak(s), s->ess_kwh);
    (void)v;
}

hev_status hev_fs_write_vehicle(const hev_fs_vehicle *v, const char *path, hev_error *err)
{
    fs_spec s;
    hev_status st = spec_read(v, &s, err);
    if (st)
        return st;
    hev_outfile o;
    if ((st = hev_outfile_open(&o, path, err)))
        return st;
    FILE *f = o.f;
    fprintf(f, "# Imported from FASTSim by `hevsim import fastsim` (docs/fastsim.md).\n");
    fprintf(f, "kind: vehicle\nname: ");
    put_str(f, s.name);
    fprintf(f, "\nsource:\n  input: ");
    put_str(f, v->file);
    if (s.has_selection)
        fprintf(f, "\n  selection: %d", s.selection);
    fprintf(f, "\n  scenario_name: ");
    put_str(f, s.name);
    char note[1200];
    snprintf(note, sizeof note,
             "FASTSim %s%s; test mass from %s; architecture and every mapping: docs/fastsim.md",
             s.pt, s.h2fc ? " with an H2 fuel cell (fc_eff_type H2FC)" : "", s.mass_src);
    fprintf(f, "\n  note: ");
    put_str(f, note);
    fputc('\n', f);
    put_vehicle(f, v, &s);
    if (ferror(f)) {
        hev_outfile_abort(&o);
        return hev_error_set(err, HEV_ERR_IO, path, 0, 0, "", "write failed");
    }
    return hev_outfile_commit(&o, err);
}

void hev_fs_file_name(const hev_fs_vehicle *v, char *out, size_t size)
{
    const hev_fs_value *c = hev_fs_get(v, "Scenario name");
    if (!c)
        c = hev_fs_get(v, "scenario_name");
    const hev_fs_value *sel = hev_fs_get(v, "selection");
    char slug[120];
    size_t n = 0;
    for (const char *p = c ? c->text : "vehicle"; *p && n + 1 < sizeof slug; ++p)
        slug[n++] = (char)((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') ||
                                   (*p >= '0' && *p <= '9') || *p == '-'
                               ? *p
                               : '_');
    slug[n] = '\0';
    snprintf(out, size, "%s%s%s.yaml", sel ? sel->text : "", sel ? "_" : "", slug);
}

hev_status hev_fastsim_import(const char *file, int selection, const char *out_dir,
                              hev_fastsim_written_fn fn, void *ctx, hev_error *err)
{
    hev_fs_file f;
    hev_status st = hev_fs_read(file, &f, err);
    if (st)
        return st;
    int done = 0;
    char (*paths)[1100] = calloc((size_t)f.n, sizeof *paths);
    if (!paths) {
        hev_fs_file_free(&f);
        return hev_error_set(err, HEV_ERR_NOMEM, file, 0, 0, "", "out of memory");
    }
    for (int i = 0; i < f.n && st == HEV_OK; ++i) {
        double sel = -1;
        bool given = false;
        if ((st = hev_fs_num(&f.veh[i], "selection", false, -1, &sel, &given, err)))
            break;
        if (selection >= 0 && (!given || (int)sel != selection))
            continue;
        char name[256];
        hev_fs_file_name(&f.veh[i], name, sizeof name);
        snprintf(paths[done], sizeof paths[done], "%s/%s", out_dir, name);
        if ((st = hev_fs_write_vehicle(&f.veh[i], paths[done], err)))
            break;
        ++done;
    }
    if (st == HEV_OK && done == 0)
        st = hev_error_set(err, HEV_ERR_NOT_FOUND, file, 0, 0, "--row",
                           "no vehicle with selection %d", selection);
    for (int i = 0; i < done; ++i) {
        if (st != HEV_OK) {
            remove(paths[i]);
        } else if (fn) {
            fn(paths[i], paths[i], ctx);
        }
    }
    free(paths);
    hev_fs_file_free(&f);
    return st;
}
