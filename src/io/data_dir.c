/*
** data_dir.c - where the shipped data are, found at run time (io.h,
** docs/install.md). Nothing of the source tree is compiled in:
**   1. the directory the application set (hev_set_data_dir);
**   2. beside the module holding this code: the shared library (dladdr) or
**      the program it is linked into (/proc/self/exe), the installed layout
**      <libdir or bindir>/<relative path to share/hevsim/data>;
**   3. a build tree: CMake writes hevsim-build-tree.txt next to the programs
**      and the library it builds, naming the source tree; only then are the
**      source tree's data/ and ../shared used.
** HEVSIM_DATA_PATH comes before all of these (io.c), HEVSIM_SHARED_DIR before
** the build tree's ../shared.
*/
#define _GNU_SOURCE /* dladdr */
#include "hevsim/io.h"

#include <dlfcn.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Relative paths from the installed program / library to the data (set by
** CMake from GNUInstallDirs; these defaults are its defaults). */
#ifndef HEV_REL_BIN_DATA
#define HEV_REL_BIN_DATA "../share/hevsim/data"
#endif
#ifndef HEV_REL_LIB_DATA
#define HEV_REL_LIB_DATA "../share/hevsim/data"
#endif
#define HEV_BUILD_MARKER "hevsim-build-tree.txt"

/* The application's data directory (hev_set_data_dir); "" when unset. */
static char app_data_dir[1024];

void hev_set_data_dir(const char *dir)
{
    snprintf(app_data_dir, sizeof app_data_dir, "%s", dir ? dir : "");
}

static int is_dir(const char *p)
{
    struct stat sb;
    return stat(p, &sb) == 0 && S_ISDIR(sb.st_mode);
}

/* The source tree a build tree's marker in dir names (its first line, an
** absolute path); false when dir holds no marker. */
static int build_tree_source(const char *dir, char *src, size_t size)
{
    char p[PATH_MAX + 40];
    snprintf(p, sizeof p, "%s/%s", dir, HEV_BUILD_MARKER);
    FILE *f = fopen(p, "r");
    if (!f)
        return 0;
    int ok = fgets(src, (int)size, f) != NULL;
    fclose(f);
    if (ok)
        src[strcspn(src, "\r\n")] = '\0';
    return ok && src[0] == '/';
}

/* dir is a directory: out = dir without "." or "..", true; else false. */
static int found(const char *dir, char *out, size_t size)
{
    char real[PATH_MAX];
    if (!is_dir(dir) || !realpath(dir, real))
        return 0;
    snprintf(out, size, "%s", real);
    return 1;
}

/*
** The data (shared == 0) or shared reference (shared == 1) directory beside
** the module file `file` (an absolute path: a relative one, such as a
** program's argv[0], says nothing reliable): a build tree's source when its
** marker is there, else, for the data only, the installed layout dir/rel.
*/
static int look_beside(const char *file, const char *rel, int shared, char *out, size_t size)
{
    char dir[PATH_MAX], src[PATH_MAX];
    if (!file || file[0] != '/' || !realpath(file, dir))
        return 0;
    char *slash = strrchr(dir, '/');
    if (slash)
        *slash = '\0';
    char p[2 * PATH_MAX + 2];
    if (build_tree_source(dir, src, sizeof src)) {
        /* as the marker names it (the paths a build tree's messages show) */
        snprintf(out, size, "%s/%s", src, shared ? "../shared" : "data");
        return is_dir(out);
    }
    if (shared)
        return 0;
    snprintf(p, sizeof p, "%s/%s", dir, rel);
    return found(p, out, size);
}

/* Steps 2 and 3 of the lookup: beside the library's module, then beside the
** running program. */
static int locate(int shared, char *out, size_t size)
{
    Dl_info info;
    if (dladdr(app_data_dir, &info) && look_beside(info.dli_fname, HEV_REL_LIB_DATA, shared,
                                                   out, size))
        return 1;
    char self[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n > 0) {
        self[n] = '\0';
        if (look_beside(self, HEV_REL_BIN_DATA, shared, out, size))
            return 1;
    }
    out[0] = '\0';
    return 0;
}

hev_status hev_data_dir(char *out, size_t size)
{
    if (!out || size == 0)
        return HEV_ERR_ARG;
    if (app_data_dir[0]) {
        snprintf(out, size, "%s", app_data_dir);
        return HEV_OK;
    }
    return locate(0, out, size) ? HEV_OK : HEV_ERR_NOT_FOUND;
}

const char *hev_shared_dir(void)
{
    static _Thread_local char dir[PATH_MAX];
    const char *env = getenv("HEVSIM_SHARED_DIR");
    if (env && *env)
        return env;
    locate(1, dir, sizeof dir);
    return dir;
}
