/*
** fastsim_read.c - FASTSim's vehicle files as named values (io/fastsim.h):
**  - the vehicle database CSV (FASTSim_py_veh_db.csv: a header row of
**    parameter names, one row a vehicle);
**  - the single-vehicle CSV of python/fastsim/resources/vehdb/ (header
**    ",Param Name,Param Value,Param Source / Comments", one parameter a row);
**  - FASTSim 2 vehicle YAML (the RustVehicle fields, key: value; lists as
**    YAML sequences).
** FASTSim's CSV quotes its list cells ("[0.1, 0.2]"), so the lines are split
** here with RFC 4180 quotes (io/csv.c has no quoting, by design); the bytes
** come from hev_csv_text_load like every CSV of hevsim.
*/
#include "io/fastsim.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libfyaml.h>

#include "hevsim/csv.h"
#include "io/cfg.h"

/* ---- the CSV lines ------------------------------------------------------ */

#define FS_MAX_FIELDS 200

typedef struct fs_line {
    int nf;
    int col[FS_MAX_FIELDS];
    char *f[FS_MAX_FIELDS]; /* unquoted, NUL-terminated copies */
} fs_line;

static void line_free(fs_line *l)
{
    for (int i = 0; i < l->nf; ++i)
        free(l->f[i]);
    l->nf = 0;
}

/*
** Splits the line at *pos (ending at LF or end) into fields, honouring
** double quotes (a quoted field may hold commas; "" is a quote). Advances
** *pos past the line. Errors: an unclosed quote, too many fields.
*/
static hev_status split_line(const char *file, int lineno, const char **pos, const char *end,
                             fs_line *l, hev_error *err)
{
    const char *p = *pos, *start = p;
    l->nf = 0;
    for (;;) {
        if (l->nf == FS_MAX_FIELDS)
            return hev_error_set(err, HEV_ERR_PARSE, file, lineno, (int)(p - start) + 1, "",
                                 "more than %d fields", FS_MAX_FIELDS);
        char buf[4096];
        size_t n = 0;
        int col = (int)(p - start) + 1;
        if (p < end && *p == '"') {
            ++p;
            for (;;) {
                if (p >= end || *p == '\n')
                    return hev_error_set(err, HEV_ERR_PARSE, file, lineno, col, "",
                                         "unclosed quote");
                if (*p == '"' && p + 1 < end && p[1] == '"') {
                    p += 2;
                    if (n + 1 < sizeof buf)
                        buf[n++] = '"';
                    continue;
                }
                if (*p == '"') {
                    ++p;
                    break;
                }
                if (n + 1 < sizeof buf)
                    buf[n++] = *p;
                ++p;
            }
            while (p < end && *p != ',' && *p != '\n')
                ++p; /* junk after a closing quote: ignored as FASTSim's reader does */
        } else {
            while (p < end && *p != ',' && *p != '\n') {
                if (n + 1 < sizeof buf)
                    buf[n++] = *p;
                ++p;
            }
        }
        while (n > 0 && (buf[n - 1] == '\r' || buf[n - 1] == ' ' || buf[n - 1] == '\t'))
            --n;
        size_t b = 0;
        while (b < n && (buf[b] == ' ' || buf[b] == '\t'))
            ++b;
        buf[n] = '\0';
        l->f[l->nf] = malloc(n - b + 1);
        if (l->f[l->nf])
            memcpy(l->f[l->nf], buf + b, n - b + 1);
        if (!l->f[l->nf])
            return hev_error_set(err, HEV_ERR_NOMEM, file, lineno, col, "", "out of memory");
        l->col[l->nf++] = col + (int)b;
        if (p < end && *p == ',') {
            ++p;
            continue;
        }
        break;
    }
    if (p < end && *p == '\n')
        ++p;
    *pos = p;
    return HEV_OK;
}

static bool line_blank(const fs_line *l)
{
    for (int i = 0; i < l->nf; ++i)
        if (l->f[i][0])
            return false;
    return true;
}

