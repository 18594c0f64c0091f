/*
** fastsim.h - private to io/: a FASTSim vehicle as its named values, read
** from any of FASTSim's three vehicle formats (fastsim_read.c), and the
** hevsim vehicle file written from it (fastsim_write.c). docs/fastsim.md.
*/
#ifndef HEVSIM_IO_FASTSIM_H
#define HEVSIM_IO_FASTSIM_H

#include <stdbool.h>
#include <stddef.h>

#include "hevsim/status.h"

#define HEV_FS_MAX_KEYS 160
#define HEV_FS_MAX_LIST 32
/* Vehicles (rows) of one database CSV (FASTSim's own has 26): a row holds
** room for its fields only, at most HEV_FS_MAX_KEYS values of 584 bytes,
** so a file's vehicles take at most about 380 MB. */
#define HEV_FS_MAX_VEHICLES 4096

/* One named value as the file gives it, with where it is. */
typedef struct hev_fs_value {
    char key[64];
    char text[512]; /* the cell, unquoted; "" = blank */
    int line, col;  /* 1-based */
} hev_fs_value;

/* One vehicle: its values and the file they came from. */
typedef struct hev_fs_vehicle {
    const char *file;
    int nval, cap;       /* values held, and room for (at most HEV_FS_MAX_KEYS) */
    hev_fs_value *val;   /* cap, malloc'ed: a database row's fields, else
                            HEV_FS_MAX_KEYS */
    int line; /* the row's (DB CSV) or the file's first line */
} hev_fs_vehicle;

/* The vehicles of a file, in its order. */
typedef struct hev_fs_file {
    int n, cap;
    hev_fs_vehicle *veh; /* n of cap, malloc'ed */
    char format[24];     /* "database CSV", "vehicle CSV", "YAML" */
} hev_fs_file;

/* Reads any of the three formats (chosen by the extension, then by the
** header row). Errors name file, line, column and key. */
hev_status hev_fs_read(const char *path, hev_fs_file *f, hev_error *err);
/* The same from text[0, len) in memory (name in messages; yaml: the YAML
** format, else a CSV). The fuzz harness's entry (tests/fuzz/fuzz_cycle.c). */
hev_status hev_fs_parse(const char *name, const char *text, size_t len, bool yaml,
                        hev_fs_file *f, hev_error *err);
void hev_fs_file_free(hev_fs_file *f);

/* Value look-ups; NULL / false when the key is absent or blank. */
const hev_fs_value *hev_fs_get(const hev_fs_vehicle *v, const char *key);
/* A number: absent or blank -> *x = dflt and *given = false (when required,
** an error at the row); present but not a finite number -> an error at the
** cell. */
hev_status hev_fs_num(const hev_fs_vehicle *v, const char *key, bool required, double dflt,
                      double *x, bool *given, hev_error *err);
/* A Python-style list "[a, b, ...]"; *n = 0 when blank. */
hev_status hev_fs_list(const hev_fs_vehicle *v, const char *key, double *x, int *n,
                       hev_error *err);
/* TRUE/FALSE (also true/false/1/0); blank -> dflt. */
hev_status hev_fs_bool(const hev_fs_vehicle *v, const char *key, bool dflt, bool *out,
                       hev_error *err);

/* Writes the hevsim vehicle file for v at path (atomically). */
hev_status hev_fs_write_vehicle(const hev_fs_vehicle *v, const char *path, hev_error *err);
/* The file name for v (selection and name, safe characters): "36_2016_Toyota_Prius.yaml". */
void hev_fs_file_name(const hev_fs_vehicle *v, char *out, size_t size);

#endif /* HEVSIM_IO_FASTSIM_H */
