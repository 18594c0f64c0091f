/*
** consumer.c - a C program that uses libhevsim only as an installed
** library: built with `cc consumer.c $(pkg-config --cflags --libs hevsim)`
** (tests/cli_install.sh) or with find_package(hevsim) (CMakeLists.txt here).
**
**   consumer [VEHICLE [CYCLE [DATA_DIR]]]     defaults: power-split udds
**
** VEHICLE is a shipped name or a file; CYCLE a name found on the cycle search
** path (HEVSIM_CYCLE_PATH first, then the data directory's cycles/) or a file
** path. DATA_DIR, when given, is handed to hev_set_data_dir (a statically
** linked program outside the installed bin/ has no installed layout around
** it: `pkg-config --variable=datadir hevsim` names the folder). Prints the
** library's version and "fuel_l_per_100km V" (%.17g, so that the value can
** be compared exactly with `hevsim run --json`); exits 1 on an error.
*/
#include <stdio.h>

#include <hevsim/hevsim.h>

static int fail(const hev_error *err)
{
    char msg[1200];
    hev_error_format(err, msg, sizeof msg);
    fprintf(stderr, "consumer: %s\n", msg);
    return 1;
}

int main(int argc, char **argv)
{
    const char *vehicle = argc > 1 ? argv[1] : "power-split";
    const char *cycle_name = argc > 2 ? argv[2] : "udds";
    if (argc > 3)
        hev_set_data_dir(argv[3]);
    hev_error err;
    hev_vehicle *veh = NULL;
    if (hev_vehicle_load_by_name(vehicle, &veh, &err) != HEV_OK)
        return fail(&err);
    hev_cycle cycle = {0};
    if (hev_cycle_load(cycle_name, &cycle, &err) != HEV_OK) {
        hev_vehicle_free(veh);
        return fail(&err);
    }
    hev_sim_options opt = hev_sim_options_default();
    hev_results res;
    hev_status s = hev_simulate(veh, &cycle, &opt, &res, &err);
    hev_cycle_free(&cycle);
    hev_vehicle_free(veh);
    if (s != HEV_OK)
        return fail(&err);
    printf("libhevsim %s (headers %s, %d)\n", hev_version(), HEV_VERSION_STRING,
           hev_version_number());
    printf("fuel_l_per_100km %.17g\n", res.fuel_l_per_100km);
    return 0;
}
