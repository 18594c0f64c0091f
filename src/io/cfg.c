/* cfg.c - YAML reading with located errors (see cfg.h). */
#include "io/cfg.h"

#include <errno.h>
#include <libfyaml.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* --- locating nodes ------------------------------------------------------ */

/* Start mark of a node: its own token for scalars, else the key it sits under. */
static void node_mark(hev_node *n, int *line, int *col)
{
    *line = 0;
    *col = 0;
    while (n) {
        struct fy_token *tok = fy_node_is_scalar(n) ? fy_node_get_scalar_token(n) : NULL;
        hev_node *parent = fy_node_get_parent(n);
        if (!tok && parent && fy_node_is_mapping(parent)) {
            void *it = NULL;
            struct fy_node_pair *p;
            while ((p = fy_node_mapping_iterate(parent, &it)) != NULL) {
                if (fy_node_pair_value(p) == n) {
                    hev_node *k = fy_node_pair_key(p);
                    tok = k ? fy_node_get_scalar_token(k) : NULL;
                    break;
                }
            }
        }
        if (!tok && fy_node_is_mapping(n)) { /* the mapping's first key */
            void *it = NULL;
            struct fy_node_pair *p = fy_node_mapping_iterate(n, &it);
            hev_node *k = p ? fy_node_pair_key(p) : NULL;
            tok = k ? fy_node_get_scalar_token(k) : NULL;
        }
        if (!tok && fy_node_is_sequence(n) && fy_node_sequence_item_count(n) > 0) {
            hev_node *first = fy_node_sequence_get_by_index(n, 0);
            if (first && fy_node_is_scalar(first))
                tok = fy_node_get_scalar_token(first);
        }
        if (tok) {
            const struct fy_mark *m = fy_token_start_mark(tok);
            if (m) {
                *line = m->line + 1;
                *col = m->column + 1;
                return;
            }
        }
        n = parent;
    }
}

void hev_cfg_key_path(hev_node *n, char *buf, size_t size)
{
    if (!size)
        return;
    buf[0] = '\0';
    char *p = n ? fy_node_get_path(n) : NULL;
    if (!p)
        return;
    size_t len = 0;
    for (char *seg = strtok(p, "/"); seg; seg = strtok(NULL, "/")) {
        char *end;
        strtol(seg, &end, 10);
        int w = (*end == '\0' && end != seg)
                    ? snprintf(buf + len, size - len, "[%s]", seg)
                    : snprintf(buf + len, size - len, "%s%s", len ? "." : "", seg);
        if (w < 0 || (size_t)w >= size - len)
            break;
        len += (size_t)w;
    }
    free(p);
}

hev_status hev_cfg_error_at(hev_cfg *c, hev_node *n, hev_status s, const char *fmt, ...)
{
    if (c->err && c->err->status != HEV_OK)
        return c->err->status; /* keep the first error */
    char key[256], msg[512];
    hev_cfg_key_path(n, key, sizeof key);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    int line, col;
    node_mark(n, &line, &col);
    return hev_error_set(c->err, s, c->path, line, col, key[0] ? key : NULL, "%s", msg);
}

/* Error for a key missing from map: located at the map, key path = map.key. */
static hev_status missing(hev_cfg *c, hev_node *map, const char *key)
{
    if (c->err && c->err->status != HEV_OK)
        return c->err->status;
    char path[256], full[300];
    hev_cfg_key_path(map, path, sizeof path);
    snprintf(full, sizeof full, "%s%s%s", path, path[0] ? "." : "", key);
    int line, col;
    node_mark(map, &line, &col);
    return hev_error_set(c->err, HEV_ERR_KEY, c->path, line, col, full,
                         "required key is missing");
}

/* --- opening ------------------------------------------------------------- */

