/* loaders.c - loading a definition file of one kind (see loaders.h). */
#include "io/loaders.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hevsim/io.h"

hev_status hev_def_load_file(const char *path, const char *kind, hev_def_init_fn init,
                             hev_def_read_fn read, void *def, size_t size, hev_error *err)
{
    hev_error_clear(err);
    if (!path || !def)
        return hev_error_set(err, HEV_ERR_ARG, path, 0, 0, NULL, "no file given");
    char full[1024];
    if (hev_find_data(path, full, sizeof full) != HEV_OK)
        snprintf(full, sizeof full, "%s", path); /* open reports what is wrong */
    hev_cfg c;
    hev_status s = hev_cfg_open(&c, full, err);
    if (s != HEV_OK)
        return s;
    void *tmp = malloc(size);
    if (!tmp) {
        hev_cfg_close(&c);
        return hev_error_set(err, HEV_ERR_NOMEM, full, 0, 0, NULL, "out of memory");
    }
    init(tmp);
    hev_node *root = hev_cfg_root(&c);
    s = root ? hev_cfg_expect_kind(&c, root, kind) : err->status;
    if (s == HEV_OK)
        s = read(&c, root, tmp);
    if (s == HEV_OK)
        memcpy(def, tmp, size);
    else if (!err->file[0]) /* a validate() message: still name the file */
        snprintf(err->file, sizeof err->file, "%.500s", full);
    free(tmp);
    hev_cfg_close(&c);
    return s;
}

hev_status hev_def_check(hev_cfg *c, hev_node *root, const char *kind, hev_def_init_fn init,
                         hev_def_read_fn read, size_t size)
{
    hev_status s = hev_cfg_expect_kind(c, root, kind);
    if (s != HEV_OK)
        return s;
    void *tmp = malloc(size);
    if (!tmp)
        return hev_cfg_error_at(c, root, HEV_ERR_NOMEM, "out of memory");
    init(tmp);
    s = read(c, root, tmp);
    if (s != HEV_OK && c->err && !c->err->file[0])
        snprintf(c->err->file, sizeof c->err->file, "%.500s", c->path);
    free(tmp);
    return s;
}

hev_status hev_cfg_error_from(hev_cfg *c, hev_node *map, const hev_error *e)
{
    hev_node *n = NULL;
    if (e->key[0]) {
        char k[256];
        snprintf(k, sizeof k, "%s", e->key);
        k[strcspn(k, ".[")] = '\0';
        n = hev_cfg_get(c, map, k);
    }
    return hev_cfg_error_at(c, n ? n : map, e->status ? e->status : HEV_ERR_VALUE, "%s",
                            e->message);
}