/* Appends key = text at (line, col) to v; a repeated key is an error. */
static hev_status add_value(hev_fs_vehicle *v, const char *key, const char *text, int line,
                            int col, hev_error *err)
{
    for (int i = 0; i < v->nval; ++i)
        if (strcmp(v->val[i].key, key) == 0)
            return hev_error_set(err, HEV_ERR_PARSE, v->file, line, col, key,
                                 "given twice (first at line %d)", v->val[i].line);
    if (v->nval == v->cap)
        return hev_error_set(err, HEV_ERR_PARSE, v->file, line, col, key,
                             "more than %d parameters", HEV_FS_MAX_KEYS);
    if (strlen(key) >= sizeof v->val[0].key || strlen(text) >= sizeof v->val[0].text)
        return hev_error_set(err, HEV_ERR_PARSE, v->file, line, col, key, "too long");
    hev_fs_value *x = &v->val[v->nval++];
    snprintf(x->key, sizeof x->key, "%s", key);
    snprintf(x->text, sizeof x->text, "%s", text);
    x->line = line;
    x->col = col;
    return HEV_OK;
}

/* One more vehicle at (line, 1) with room for nval values (at most
** HEV_FS_MAX_KEYS); the file's capacity doubles when full (one vehicle of
** HEV_FS_MAX_KEYS slots a row at a time made a reading quadratic: a 21 kB
** file of 1 800 rows took minutes). */
static hev_status grow(hev_fs_file *f, const char *path, int line, int nval, hev_error *err)
{
    if (f->n == HEV_FS_MAX_VEHICLES)
        return hev_error_set(err, HEV_ERR_PARSE, path, line, 1, "",
                             "more than %d vehicles (rows) in one file", HEV_FS_MAX_VEHICLES);
    if (f->n == f->cap) {
        const int cap = f->cap ? 2 * f->cap : 4;
        hev_fs_vehicle *nv = realloc(f->veh, (size_t)cap * sizeof *nv);
        if (!nv)
            return hev_error_set(err, HEV_ERR_NOMEM, path, line, 1, "", "out of memory");
        f->veh = nv;
        f->cap = cap;
    }
    hev_fs_vehicle *v = &f->veh[f->n];
    memset(v, 0, sizeof *v);
    v->cap = nval < 1 ? 1 : (nval > HEV_FS_MAX_KEYS ? HEV_FS_MAX_KEYS : nval);
    v->val = malloc((size_t)v->cap * sizeof *v->val);
    if (!v->val)
        return hev_error_set(err, HEV_ERR_NOMEM, path, line, 1, "", "out of memory");
    v->file = path;
    f->n++;
    return HEV_OK;
}

/* The database CSV: header of names, one vehicle a row. */
static hev_status read_db(const char *path, const char *p, const char *end, fs_line *hdr,
                          hev_fs_file *f, hev_error *err)
{
    int lineno = 1;
    hev_status s = HEV_OK;
    fs_line l = {0};
    while (p < end && s == HEV_OK) {
        ++lineno;
        if ((s = split_line(path, lineno, &p, end, &l, err)))
            break;
        if (line_blank(&l)) {
            line_free(&l);
            continue;
        }
        if (l.nf != hdr->nf) {
            s = hev_error_set(err, HEV_ERR_PARSE, path, lineno, l.col[l.nf - 1], "",
                              "%d fields, the header has %d", l.nf, hdr->nf);
            break;
        }
        if ((s = grow(f, path, lineno, l.nf, err)))
            break;
        hev_fs_vehicle *v = &f->veh[f->n - 1];
        v->line = lineno;
        for (int i = 0; i < l.nf && s == HEV_OK; ++i)
            s = add_value(v, hdr->f[i], l.f[i], lineno, l.col[i], err);
        line_free(&l);
    }
    line_free(&l);
    return s;
}