static hev_status open_common(hev_cfg *c, const char *name, const char *text, hev_error *err)
{
    memset(c, 0, sizeof *c);
    hev_error_clear(err); /* error_at keeps the first error: start clean */
    c->err = err;
    snprintf(c->path, sizeof c->path, "%s", name);
    if (!text) {
        FILE *f = fopen(name, "rb");
        if (!f)
            return hev_error_set(err, HEV_ERR_IO, name, 0, 0, NULL, "cannot open: %s",
                                 strerror(errno));
        fclose(f);
    }
    struct fy_diag_cfg dcfg;
    fy_diag_cfg_default(&dcfg);
    dcfg.fp = NULL;
    dcfg.output_fn = NULL;
    dcfg.colorize = false;
    struct fy_diag *diag = fy_diag_create(&dcfg);
    if (!diag)
        return hev_error_set(err, HEV_ERR_NOMEM, name, 0, 0, NULL, "cannot create parser");
    fy_diag_set_collect_errors(diag, true);
    struct fy_parse_cfg pcfg = {.search_path = "", .flags = FYPCF_QUIET, .userdata = NULL,
                                .diag = diag};
    c->doc = text ? fy_document_build_from_string(&pcfg, text, FY_NT)
                  : fy_document_build_from_file(&pcfg, name);
    hev_status s = HEV_OK;
    if (!c->doc) {
        void *it = NULL;
        struct fy_diag_error *e = fy_diag_errors_iterate(diag, &it);
        if (e)
            s = hev_error_set(err, HEV_ERR_PARSE, name, e->line, e->column, NULL,
                              "YAML syntax: %s", e->msg ? e->msg : "invalid");
        else
            s = hev_error_set(err, HEV_ERR_PARSE, name, 0, 0, NULL, "not valid YAML");
    }
    fy_diag_destroy(diag);
    return s;
}

hev_status hev_cfg_open(hev_cfg *c, const char *path, hev_error *err)
{
    return open_common(c, path, NULL, err);
}

hev_status hev_cfg_open_string(hev_cfg *c, const char *name, const char *text, hev_error *err)
{
    return open_common(c, name, text, err);
}

void hev_cfg_close(hev_cfg *c)
{
    if (c->doc)
        fy_document_destroy(c->doc);
    c->doc = NULL;
}

hev_node *hev_cfg_root(hev_cfg *c)
{
    hev_node *r = c->doc ? fy_document_root(c->doc) : NULL;
    if (!r || !fy_node_is_mapping(r)) {
        hev_error_set(c->err, HEV_ERR_PARSE, c->path, 1, 1, NULL,
                      "the document must be a mapping of keys to values");
        return NULL;
    }
    return r;
}

/* --- structure ----------------------------------------------------------- */

bool hev_cfg_is_map(hev_node *n) { return n && fy_node_is_mapping(n); }
bool hev_cfg_is_seq(hev_node *n) { return n && fy_node_is_sequence(n); }
bool hev_cfg_is_scalar(hev_node *n) { return n && fy_node_is_scalar(n); }
int hev_cfg_seq_len(hev_node *n) { return hev_cfg_is_seq(n) ? fy_node_sequence_item_count(n) : 0; }
hev_node *hev_cfg_seq_at(hev_node *n, int i) { return fy_node_sequence_get_by_index(n, i); }

hev_node *hev_cfg_get(hev_cfg *c, hev_node *map, const char *key)
{
    (void)c;
    if (!hev_cfg_is_map(map))
        return NULL;
    return fy_node_mapping_lookup_by_string(map, key, FY_NT);
}

hev_node *hev_cfg_map(hev_cfg *c, hev_node *map, const char *key, bool required)
{
    hev_node *n = hev_cfg_get(c, map, key);
    if (!n) {
        if (required)
            missing(c, map, key);
        return NULL;
    }
    if (!fy_node_is_mapping(n)) {
        hev_cfg_error_at(c, n, HEV_ERR_PARSE, "expected a mapping (key: value lines)");
        return NULL;
    }
    return n;
}

hev_status hev_cfg_require(hev_cfg *c, hev_node *map, const char *const *required)
{
    for (int i = 0; required[i]; ++i)
        if (!hev_cfg_get(c, map, required[i]))
            return missing(c, map, required[i]);
    return HEV_OK;
}

hev_status hev_cfg_check_keys(hev_cfg *c, hev_node *map, const char *const *allowed)
{
    if (!hev_cfg_is_map(map))
        return HEV_OK;
    void *it = NULL;
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(map, &it)) != NULL) {
        hev_node *k = fy_node_pair_key(p);
        size_t len = 0;
        const char *ks = k ? fy_node_get_scalar(k, &len) : NULL;
        bool ok = false;
        for (int i = 0; ks && allowed[i]; ++i)
            if (strlen(allowed[i]) == len && strncmp(allowed[i], ks, len) == 0)
                ok = true;
        if (!ok) {
            hev_node *v = fy_node_pair_value(p);
            return hev_cfg_error_at(c, v ? v : k, HEV_ERR_KEY, "unknown key '%.*s'",
                                    (int)len, ks ? ks : "?");
        }
    }
    return HEV_OK;
}

