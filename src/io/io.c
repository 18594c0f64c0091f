/* io.c - data file search and atomic output files (see io.h). */
#define _POSIX_C_SOURCE 200809L
#include "hevsim/io.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* A readable regular file: a directory, pipe or device named like a data
** file is not one (and must not shadow the data file). */
static int exists(const char *p)
{
    struct stat sb;
    return stat(p, &sb) == 0 && S_ISREG(sb.st_mode) && access(p, R_OK) == 0;
}

hev_status hev_find_data(const char *name, char *out, size_t size)
{
    if (!name || !out || size == 0)
        return HEV_ERR_ARG;
    if (exists(name)) {
        snprintf(out, size, "%s", name);
        return HEV_OK;
    }
    return hev_find_shipped(name, out, size);
}

hev_status hev_find_shipped(const char *name, char *out, size_t size)
{
    if (!name || !out || size == 0)
        return HEV_ERR_ARG;
    if (name[0] == '/' || !name[0]) {
        out[0] = '\0';
        return HEV_ERR_NOT_FOUND;
    }
    const char *env = getenv("HEVSIM_DATA_PATH");
    if (env && *env) {
        const char *p = env;
        while (*p) {
            const char *e = strchr(p, ':');
            size_t len = e ? (size_t)(e - p) : strlen(p);
            if (len > 0) {
                snprintf(out, size, "%.*s/%s", (int)len, p, name);
                if (exists(out))
                    return HEV_OK;
            }
            p += len + (e ? 1 : 0);
        }
    }
    snprintf(out, size, "%s/%s", HEV_DATA_DIR, name);
    if (exists(out))
        return HEV_OK;
    out[0] = '\0';
    return HEV_ERR_NOT_FOUND;
}

const char *hev_shared_dir(void)
{
    const char *env = getenv("HEVSIM_SHARED_DIR");
    return env && *env ? env : HEV_SHARED_DIR;
}

hev_status hev_outfile_open(hev_outfile *o, const char *path, hev_error *err)
{
    memset(o, 0, sizeof *o);
    snprintf(o->path, sizeof o->path, "%s", path);
    snprintf(o->tmp, sizeof o->tmp, "%s.tmp.%ld", path, (long)getpid());
    o->f = fopen(o->tmp, "w");
    if (!o->f)
        return hev_error_set(err, HEV_ERR_IO, path, 0, 0, NULL, "cannot write: %s",
                             strerror(errno));
    return HEV_OK;
}

hev_status hev_outfile_commit(hev_outfile *o, hev_error *err)
{
    if (!o->f)
        return HEV_ERR_ARG;
    int bad = ferror(o->f);
    bad |= fclose(o->f);
    o->f = NULL;
    if (bad || rename(o->tmp, o->path) != 0) {
        int e = errno;
        remove(o->tmp);
        return hev_error_set(err, HEV_ERR_IO, o->path, 0, 0, NULL, "cannot write: %s",
                             strerror(e));
    }
    return HEV_OK;
}

void hev_outfile_abort(hev_outfile *o)
{
    if (o->f) {
        fclose(o->f);
        o->f = NULL;
        remove(o->tmp);
    }
}