/* The single-vehicle CSV: ",Param Name,Param Value,..." then key, value rows. */
static hev_status read_single(const char *path, const char *p, const char *end, int kcol,
                              hev_fs_file *f, hev_error *err)
{
    hev_status s = grow(f, path, 1, HEV_FS_MAX_KEYS, err);
    if (s)
        return s;
    hev_fs_vehicle *v = &f->veh[0];
    v->line = 1;
    int lineno = 1;
    fs_line l = {0};
    while (p < end && s == HEV_OK) {
        ++lineno;
        if ((s = split_line(path, lineno, &p, end, &l, err)))
            break;
        if (!line_blank(&l)) {
            if (l.nf <= kcol + 1 || !l.f[kcol][0])
                s = hev_error_set(err, HEV_ERR_PARSE, path, lineno, l.col[l.nf - 1], "",
                                  "a parameter row needs a name and a value column");
            else
                s = add_value(v, l.f[kcol], l.f[kcol + 1], lineno, l.col[kcol + 1], err);
        }
        line_free(&l);
    }
    line_free(&l);
    return s;
}

static hev_status read_csv(const char *path, const char *text, size_t len, hev_fs_file *f,
                           hev_error *err)
{
    hev_status s = HEV_OK;
    const char *p = text, *end = text + len;
    if (end - p >= 3 && (unsigned char)p[0] == 0xEF && (unsigned char)p[1] == 0xBB &&
        (unsigned char)p[2] == 0xBF)
        p += 3;
    fs_line hdr = {0};
    if (p >= end) {
        s = hev_error_set(err, HEV_ERR_PARSE, path, 1, 1, "", "empty file");
    } else if (!(s = split_line(path, 1, &p, end, &hdr, err))) {
        int kcol = -1;
        for (int i = 0; i < hdr.nf && i < 2; ++i)
            if (strcmp(hdr.f[i], "Param Name") == 0)
                kcol = i;
        if (kcol >= 0) {
            snprintf(f->format, sizeof f->format, "vehicle CSV");
            s = read_single(path, p, end, kcol, f, err);
        } else if (hdr.nf >= 2 && strcmp(hdr.f[0], "selection") == 0) {
            snprintf(f->format, sizeof f->format, "database CSV");
            s = read_db(path, p, end, &hdr, f, err);
        } else {
            s = hev_error_set(err, HEV_ERR_PARSE, path, 1, 1, "",
                              "not a FASTSim vehicle CSV: the header starts neither with "
                              "'selection' (database) nor with ',Param Name' (one vehicle)");
        }
    }
    line_free(&hdr);
    return s;
}

/* ---- FASTSim 2 YAML ----------------------------------------------------- */

/* Line and column (1-based) where node n starts. */
static void node_pos(struct fy_node *n, int *line, int *col)
{
    if (n && fy_node_is_sequence(n) && fy_node_sequence_item_count(n) > 0)
        n = fy_node_sequence_get_by_index(n, 0);
    struct fy_token *tok = n && fy_node_is_scalar(n) ? fy_node_get_scalar_token(n) : NULL;
    const struct fy_mark *m = tok ? fy_token_start_mark(tok) : NULL;
    *line = m ? m->line + 1 : 0;
    *col = m ? m->column + 1 : 0;
}

/* The text of a scalar node, NUL-terminated into buf; false if not one. */
static bool scalar_text(struct fy_node *n, char *buf, size_t size)
{
    size_t len = 0;
    const char *t = n && fy_node_is_scalar(n) ? fy_node_get_scalar(n, &len) : NULL;
    if (!t || len + 1 > size)
        return false;
    memcpy(buf, t, len);
    buf[len] = '\0';
    return true;
}