hev_status hev_cfg_set(hev_cfg *c, const char *key_path, const char *yaml_value)
{
    hev_node *map = c->doc ? fy_document_root(c->doc) : NULL;
    char path[256];
    if (!key_path || !yaml_value || snprintf(path, sizeof path, "%s", key_path) >= (int)sizeof path)
        return hev_error_set(c->err, HEV_ERR_ARG, NULL, 0, 0, key_path, "bad key path");
    char *seg = path, *dot;
    while ((dot = strchr(seg, '.')) != NULL) {
        *dot = '\0';
        hev_node *next = hev_cfg_is_map(map) ? fy_node_mapping_lookup_by_string(map, seg, FY_NT)
                                             : NULL;
        if (!hev_cfg_is_map(next))
            return hev_error_set(c->err, HEV_ERR_KEY, NULL, 0, 0, key_path,
                                 "'%s' is not a mapping in %s (a component given as a file "
                                 "name cannot be changed key by key: hold it inline)",
                                 seg, c->path);
        map = next;
        seg = dot + 1;
    }
    if (!hev_cfg_is_map(map) || !seg[0])
        return hev_error_set(c->err, HEV_ERR_KEY, NULL, 0, 0, key_path, "bad key path");
    hev_node *v = fy_node_build_from_string(c->doc, yaml_value, FY_NT);
    if (!v)
        return hev_error_set(c->err, HEV_ERR_PARSE, NULL, 0, 0, key_path,
                             "'%s' is not a YAML value", yaml_value);
    /* replace = remove + append: append is what sets the new node's parent,
    ** which its key path and location in messages need */
    if (fy_node_mapping_lookup_pair_by_string(map, seg, FY_NT)) {
        hev_node *kq = fy_node_create_scalar_copy(c->doc, seg, FY_NT); /* consumed */
        hev_node *old = kq ? fy_node_mapping_remove_by_key(map, kq) : NULL;
        if (old)
            fy_node_free(old);
    }
    hev_node *k = fy_node_create_scalar_copy(c->doc, seg, FY_NT);
    int rc = k ? fy_node_mapping_append(map, k, v) : -1;
    if (rc != 0 && k)
        fy_node_free(k);
    if (rc != 0) {
        fy_node_free(v);
        return hev_error_set(c->err, HEV_ERR_NOMEM, NULL, 0, 0, key_path, "cannot set the value");
    }
    return HEV_OK;
}

/* --- scalars ------------------------------------------------------------- */

static bool scalar_text(hev_node *n, char *buf, size_t size)
{
    size_t len = 0;
    const char *s = hev_cfg_is_scalar(n) ? fy_node_get_scalar(n, &len) : NULL;
    if (!s || len >= size)
        return false;
    memcpy(buf, s, len);
    buf[len] = '\0';
    return true;
}

static bool is_null_scalar(hev_node *n)
{
    char b[16];
    if (!hev_cfg_is_scalar(n))
        return false;
    if (!scalar_text(n, b, sizeof b))
        return false;
    return strcmp(b, "~") == 0 || strcmp(b, "null") == 0 || strcmp(b, "-") == 0 ||
           strcmp(b, "") == 0;
}

hev_status hev_cfg_node_num(hev_cfg *c, hev_node *n, double *out)
{
    char b[64];
    if (!hev_cfg_is_scalar(n) || !scalar_text(n, b, sizeof b))
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "expected a number");
    char *end;
    errno = 0;
    double v = strtod(b, &end);
    while (*end == ' ')
        ++end;
    if (end == b || *end != '\0' || errno == ERANGE)
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "'%s' is not a number", b);
    if (!isfinite(v))
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "'%s' is not a finite number", b);
    *out = v;
    return HEV_OK;
}

hev_status hev_cfg_num(hev_cfg *c, hev_node *map, const char *key, double scale,
                       double lo, double hi, bool required, double *out)
{
    hev_node *n = hev_cfg_get(c, map, key);
    if (!n)
        return required ? missing(c, map, key) : HEV_OK;
    double v;
    hev_status s = hev_cfg_node_num(c, n, &v);
    if (s != HEV_OK)
        return s;
    if (v < lo || v > hi)
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "%g is outside the allowed range [%g, %g]",
                                v, lo, hi);
    *out = v * scale;
    return HEV_OK;
}

hev_status hev_cfg_int(hev_cfg *c, hev_node *map, const char *key, long lo, long hi,
                       bool required, int *out)
{
    hev_node *n = hev_cfg_get(c, map, key);
    if (!n)
        return required ? missing(c, map, key) : HEV_OK;
    char b[64];
    if (!scalar_text(n, b, sizeof b))
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "expected an integer");
    char *end;
    errno = 0;
    long v = strtol(b, &end, 10);
    if (end == b || *end != '\0' || errno == ERANGE)
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "'%s' is not an integer", b);
    if (v < lo || v > hi)
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "%ld is outside the allowed range [%ld, %ld]",
                                v, lo, hi);
    *out = (int)v;
    return HEV_OK;
}

