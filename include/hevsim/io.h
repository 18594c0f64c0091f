/*
** io.h - finding data files and writing outputs without leaving partial files.
*/
#ifndef HEVSIM_IO_H
#define HEVSIM_IO_H

#include <stdbool.h>
#include <stdio.h>

#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
** Finds a file shipped under data/ (e.g. "engines/seed_diesel_1p8.yaml").
** Looks in each directory of HEVSIM_DATA_PATH (colon-separated), then in the
** built-in data directory (hev_data_dir). A path that is a readable regular file as
** given is returned unchanged (a directory, pipe or device is never a match).
** Returns HEV_ERR_NOT_FOUND when nothing matches.
*/
hev_status hev_find_data(const char *name, char *out, size_t size);

/*
** Like hev_find_data but never the name as given, relative to the current
** directory: only HEVSIM_DATA_PATH and hev_data_dir (a relative name). So a bare
** shipped name (a vehicle, a reference inside a data file) cannot be
** shadowed by whatever the current directory holds.
*/
hev_status hev_find_shipped(const char *name, char *out, size_t size);

/*
** The built-in data directory, found at run time (docs/install.md), never a
** path compiled in: the one given to hev_set_data_dir; else beside the
** module holding the library (the shared library, found with dladdr, or the
** program it is linked into, /proc/self/exe): the installed layout
** <libdir or bindir>/../share/hevsim/data; else, when that module sits in a
** build tree (the marker file hevsim-build-tree.txt CMake writes there), the
** source tree's data/. HEV_ERR_NOT_FOUND (out "") when there is none.
*/
hev_status hev_data_dir(char *out, size_t size);
/* Makes dir the built-in data directory (NULL or "": back to the lookup
** above). Not thread-safe: call it before loading anything. */
void hev_set_data_dir(const char *dir);
/* The i-th directory hev_find_shipped searches: the HEVSIM_DATA_PATH entries,
** then hev_data_dir. False when i is past the end. */
bool hev_data_search_dir(int i, char *out, size_t size);

/* Directory of the shared reference data: HEVSIM_SHARED_DIR, else, from a
** build tree only, ../shared beside the source tree; "" when neither (an
** installed hevsim has its cycles in hev_data_dir()/cycles). */
const char *hev_shared_dir(void);

/*
** An output file written under a temporary name and renamed into place only
** on commit, so a failed run leaves nothing behind.
*/
typedef struct hev_outfile {
    FILE *f;
    char path[1024];
    char tmp[1100];
} hev_outfile;

hev_status hev_outfile_open(hev_outfile *o, const char *path, hev_error *err);
hev_status hev_outfile_commit(hev_outfile *o, hev_error *err); /* close + rename */
void hev_outfile_abort(hev_outfile *o);                       /* close + remove */

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_IO_H */
