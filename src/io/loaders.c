/* loaders.c - loading a definition file of one kind (see loaders.h). */
#define _POSIX_C_SOURCE 200809L
#include "io/loaders.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "hevsim/io.h"

/*
** A reference is looked up beside the file that holds it, then in the
** folder above that one (the data tree the file sits in: a shipped shift
** file names `transmissions/at6.yaml`), then in HEVSIM_DATA_PATH and data/
** (hev_find_shipped); never relative to the current directory, so a copied
** data tree uses its own files. An absolute name is taken as it is.
*/
hev_status hev_cfg_find_ref(hev_cfg *c, hev_node *n, const char *name, char *path,
                            size_t size)
{
    if (!name[0])
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "an empty file name");
    char cand[2][1200];
    int nc = 0;
    if (name[0] == '/') {
        snprintf(cand[nc++], sizeof cand[0], "%s", name);
    } else {
        snprintf(cand[nc++], sizeof cand[0], "%s/%s", c->dir[0] ? c->dir : ".", name);
        snprintf(cand[nc++], sizeof cand[0], "%s/../%s", c->dir[0] ? c->dir : ".", name);
    }
    const char *odd = NULL; /* the first candidate that exists but is no file */
    bool odd_dir = false;
    for (int i = 0; i < nc; ++i) {
        struct stat sb;
        if (stat(cand[i], &sb) != 0)
            continue;
        if (S_ISREG(sb.st_mode)) {
            snprintf(path, size, "%s", cand[i]);
            return HEV_OK;
        }
        if (!odd) {
            odd = cand[i];
            odd_dir = S_ISDIR(sb.st_mode);
        }
    }
    if (name[0] != '/' && hev_find_shipped(name, path, size) == HEV_OK)
        return HEV_OK;
    if (odd)
        return hev_cfg_error_at(c, n, HEV_ERR_IO, "'%s' (%s) is %s", name, odd,
                                odd_dir ? "a directory, not a file"
                                        : "not a regular file (a named pipe, device or socket)");
    return hev_cfg_error_at(c, n, HEV_ERR_NOT_FOUND,
                            "cannot find the file '%s' (looked beside %s, in the folder above "
                            "it, in HEVSIM_DATA_PATH and in data/)",
                            name, c->path);
}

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
    hev_status s = e->status ? e->status : HEV_ERR_VALUE;
    if (n || !e->key[0])
        return hev_cfg_error_at(c, n ? n : map, s, "%s", e->message);
    return hev_cfg_error_at(c, map, s, "%s: %s", e->key, e->message); /* an internal name */
}