hev_status hev_cfg_bool(hev_cfg *c, hev_node *map, const char *key, bool required, bool *out)
{
    hev_node *n = hev_cfg_get(c, map, key);
    if (!n)
        return required ? missing(c, map, key) : HEV_OK;
    char b[16];
    if (scalar_text(n, b, sizeof b)) {
        if (!strcmp(b, "true") || !strcmp(b, "yes") || !strcmp(b, "on")) { *out = true; return HEV_OK; }
        if (!strcmp(b, "false") || !strcmp(b, "no") || !strcmp(b, "off")) { *out = false; return HEV_OK; }
    }
    return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "expected true or false");
}

hev_status hev_cfg_str(hev_cfg *c, hev_node *map, const char *key, char *buf, size_t size,
                       bool required)
{
    hev_node *n = hev_cfg_get(c, map, key);
    if (!n)
        return required ? missing(c, map, key) : HEV_OK;
    if (!scalar_text(n, buf, size))
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "expected a text of at most %zu characters",
                                size - 1);
    return HEV_OK;
}

hev_status hev_cfg_enum(hev_cfg *c, hev_node *map, const char *key, const char *const *choices,
                        bool required, int *out)
{
    hev_node *n = hev_cfg_get(c, map, key);
    if (!n)
        return required ? missing(c, map, key) : HEV_OK;
    char b[128];
    if (scalar_text(n, b, sizeof b))
        for (int i = 0; choices[i]; ++i)
            if (!strcmp(b, choices[i])) {
                *out = i;
                return HEV_OK;
            }
    char list[256] = "";
    size_t len = 0;
    for (int i = 0; choices[i] && len < sizeof list; ++i) {
        int w = snprintf(list + len, sizeof list - len, "%s%s", i ? ", " : "", choices[i]);
        if (w > 0)
            len += (size_t)w;
    }
    return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "expected one of: %s", list);
}

/* --- arrays and tables --------------------------------------------------- */

static hev_status read_seq(hev_cfg *c, hev_node *n, double scale, int max, double *out,
                           unsigned char *bad, int *count)
{
    if (!hev_cfg_is_seq(n))
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "expected a list of numbers [a, b, ...]");
    int len = fy_node_sequence_item_count(n);
    if (len > max)
        return hev_cfg_error_at(c, n, HEV_ERR_TABLE, "%d values; at most %d are allowed", len, max);
    for (int i = 0; i < len; ++i) {
        hev_node *e = fy_node_sequence_get_by_index(n, i);
        if (bad && is_null_scalar(e)) {
            bad[i] = 1;
            out[i] = 0.0;
            continue;
        }
        if (bad)
            bad[i] = 0;
        double v;
        hev_status s = hev_cfg_node_num(c, e, &v);
        if (s != HEV_OK)
            return s;
        out[i] = v * scale;
    }
    *count = len;
    return HEV_OK;
}

hev_status hev_cfg_num_array(hev_cfg *c, hev_node *map, const char *key, double scale, int max,
                             bool required, double *out, int *n)
{
    hev_node *v = hev_cfg_get(c, map, key);
    if (!v)
        return required ? missing(c, map, key) : HEV_OK;
    return read_seq(c, v, scale, max, out, NULL, n);
}

static const char *const oor_names[] = {"clamp", "extrapolate", NULL};

/* Breakpoints must increase strictly: report at the offending element. */
static hev_status check_increasing(hev_cfg *c, hev_node *seq, const double *x, int n)
{
    for (int i = 1; i < n; ++i)
        if (!(x[i] > x[i - 1]))
            return hev_cfg_error_at(c, fy_node_sequence_get_by_index(seq, i), HEV_ERR_TABLE,
                                    "breakpoints must be strictly increasing (%g after %g)",
                                    x[i], x[i - 1]);
    if (n < 1)
        return hev_cfg_error_at(c, seq, HEV_ERR_TABLE, "a table needs at least one breakpoint");
    return HEV_OK;
}

