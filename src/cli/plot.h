/*
** plot.h - `hevsim plot` (and `hevsim run ... --plot`): figures of a hevsim
** CSV drawn with PLplot. Private to the command line: the library does not
** depend on PLplot.
**
** A hevsim CSV has one header line naming each column with its unit as a
** suffix (time_s, speed_mps, engine_power_w, fuel_rate_g_per_s, soc ...) and
** numeric rows; a column whose first row is not a number (mode) is a text
** column, kept but not plottable.
*/
#ifndef HEVSIM_CLI_PLOT_H
#define HEVSIM_CLI_PLOT_H

#include <stdbool.h>

#include "hevsim/csv.h"
#include "hevsim/sim.h"
#include "hevsim/status.h"

/* ---- the CSV table (plot_csv.c, on the shared reader hev_csv_table) ----- */
/* A column: name, header_col, numeric (false: a text column, values not
** kept), first_line/first_col of its first value, v (nrow values in the
** file's units when numeric, else NULL). */
typedef hev_csv_column plot_column;
/* The table: file, ncol, nrow, col. */
typedef hev_csv_table plot_table;

/*
** Reads a CSV: header line, then rows with as many fields as the header.
** Errors name the place: "file:line:col: column: what is wrong"
** (HEV_ERR_PARSE / HEV_ERR_IO / HEV_ERR_NOMEM). On failure t holds nothing.
*/
hev_status plot_table_read(const char *path, plot_table *t, hev_error *err);
void plot_table_free(plot_table *t);
/* Index of the column called name, or -1. */
int plot_table_find(const plot_table *t, const char *name);

/* ---- the figure (cmd_plot.c) --------------------------------------------- */
typedef struct plot_opts {
    const char *out;   /* figure file, .svg or .png; NULL: the CSV's name with .svg */
    const char *dest;  /* NULL: write out (checked first, cli_out.h); else the
                       ** file to write the figure of out to (a command's
                       ** temporary name for it, already checked) */
    const char *x;     /* x column; NULL: the first column */
    const char *y;     /* panels "a,b+c,d" ('+' overlays in one panel); NULL: default set */
    const char *title; /* NULL: "hevsim: <csv file name>" */
} plot_opts;

/*
** Draws csv into o->out (written under a temporary name and renamed, so a
** failure leaves no file). Prints errors to stderr; returns the exit code:
** 0 ok, 2 bad CSV / column / option / output path, 1 the figure could not be
** produced (no driver, out of memory).
*/
int cli_plot_csv(const char *csv, const plot_opts *o);

/*
** `hevsim run ... --plot FIG`: plots the run's recorded series (sim has run),
** titled "VEHICLE on CYCLE (EMS, backward|forward|dynamic)", into dest (the run's
** temporary name for fig; messages name fig). csv: the CSV the run already
** wrote (--out), or NULL to write a temporary one beside dest and remove it
** afterwards. Returns an exit code as above.
*/
int cli_plot_run(const hev_sim *sim, const char *csv, const char *fig, const char *dest,
                 const char *vehicle, const char *cycle, const char *ems, const char *mode);
/* True if path names a figure format plot can write (.svg, .png). */
bool cli_plot_format_ok(const char *path);

#endif /* HEVSIM_CLI_PLOT_H */
