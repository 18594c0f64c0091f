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

/*
** The i-th directory searched for shipped data: each entry of
** HEVSIM_DATA_PATH (colon-separated, empty entries skipped), then the
** built-in data directory when there is one (hev_data_dir, data_dir.c).
*/
bool hev_data_search_dir(int i, char *out, size_t size)
{
    if (i < 0 || !out || size == 0)
        return false;
    const char *env = getenv("HEVSIM_DATA_PATH");
    int k = 0;
    for (const char *p = env ? env : ""; *p;) {
        const char *e = strchr(p, ':');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        if (len > 0 && k++ == i) {
            snprintf(out, size, "%.*s", (int)len, p);
            return true;
        }
        p += len + (e ? 1 : 0);
    }
    return i == k && hev_data_dir(out, size) == HEV_OK;
}

hev_status hev_find_shipped(const char *name, char *out, size_t size)
{
    if (!name || !out || size == 0)
        return HEV_ERR_ARG;
    if (name[0] == '/' || !name[0]) {
        out[0] = '\0';
        return HEV_ERR_NOT_FOUND;
    }
    char dir[1024];
    for (int i = 0; hev_data_search_dir(i, dir, sizeof dir); ++i) {
        snprintf(out, size, "%s/%s", dir, name);
        if (exists(out))
            return HEV_OK;
    }
    out[0] = '\0';
    return HEV_ERR_NOT_FOUND;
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