hev_status hev_cfg_table1d(hev_cfg *c, hev_node *map, const char *key, const char *xkey,
                           double xscale, const char *ykey, double yscale, bool required,
                           hev_table1d *t)
{
    hev_node *m = hev_cfg_map(c, map, key, required);
    if (!m)
        return c->err && c->err->status ? c->err->status : HEV_OK;
    const char *allowed[] = {xkey, ykey, "out_of_range", "note", "source", NULL};
    hev_status s = hev_cfg_check_keys(c, m, allowed);
    if (s != HEV_OK)
        return s;
    hev_table1d tmp;
    memset(&tmp, 0, sizeof tmp);
    int nx = 0, ny = 0, rule = 0;
    if ((s = hev_cfg_num_array(c, m, xkey, xscale, HEV_TABLE1D_MAX, true, tmp.x, &nx)) ||
        (s = hev_cfg_num_array(c, m, ykey, yscale, HEV_TABLE1D_MAX, true, tmp.y, &ny)) ||
        (s = hev_cfg_enum(c, m, "out_of_range", oor_names, false, &rule)))
        return s;
    hev_node *xs = hev_cfg_get(c, m, xkey);
    if ((s = check_increasing(c, xs, tmp.x, nx)))
        return s;
    if (nx != ny)
        return hev_cfg_error_at(c, hev_cfg_get(c, m, ykey), HEV_ERR_TABLE,
                                "%d values for %d breakpoints of '%s'", ny, nx, xkey);
    tmp.n = nx;
    tmp.rule = (hev_oor)rule;
    *t = tmp;
    return HEV_OK;
}

hev_status hev_cfg_table2d(hev_cfg *c, hev_node *map, const char *key, const char *xkey,
                           double xscale, const char *ykey, double yscale, const char *zkey,
                           double zscale, bool required, hev_table2d *t)
{
    hev_node *m = hev_cfg_map(c, map, key, required);
    if (!m)
        return c->err && c->err->status ? c->err->status : HEV_OK;
    const char *allowed[] = {xkey, ykey, zkey, "out_of_range", "x_out_of_range",
                             "y_out_of_range", "note", "source", NULL};
    hev_status s = hev_cfg_check_keys(c, m, allowed);
    if (s != HEV_OK)
        return s;
    hev_table2d *w = malloc(sizeof *w); /* large: filled, then copied out */
    if (!w)
        return hev_cfg_error_at(c, m, HEV_ERR_NOMEM, "out of memory");
    memset(w, 0, sizeof *w);
    int nx = 0, ny = 0, rule = 0;
    if ((s = hev_cfg_num_array(c, m, xkey, xscale, HEV_TABLE2D_MAX, true, w->x, &nx)) ||
        (s = hev_cfg_num_array(c, m, ykey, yscale, HEV_TABLE2D_MAX, true, w->y, &ny)) ||
        (s = check_increasing(c, hev_cfg_get(c, m, xkey), w->x, nx)) ||
        (s = check_increasing(c, hev_cfg_get(c, m, ykey), w->y, ny)) ||
        (s = hev_cfg_enum(c, m, "out_of_range", oor_names, false, &rule)))
        goto done;
    int xr = rule, yr = rule;
    if ((s = hev_cfg_enum(c, m, "x_out_of_range", oor_names, false, &xr)) ||
        (s = hev_cfg_enum(c, m, "y_out_of_range", oor_names, false, &yr)))
        goto done;
    hev_node *z = hev_cfg_get(c, m, zkey);
    if (!z) {
        s = missing(c, m, zkey);
        goto done;
    }
    if (!hev_cfg_is_seq(z) || fy_node_sequence_item_count(z) != nx) {
        s = hev_cfg_error_at(c, z, HEV_ERR_TABLE,
                             "expected %d rows (one per '%s' breakpoint), each a list of %d values",
                             nx, xkey, ny);
        goto done;
    }
    for (int i = 0; i < nx; ++i) {
        hev_node *row = fy_node_sequence_get_by_index(z, i);
        int nr = 0;
        if ((s = read_seq(c, row, zscale, HEV_TABLE2D_MAX, w->z[i], w->infeasible[i], &nr)))
            goto done;
        if (nr != ny) {
            s = hev_cfg_error_at(c, row, HEV_ERR_TABLE, "row has %d values; '%s' has %d breakpoints",
                                 nr, ykey, ny);
            goto done;
        }
        for (int j = 0; j < ny; ++j)
            w->n_infeasible += w->infeasible[i][j];
    }
    w->nx = nx;
    w->ny = ny;
    w->x_rule = (hev_oor)xr;
    w->y_rule = (hev_oor)yr;
    if (w->n_infeasible == nx * ny) {
        s = hev_cfg_error_at(c, z, HEV_ERR_TABLE, "every cell is marked infeasible");
        goto done;
    }
    *t = *w;
done:
    free(w);
    return s;
}
