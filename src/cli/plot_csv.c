/*
** plot_csv.c - reads a hevsim CSV (header with names and units, numeric
** rows) for `hevsim plot`, with located errors (see plot.h): the shared
** table reader of csv.h.
*/
#include "plot.h"

hev_status plot_table_read(const char *path, plot_table *t, hev_error *err)
{
    return hev_csv_table_read(path, t, err);
}

void plot_table_free(plot_table *t)
{
    hev_csv_table_free(t);
}

int plot_table_find(const plot_table *t, const char *name)
{
    return hev_csv_table_find(t, name);
}
