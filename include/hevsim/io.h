/*
** io.h - finding data files and writing outputs without leaving partial files.
*/
#ifndef HEVSIM_IO_H
#define HEVSIM_IO_H

#include <stdio.h>

#include "hevsim/status.h"

/*
** Finds a file shipped under data/ (e.g. "engines/seed_diesel_1p8.yaml").
** Looks in each directory of HEVSIM_DATA_PATH (colon-separated), then in the
** source tree's data/ directory. A path that is a readable regular file as
** given is returned unchanged (a directory, pipe or device is never a match).
** Returns HEV_ERR_NOT_FOUND when nothing matches.
*/
hev_status hev_find_data(const char *name, char *out, size_t size);

/*
** Like hev_find_data but never the name as given, relative to the current
** directory: only HEVSIM_DATA_PATH and data/ (a relative name). So a bare
** shipped name (a vehicle, a reference inside a data file) cannot be
** shadowed by whatever the current directory holds.
*/
hev_status hev_find_shipped(const char *name, char *out, size_t size);

/* Directory of the shared reference data (../shared beside the source tree,
** or HEVSIM_SHARED_DIR). */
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

#endif /* HEVSIM_IO_H */
