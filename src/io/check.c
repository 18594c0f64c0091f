/* check.c - `kind:` dispatch for validating data files (see check.h). */
#include "hevsim/check.h"

#include <stdio.h>
#include <string.h>

#include "io/loaders.h"

/* Each kind's reader (src/io/<what>_io.c) registers its file checker here. */
const hev_kind hev_kinds[] = {
    {"motor", hev_motor_check},
    {"battery", hev_battery_check},
    {"ultracap", hev_ultracap_check},
    {"chemistry", hev_chemistry_check_file},
    {"engine", hev_engine_check},
    {"planetary", hev_planetary_check},
    {"torque_converter", hev_tc_check},
    {"gearbox", hev_gearbox_check},
    {"shift", hev_shift_check},
    {"ecvt", hev_ecvt_check},
    {"vehicle", hev_vehicle_check},
    {NULL, NULL},
};

hev_status hev_cfg_expect_kind(hev_cfg *c, hev_node *root, const char *expected)
{
    char kind[64] = "";
    hev_status s = hev_cfg_str(c, root, "kind", kind, sizeof kind, true);
    if (s != HEV_OK)
        return s;
    if (strcmp(kind, expected) != 0)
        return hev_cfg_error_at(c, hev_cfg_get(c, root, "kind"), HEV_ERR_VALUE,
                                "expected kind '%s', found '%s'", expected, kind);
    return HEV_OK;
}

void hev_check_kinds(char *buf, size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    for (int i = 0; hev_kinds[i].name && n < size; ++i) {
        int w = snprintf(buf + n, size - n, "%s%s", i ? ", " : "", hev_kinds[i].name);
        if (w > 0)
            n += (size_t)w;
    }
}

/* Dispatches the open document c on its `kind:` and closes it. */
static hev_status check_open(hev_cfg *c, hev_error *err)
{
    hev_node *root = hev_cfg_root(c);
    if (!root) {
        hev_cfg_close(c);
        return err->status;
    }
    char kind[64] = "";
    hev_status s = hev_cfg_str(c, root, "kind", kind, sizeof kind, true);
    if (s == HEV_OK) {
        const hev_kind *k = hev_kinds;
        while (k->name && strcmp(k->name, kind) != 0)
            ++k;
        if (k->name) {
            s = k->check(c, root);
        } else {
            char list[512];
            hev_check_kinds(list, sizeof list);
            s = hev_cfg_error_at(c, hev_cfg_get(c, root, "kind"), HEV_ERR_VALUE,
                                 "unknown kind '%s' (known: %s)", kind, list);
        }
    }
    hev_cfg_close(c);
    return s;
}

hev_status hev_check_file(const char *path, hev_error *err)
{
    hev_cfg c;
    hev_error_clear(err);
    hev_status s = hev_cfg_open(&c, path, err);
    return s == HEV_OK ? check_open(&c, err) : s;
}

hev_status hev_check_text(const char *name, const char *text, size_t len, hev_error *err)
{
    hev_cfg c;
    hev_error_clear(err);
    hev_status s = hev_cfg_open_mem(&c, name, text, len, err);
    return s == HEV_OK ? check_open(&c, err) : s;
}
