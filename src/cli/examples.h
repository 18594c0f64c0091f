/*
** examples.h - the seed's worked examples as `hevsim example ID`.
** Each prints its key figures (or one JSON object with --json) and, with
** --out FILE, writes its time series as CSV.
*/
#ifndef HEVSIM_EXAMPLES_H
#define HEVSIM_EXAMPLES_H

#include "cli.h"

typedef int (*example_fn)(const cli_opts *o);

typedef struct example_entry {
    const char *id;      /* "3.1" */
    example_fn run;
    const char *summary; /* one line */
} example_entry;

/* One per example (ex_*.c); registered in cmd_example.c. */
int ex_engine_cranking(const cli_opts *o); /* 3.1 (ex_engine.c) */
int ex_engine_idle(const cli_opts *o);     /* 3.2 (ex_engine.c) */
int ex_battery_profile(const cli_opts *o);  /* 3.5 (ex_battery.c) */
int ex_ecvt_sweep(const cli_opts *o);       /* ecvt (ex_ecvt.c) */
int ex_series_udds(const cli_opts *o);         /* 3.3 (ex_vehicle.c) */
int ex_series_us06_current(const cli_opts *o); /* 3.4 (ex_vehicle.c) */
int ex_launch(const cli_opts *o);              /* launch (ex_launch.c) */

#endif /* HEVSIM_EXAMPLES_H */