/*
** Appends one YAML scalar, or sequence of scalars as "[a, b]", as text. A
** FASTSim 2 array is serialised as ndarray's mapping {v: 1, dim: [n],
** data: [...]}: its `data` is the list.
*/
static hev_status yaml_value(struct fy_node *n, const char *key, hev_fs_vehicle *v,
                             hev_error *err)
{
    if (n && fy_node_is_mapping(n)) {
        struct fy_node *d = fy_node_mapping_lookup_by_string(n, "data", FY_NT);
        if (d && fy_node_is_sequence(d))
            n = d;
    }
    int line, col;
    node_pos(n, &line, &col);
    char text[512] = "", item[64];
    if (n && fy_node_is_sequence(n)) {
        size_t len = 0;
        int cnt = fy_node_sequence_item_count(n);
        text[len++] = '[';
        for (int i = 0; i < cnt; ++i) {
            if (!scalar_text(fy_node_sequence_get_by_index(n, i), item, sizeof item))
                return hev_error_set(err, HEV_ERR_PARSE, v->file, line, col, key,
                                     "a list of numbers expected");
            int w = snprintf(text + len, sizeof text - len, "%s%s", i ? ", " : "", item);
            if (w < 0 || (size_t)w + 2 >= sizeof text - len)
                return hev_error_set(err, HEV_ERR_PARSE, v->file, line, col, key, "too long");
            len += (size_t)w;
        }
        text[len++] = ']';
        text[len] = '\0';
    } else if (n && fy_node_is_scalar(n)) {
        if (!scalar_text(n, text, sizeof text))
            return hev_error_set(err, HEV_ERR_PARSE, v->file, line, col, key, "too long");
        if (strcmp(text, "~") == 0 || strcmp(text, "null") == 0)
            text[0] = '\0';
    }
    /* a mapping is no FASTSim vehicle parameter: kept blank */
    return add_value(v, key, text, line, col, err);
}

static hev_status read_yaml(const char *path, const char *text, size_t len, hev_fs_file *f,
                            hev_error *err)
{
    hev_cfg c;
    hev_status s = hev_cfg_open_mem(&c, path, text, len, err);
    if (s)
        return s;
    snprintf(f->format, sizeof f->format, "YAML");
    struct fy_node *root = hev_cfg_root(&c);
    if (!root || !fy_node_is_mapping(root)) {
        s = hev_error_set(err, HEV_ERR_PARSE, path, 1, 1, "",
                          "a FASTSim vehicle YAML is a mapping of its parameters");
    } else if (!(s = grow(f, path, 1, HEV_FS_MAX_KEYS, err))) {
        hev_fs_vehicle *v = &f->veh[0];
        v->line = 1;
        void *it = NULL;
        struct fy_node_pair *p;
        while (s == HEV_OK && (p = fy_node_mapping_iterate(root, &it)) != NULL) {
            char key[64];
            if (!scalar_text(fy_node_pair_key(p), key, sizeof key)) {
                int line, col;
                node_pos(fy_node_pair_key(p), &line, &col);
                s = hev_error_set(err, HEV_ERR_PARSE, path, line, col, "",
                                  "a key must be a short plain name");
                break;
            }
            s = yaml_value(fy_node_pair_value(p), key, v, err);
        }
    }
    hev_cfg_close(&c);
    return s;
}

/* ---- public ------------------------------------------------------------- */

hev_status hev_fs_parse(const char *name, const char *text, size_t len, bool yaml,
                        hev_fs_file *f, hev_error *err)
{
    memset(f, 0, sizeof *f);
    hev_status s = yaml ? read_yaml(name, text, len, f, err) : read_csv(name, text, len, f, err);
    if (s == HEV_OK && f->n == 0)
        s = hev_error_set(err, HEV_ERR_PARSE, name, 1, 1, "", "no vehicle in the file");
    if (s != HEV_OK)
        hev_fs_file_free(f);
    return s;
}

hev_status hev_fs_read(const char *path, hev_fs_file *f, hev_error *err)
{
    memset(f, 0, sizeof *f);
    hev_csv_text t;
    hev_status s = hev_csv_text_load_err(path, &t, "cannot open", err);
    if (s)
        return s;
    if (t.read_errno) {
        s = hev_error_set(err, HEV_ERR_IO, path, 0, 0, "", "read failed: %s",
                          strerror(t.read_errno));
    } else {
        const char *dot = strrchr(path, '.');
        const bool yaml = dot && (strcmp(dot, ".yaml") == 0 || strcmp(dot, ".yml") == 0);
        s = hev_fs_parse(path, t.s, t.len, yaml, f, err);
    }
    hev_csv_text_free(&t);
    return s;
}

