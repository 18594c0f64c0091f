/*
** fuzz_set.c - libFuzzer harness for --set overrides applied to a shipped
** vehicle (hev_vehicle_load_with, what `hevsim sweep --set` calls). The input
** is up to 8 lines KEY=VALUE; the vehicle is one of the shipped five, chosen
** by the input's length. Never a crash, hang, leak or undefined behaviour; a
** failure always has a message; a vehicle loaded is freed.
*/
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "hevsim/vehicle.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define MAX_SETS 8

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const char *const vehicles[] = {"seed-series", "seed-parallel", "conventional",
                                           "power-split", "bev"};
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    hev_override ov[MAX_SETS];
    int n = 0;
    for (char *line = text; line && n < MAX_SETS;) {
        char *nl = strchr(line, '\n');
        if (nl)
            *nl = '\0';
        char *eq = strchr(line, '=');
        if (eq && eq != line) {
            *eq = '\0';
            ov[n].key = line;
            ov[n].value = eq + 1;
            ++n;
        }
        line = nl ? nl + 1 : NULL;
    }
    hev_vehicle *v = NULL;
    hev_error err;
    hev_status s = hev_vehicle_load_with(vehicles[size % 5], ov, n, &v, &err);
    if (s != HEV_OK && (!err.message[0] || v))
        abort();
    hev_vehicle_free(v);
    free(text);
    return 0;
}
