/*
** cmd_report.c - `hevsim report VEHICLE [--cycle C] [--ems E] [--forward |
** --dynamic] [--dt S] [--soc X] [--out report.pdf]`: runs the vehicle once
** and writes one page (A4, PDF by PLplot's pdfcairo driver; .png and .svg
** too, by the name's ending) with the run's summary, the energy audit as a
** table and as bars, the time series, the mode and gear timeline and the
** operating points on the engine and motor maps (those the vehicle has).
** The figures are the ones of `hevsim plot` (plot.h), drawn into parts of
** the page. See docs/plots.md.
*/
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <plplot.h>

#include "cli.h"
#include "cli_opt.h"
#include "cli_out.h"
#include "hevsim/units.h"
#include "plot.h"
#include "run_util.h"

/* A4 portrait in points (PDF); PNG and SVG get the same size in pixels x 2. */
enum { A4_W = 595, A4_H = 842 };

typedef struct report_args {
    const char *vehicle, *cycle, *ems, *out;
    bool forward, dynamic;
    double dt, soc;
} report_args;

/* Parses the options; -1 when parsed, else the exit code. */
static int report_parse(int argc, char **argv, report_args *a)
{
    memset(a, 0, sizeof *a);
    a->dt = -1.0;
    a->soc = -1.0;
    const cli_opt opts[] = {
        {.name = "out", .kind = CLI_OPT_STRING, .s = &a->out, .unit = "FILE.pdf",
         .def = "report.pdf", .help = "the page (.pdf; .png or .svg also)"},
        cli_cycle_opt(&a->cycle),
        cli_forward_opt(&a->forward),
        cli_dynamic_opt(&a->dynamic),
        cli_ems_opt(&a->ems),
        cli_run_dt_opt(&a->dt),
        cli_soc_opt(&a->soc),
        {.name = NULL},
    };
    const cli_optspec spec = cli_vehicle_spec("report", opts);
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0)
        return rc;
    a->vehicle = pos.v[0];
    if (!a->cycle)
        a->cycle = "udds";
    if (!a->out)
        a->out = "report.pdf";
    return cli_mode_check("report", a->forward, a->dynamic);
}

/* One "label  value" line of a table at page y; returns the next y. */
static double table_line(double x0, double x1, double y, double ch, const char *label,
                         const char *value)
{
    plot_page_text(x0, y, 0.0, ch, 0.6 * (x1 - x0), label);
    plot_page_text(x1, y, 1.0, ch, 0.4 * (x1 - x0), value);
    return y - 0.0135 * ch / 0.6;
}

/* The summary: distance, fuel, SOC-corrected figure, CO2, electricity, SOC. */
static void draw_summary(const hev_vehicle *veh, const hev_results *r, double x0, double x1,
                         double y, double ch)
{
    char v[96];
    plot_page_text(x0, y, 0.0, 1.1 * ch, x1 - x0, "summary");
    y -= 0.018;
    snprintf(v, sizeof v, "%.3f km", r->distance_m / 1e3);
    y = table_line(x0, x1, y, ch, "distance", v);
    if (veh->has_engine) {
        snprintf(v, sizeof v, "%.4f L", r->fuel_l);
        y = table_line(x0, x1, y, ch, "fuel", v);
        snprintf(v, sizeof v, "%.3f L/100 km", r->fuel_l_per_100km);
        y = table_line(x0, x1, y, ch, "fuel economy", v);
        if (veh->has_store) {
            snprintf(v, sizeof v, "%.3f L/100 km", r->fuel_l_per_100km_soc_corrected);
            y = table_line(x0, x1, y, ch, "SOC-corrected (balanced)", v);
        }
        snprintf(v, sizeof v, "%.1f g/km", r->co2_g_per_km);
        y = table_line(x0, x1, y, ch, "CO2", v);
        snprintf(v, sizeof v, "%.0f s, %d starts", r->engine_on_s, r->engine_starts);
        y = table_line(x0, x1, y, ch, "engine on", v);
    }
    if (veh->has_store) {
        snprintf(v, sizeof v, "%.1f Wh/km", r->elec_wh_per_km);
        y = table_line(x0, x1, y, ch, "store energy out", v);
        snprintf(v, sizeof v, "%.3f -> %.3f", r->soc_initial, r->soc_final);
        y = table_line(x0, x1, y, ch, "SOC", v);
    }
    snprintf(v, sizeof v, "%s", r->trace_miss ? "MISSED" : "followed");
    table_line(x0, x1, y, ch, "trace", v);
}