void hev_fs_file_free(hev_fs_file *f)
{
    for (int i = 0; i < f->n; ++i)
        free(f->veh[i].val);
    free(f->veh);
    f->veh = NULL;
    f->n = f->cap = 0;
}

const hev_fs_value *hev_fs_get(const hev_fs_vehicle *v, const char *key)
{
    for (int i = 0; i < v->nval; ++i)
        if (strcmp(v->val[i].key, key) == 0)
            return v->val[i].text[0] ? &v->val[i] : NULL;
    return NULL;
}

/* strtod over the whole text (blanks around allowed), finite. */
static bool parse_num(const char *s, double *x)
{
    char *e;
    errno = 0;
    double d = strtod(s, &e);
    if (e == s)
        return false;
    while (*e == ' ' || *e == '\t')
        ++e;
    if (*e || !isfinite(d) || errno == ERANGE)
        return false;
    *x = d;
    return true;
}

hev_status hev_fs_num(const hev_fs_vehicle *v, const char *key, bool required, double dflt,
                      double *x, bool *given, hev_error *err)
{
    const hev_fs_value *c = hev_fs_get(v, key);
    if (given)
        *given = c != NULL;
    if (!c) {
        *x = dflt;
        if (required)
            return hev_error_set(err, HEV_ERR_KEY, v->file, v->line, 1, key,
                                 "missing or blank; FASTSim needs it");
        return HEV_OK;
    }
    if (!parse_num(c->text, x))
        return hev_error_set(err, HEV_ERR_VALUE, v->file, c->line, c->col, key,
                             "'%s' is not a finite number", c->text);
    return HEV_OK;
}

hev_status hev_fs_list(const hev_fs_vehicle *v, const char *key, double *x, int *n,
                       hev_error *err)
{
    *n = 0;
    const hev_fs_value *c = hev_fs_get(v, key);
    if (!c)
        return HEV_OK;
    const char *p = c->text;
    while (*p == ' ')
        ++p;
    if (*p != '[')
        return hev_error_set(err, HEV_ERR_VALUE, v->file, c->line, c->col, key,
                             "a list '[a, b, ...]' expected");
    ++p;
    for (;;) {
        while (*p == ' ' || *p == '\t')
            ++p;
        if (*p == ']' && *n == 0)
            break;
        char item[64];
        size_t k = 0;
        while (*p && *p != ',' && *p != ']' && k + 1 < sizeof item)
            item[k++] = *p++;
        item[k] = '\0';
        if (*n == HEV_FS_MAX_LIST)
            return hev_error_set(err, HEV_ERR_VALUE, v->file, c->line, c->col, key,
                                 "more than %d values", HEV_FS_MAX_LIST);
        if (!parse_num(item, &x[*n]))
            return hev_error_set(err, HEV_ERR_VALUE, v->file, c->line, c->col, key,
                                 "item %d '%s' is not a finite number", *n + 1, item);
        ++*n;
        if (*p == ',') {
            ++p;
            continue;
        }
        if (*p == ']')
            break;
        return hev_error_set(err, HEV_ERR_VALUE, v->file, c->line, c->col, key,
                             "the list is not closed by ']'");
    }
    return HEV_OK;
}

hev_status hev_fs_bool(const hev_fs_vehicle *v, const char *key, bool dflt, bool *out,
                       hev_error *err)
{
    const hev_fs_value *c = hev_fs_get(v, key);
    *out = dflt;
    if (!c)
        return HEV_OK;
    const char *t = c->text;
    if (!strcmp(t, "TRUE") || !strcmp(t, "True") || !strcmp(t, "true") || !strcmp(t, "1"))
        *out = true;
    else if (!strcmp(t, "FALSE") || !strcmp(t, "False") || !strcmp(t, "false") ||
             !strcmp(t, "0"))
        *out = false;
    else
        return hev_error_set(err, HEV_ERR_VALUE, v->file, c->line, c->col, key,
                             "'%s' is not TRUE or FALSE", t);
    return HEV_OK;
}
