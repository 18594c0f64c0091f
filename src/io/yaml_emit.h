/*
** yaml_emit.h - writing YAML files with libfyaml's document builder and
** emitter, so that every text is escaped and quoted as YAML needs (a
** source note holding a quote, a colon or a newline reads back as written).
** A writer builds one document, mapping by mapping; a failed allocation is
** remembered and reported once by hev_yemit_write.
*/
#ifndef HEVSIM_IO_YAML_EMIT_H
#define HEVSIM_IO_YAML_EMIT_H

#include <stdbool.h>
#include <stdio.h>

#include "hevsim/status.h"

struct fy_document;
struct fy_node;

typedef struct hev_yemit {
    struct fy_document *doc;
    struct fy_node *root; /* the top mapping */
    bool failed;          /* an allocation failed */
} hev_yemit;

/* A document with an empty top mapping. false: out of memory. */
bool hev_yemit_begin(hev_yemit *y);
/* key: a mapping in map (NULL: the top one); NULL when out of memory. */
struct fy_node *hev_yemit_map(hev_yemit *y, struct fy_node *map, const char *key);
/* key: text (quoted by the emitter when YAML needs it). */
void hev_yemit_str(hev_yemit *y, struct fy_node *map, const char *key, const char *text);
/* key: a number, printed with fmt ("%.10g", "%.17g"; finite values only). */
void hev_yemit_num(hev_yemit *y, struct fy_node *map, const char *key, const char *fmt,
                   double v);
void hev_yemit_int(hev_yemit *y, struct fy_node *map, const char *key, int v);
/* key: [v[0]*scale + offset, ...] (n numbers, fmt as above). */
void hev_yemit_nums(hev_yemit *y, struct fy_node *map, const char *key, const char *fmt,
                    const double *v, int n, double scale, double offset);
/* key: a sequence of rows (nrow sequences of ncol numbers, v[r * stride + c]). */
void hev_yemit_rows(hev_yemit *y, struct fy_node *map, const char *key, const char *fmt,
                    const double *v, int nrow, int ncol, int stride);
/* Emits the document to f (block style) and frees it. HEV_ERR_NOMEM when a
** node could not be made, HEV_ERR_IO when the emitter or f fails. */
hev_status hev_yemit_write(hev_yemit *y, FILE *f, hev_error *err);
/* Frees the document without writing it. */
void hev_yemit_free(hev_yemit *y);

#endif /* HEVSIM_IO_YAML_EMIT_H */
