/* tx_io.c - file loading shared by the transmission modules (see tx_io.h). */
#include "tx_io.h"

#include <stdio.h>
#include <string.h>

#include "hevsim/io.h"
#include "loaders.h"

hev_status hev_tx_load(const char *path, const char *kind, hev_tx_read_fn read, void *def,
                       void *tmp, size_t size, hev_error *err)
{
    hev_error_clear(err);
    if (!path || !def || !tmp)
        return hev_error_set(err, HEV_ERR_ARG, path, 0, 0, NULL, "bad arguments");
    char full[1024];
    if (hev_find_data(path, full, sizeof full) != HEV_OK)
        snprintf(full, sizeof full, "%s", path);
    hev_cfg c;
    hev_status s = hev_cfg_open(&c, full, err);
    if (s != HEV_OK)
        return s;
    hev_node *root = hev_cfg_root(&c);
    if (!root) {
        hev_cfg_close(&c);
        return err->status;
    }
    memcpy(tmp, def, size);
    s = hev_cfg_expect_kind(&c, root, kind);
    if (s == HEV_OK)
        s = read(&c, root, tmp);
    hev_cfg_close(&c);
    if (s == HEV_OK)
        memcpy(def, tmp, size);
    return s;
}

hev_status hev_tx_validate_error(hev_cfg *c, hev_node *map, const hev_error *e)
{
    hev_node *n = NULL;
    if (e->key[0]) {
        char k[256];
        snprintf(k, sizeof k, "%s", e->key);
        char *br = strchr(k, '[');
        char *dot = strchr(k, '.');
        if (br)
            *br = '\0';
        if (dot)
            *dot = '\0';
        n = hev_cfg_get(c, map, k);
    }
    return hev_cfg_error_at(c, n ? n : map, e->status ? e->status : HEV_ERR_VALUE, "%s",
                            e->message);
}
