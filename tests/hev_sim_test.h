/*
** hev_sim_test.h - fixtures shared by the vehicle/simulation tests: load a
** shipped vehicle or a shared drive cycle, failing the test with the
** located error message when that is not possible.
*/
#ifndef HEV_SIM_TEST_H
#define HEV_SIM_TEST_H

#include "hev_test.h"

#include <string.h>

#include "hevsim/cycle.h"
#include "hevsim/io.h"
#include "hevsim/vehicle.h"

/* A shipped vehicle (data/vehicles/NAME.yaml) or a vehicle file. */
static inline hev_vehicle *hev_test_vehicle(const char *name)
{
    hev_error err;
    hev_vehicle *v = NULL;
    if (hev_vehicle_load_by_name(name, &v, &err) != HEV_OK) {
        char buf[1600];
        hev_error_format(&err, buf, sizeof buf);
        fail_msg("%s: %s", name, buf);
    }
    return v;
}

/* A cycle of ../shared/cycles, read in place (NAME.csv). */
static inline void hev_test_cycle(const char *name, hev_cycle *c)
{
    char path[4096];
    hev_error err;
    memset(c, 0, sizeof *c);
    snprintf(path, sizeof path, "%s/cycles/%s.csv", hev_shared_dir(), name);
    if (hev_cycle_load(path, c, &err) != HEV_OK)
        fail_msg("cannot load %s: %s", path, err.message);
}

#endif /* HEV_SIM_TEST_H */