/* The audit as a table: each term in MJ; the balance's residual. */
static void draw_audit_table(const hev_audit *a, double x0, double x1, double y, double ch)
{
    const struct {
        const char *label;
        double v;
    } rows[] = {
        {"fuel (LHV)", a->fuel_j},          {"store (net released)", a->store_j},
        {"starter battery", a->starter_j},  {"aero + rolling + grade", a->aero_j + a->rolling_j + a->grade_j},
        {"kinetic + rotating", a->kinetic_j + a->rotating_j},
        {"engine loss", a->loss_engine_j},  {"generator + motor loss", a->loss_generator_j + a->loss_motor_j},
        {"driveline loss", a->loss_transmission_j + a->loss_converter_j + a->loss_final_drive_j},
        {"friction brakes", a->loss_brake_j}, {"store loss", a->loss_store_j},
        {"accessories", a->accessory_j},
    };
    char v[64];
    plot_page_text(x0, y, 0.0, 1.1 * ch, x1 - x0, "energy audit (MJ)");
    y -= 0.018;
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; ++i) {
        snprintf(v, sizeof v, "%.4f", rows[i].v / 1e6);
        y = table_line(x0, x1, y, ch, rows[i].label, v);
    }
    snprintf(v, sizeof v, "%.1e", a->residual_rel);
    table_line(x0, x1, y, ch, "residual (relative)", v);
}

/* The page: header and tables; the time series and the modes; the engine
** and motor maps (those the vehicle has); the audit's bars, beside the
** generator's map when there is one. */
static void draw_report(const hev_vehicle *veh, const hev_results *r, const plot_table *t,
                        const char *csv, const char *title, const char *sub, double ch)
{
    const plot_area head = {0.05, 0.95, 0.0, 0.95, ch};
    plot_titles(&head, 0.942, title, sub);
    draw_summary(veh, r, 0.05, 0.46, 0.925, 0.62 * ch);
    draw_audit_table(&r->audit, 0.54, 0.95, 0.925, 0.62 * ch);
    const double fch = 0.5 * ch;
    int xc = plot_table_find(t, "time_s"), np = 0;
    plot_panel p[PLOT_MAX_PANELS];
    plot_series_default(t, xc < 0 ? 0 : xc, p, &np);
    if (np > 4)
        np = 4; /* speed, engine, store, SOC: the fuel is in the summary */
    const plot_area cells[] = {{0.0, 0.5, 0.53, 0.775, fch}, {0.5, 1.0, 0.53, 0.775, fch},
                               {0.0, 0.5, 0.27, 0.515, fch}, {0.5, 1.0, 0.27, 0.515, fch},
                               {0.0, 1.0, 0.0, 0.25, fch}};
    if (np > 0)
        plot_series_draw(t, xc < 0 ? 0 : xc, p, np, false, &cells[0], "time series", "");
    plot_modes_fig *mf = NULL;
    if (plot_modes_prepare(csv, t, &mf) == CLI_EXIT_OK)
        plot_modes_draw(mf, &cells[1], "modes and gears", "");
    plot_modes_free(mf);
    int k = 2;
    const char *maps[] = {veh->has_engine ? "engine" : NULL, veh->has_motor ? "motor" : NULL};
    for (size_t i = 0; i < 2 && k < 4; ++i) {
        plot_map_fig *f = NULL;
        if (maps[i] && plot_map_prepare(t, veh, maps[i], &f) == CLI_EXIT_OK) {
            plot_map_draw(f, &cells[k++], !strcmp(maps[i], "engine") ? "engine map" : "motor map", "");
        }
        plot_map_free(f);
    }
    /* a generator (series, power split): its map beside the audit's bars */
    const plot_area half[2] = {{0.0, 0.5, 0.0, 0.25, fch}, {0.5, 1.0, 0.0, 0.25, fch}};
    bool gen = false;
    plot_map_fig *g = NULL;
    if (veh->has_generator && plot_map_prepare(t, veh, "mg1", &g) == CLI_EXIT_OK) {
        plot_map_draw(g, &half[1], "generator (MG1) map", "");
        gen = true;
    }
    plot_map_free(g);
    plot_audit_draw(&r->audit, gen ? &half[0] : &cells[4], "energy audit", "");
}

