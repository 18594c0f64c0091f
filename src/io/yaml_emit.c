/* yaml_emit.c - YAML written with libfyaml's emitter (see yaml_emit.h). */
#include "io/yaml_emit.h"

#include <libfyaml.h>
#include <string.h>

bool hev_yemit_begin(hev_yemit *y)
{
    y->failed = false;
    y->doc = fy_document_create(NULL);
    y->root = y->doc ? fy_node_create_mapping(y->doc) : NULL;
    if (!y->root || fy_document_set_root(y->doc, y->root) != 0) {
        hev_yemit_free(y);
        return false;
    }
    return true;
}

void hev_yemit_free(hev_yemit *y)
{
    if (y->doc)
        fy_document_destroy(y->doc);
    y->doc = NULL;
    y->root = NULL;
}

/* Appends key: value to map (the top one when NULL); value NULL = failed. */
static void append(hev_yemit *y, struct fy_node *map, const char *key, struct fy_node *value)
{
    if (y->failed || !y->doc)
        return;
    struct fy_node *k = fy_node_create_scalar_copy(y->doc, key, strlen(key));
    if (!k || !value || fy_node_mapping_append(map ? map : y->root, k, value) != 0)
        y->failed = true;
}

struct fy_node *hev_yemit_map(hev_yemit *y, struct fy_node *map, const char *key)
{
    struct fy_node *m = y->doc && !y->failed ? fy_node_create_mapping(y->doc) : NULL;
    append(y, map, key, m);
    return y->failed ? NULL : m;
}

void hev_yemit_str(hev_yemit *y, struct fy_node *map, const char *key, const char *text)
{
    if (!y->doc || y->failed)
        return;
    append(y, map, key, fy_node_create_scalar_copy(y->doc, text, strlen(text)));
}

static struct fy_node *number(hev_yemit *y, const char *fmt, double v)
{
    char buf[64];
    snprintf(buf, sizeof buf, fmt, v + 0.0); /* + 0.0: no "-0" */
    return fy_node_create_scalar_copy(y->doc, buf, strlen(buf));
}

void hev_yemit_num(hev_yemit *y, struct fy_node *map, const char *key, const char *fmt,
                   double v)
{
    if (!y->doc || y->failed)
        return;
    append(y, map, key, number(y, fmt, v));
}

void hev_yemit_int(hev_yemit *y, struct fy_node *map, const char *key, int v)
{
    if (!y->doc || y->failed)
        return;
    append(y, map, key, fy_node_create_scalarf(y->doc, "%d", v));
}

/* A sequence of n numbers v[i * stride] * scale + offset. */
static struct fy_node *seq(hev_yemit *y, const char *fmt, const double *v, int n, int stride,
                           double scale, double offset)
{
    struct fy_node *s = fy_node_create_sequence(y->doc);
    for (int i = 0; s && i < n; ++i) {
        struct fy_node *e = number(y, fmt, v[i * stride] * scale + offset);
        if (!e || fy_node_sequence_append(s, e) != 0)
            return NULL; /* the document frees what it made */
    }
    return s;
}

void hev_yemit_nums(hev_yemit *y, struct fy_node *map, const char *key, const char *fmt,
                    const double *v, int n, double scale, double offset)
{
    if (!y->doc || y->failed)
        return;
    append(y, map, key, seq(y, fmt, v, n, 1, scale, offset));
}

void hev_yemit_rows(hev_yemit *y, struct fy_node *map, const char *key, const char *fmt,
                    const double *v, int nrow, int ncol, int stride)
{
    if (!y->doc || y->failed)
        return;
    struct fy_node *rows = fy_node_create_sequence(y->doc);
    for (int r = 0; rows && r < nrow; ++r) {
        struct fy_node *row = seq(y, fmt, v + r * stride, ncol, 1, 1.0, 0.0);
        if (!row || fy_node_sequence_append(rows, row) != 0)
            rows = NULL;
    }
    append(y, map, key, rows);
}

hev_status hev_yemit_write(hev_yemit *y, FILE *f, hev_error *err)
{
    if (!y->doc || y->failed) {
        hev_yemit_free(y);
        return hev_error_set(err, HEV_ERR_NOMEM, NULL, 0, 0, NULL,
                             "out of memory (writing YAML)");
    }
    const int rc = fy_emit_document_to_fp(
        y->doc, FYECF_MODE_BLOCK | FYECF_WIDTH_INF | FYECF_INDENT_2 | FYECF_DOC_START_MARK_OFF,
        f);
    hev_yemit_free(y);
    if (rc != 0 || ferror(f))
        return hev_error_set(err, HEV_ERR_IO, NULL, 0, 0, NULL, "write failed");
    return HEV_OK;
}
