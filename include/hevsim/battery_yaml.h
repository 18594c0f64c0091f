/*
** battery_yaml.h - a battery definition written as a battery file (kind:
** battery, the schema of data/batteries/seed_table33.yaml and
** docs/battery.md) that hev_battery_def_load and `hevsim check` read back,
** and that a vehicle names under store: (e.g. `hevsim chemistry nmc
** --energy-kwh 1.3 --power-kw 30 --voltage 200 --out pack.yaml`).
*/
#ifndef HEVSIM_BATTERY_YAML_H
#define HEVSIM_BATTERY_YAML_H

#include <stdio.h>

#include "hevsim/battery.h"
#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
** Writes d to f as YAML with libfyaml's emitter (every text escaped). The
** tables are written at cell level on the union of their SOC and
** temperature breakpoints, each evaluated there: a piecewise-linear table
** evaluated at a superset of its own breakpoints is the same function, so
** the file reads back to the same model (numbers printed to 17 digits; the
** temperatures go through degC). source: the file's source note (NULL: a
** generic one). Errors: HEV_ERR_TABLE when the union has more breakpoints
** than a table may hold or the tables' out-of-range rules differ,
** HEV_ERR_NOMEM, HEV_ERR_IO.
*/
hev_status hev_battery_def_write_yaml(const hev_battery_def *d, const char *source, FILE *f,
                                      hev_error *err);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_BATTERY_YAML_H */