/* Runs the vehicle, writes its series beside the page, draws the page. */
static int report_run(const report_args *a, const hev_vehicle *veh, const hev_cycle *cyc,
                      const char *dest)
{
    hev_sim_options opt = cli_sim_options(a->forward, a->dynamic, a->dt, a->ems, a->soc);
    hev_sim *sim = NULL;
    hev_results res;
    char csv[1200];
    snprintf(csv, sizeof csv, "%s.csv.tmp.%ld", dest, (long)getpid());
    hev_error err;
    int rc = cli_run_sim(veh, cyc, &opt, &sim, &res);
    if (rc == CLI_EXIT_OK && hev_sim_write_csv(sim, csv, &err) != HEV_OK)
        rc = cli_fail(&err);
    if (rc == CLI_EXIT_OK)
        rc = cli_soc_correct(veh, sim, &res);
    hev_sim_free(sim);
    plot_table t;
    if (rc == CLI_EXIT_OK && plot_table_read(csv, &t, &err) != HEV_OK)
        rc = cli_fail(&err);
    else if (rc == CLI_EXIT_OK) {
        plot_meta m;
        plot_meta_read(csv, &m);
        char title[400], sub[600];
        snprintf(title, sizeof title, "hevsim report: %s on %s", veh->name, cyc->name);
        plot_subtitle(&m, &t, false, sub, sizeof sub);
        const bool pdf = !strcmp(plot_device_for(a->out), "pdfcairo");
        const int w = pdf ? A4_W : 2 * A4_W, h = pdf ? A4_H : 2 * A4_H;
        plot_page pg;
        if ((rc = plot_page_begin(&pg, a->out, dest, w, h)) == CLI_EXIT_OK) {
            draw_report(veh, &res, &t, csv, title, sub, plot_char_scale(w, h));
            rc = plot_page_end(&pg);
        }
        plot_table_free(&t);
    }
    remove(csv);
    return rc;
}

int cmd_report(int argc, char **argv)
{
    report_args a;
    int rc = report_parse(argc, argv, &a);
    if (rc >= 0)
        return rc;
    if ((rc = cli_out_check("report", "out", a.out, plot_fig_exts)) != CLI_EXIT_OK)
        return rc;
    hev_error err;
    hev_vehicle *veh = NULL;
    if (hev_vehicle_load_by_name(a.vehicle, &veh, &err) != HEV_OK)
        return cli_fail_lookup(&err, CLI_NAME_VEHICLE, a.vehicle);
    hev_cycle cyc;
    memset(&cyc, 0, sizeof cyc);
    if (hev_cycle_load(a.cycle, &cyc, &err) != HEV_OK) {
        hev_vehicle_free(veh);
        return cli_fail_lookup(&err, CLI_NAME_CYCLE, a.cycle);
    }
    rc = report_run(&a, veh, &cyc, a.out);
    if (rc == CLI_EXIT_OK)
        printf("%s: %s on %s\n", a.out, veh->name, cyc.name);
    hev_cycle_free(&cyc);
    hev_vehicle_free(veh);
    return rc;
}
