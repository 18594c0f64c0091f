/* cfg.c - YAML reading with located errors (see cfg.h). */
#define _POSIX_C_SOURCE 200809L /* strtok_r */
#include "io/cfg.h"

#include <errno.h>
#include <float.h>
#include <libfyaml.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hevsim/csv.h"
#include "hevsim/suggest.h"
#include "io/yaml_guard.h"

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
    char *save = NULL; /* strtok_r: the library is used from several threads */
    for (char *seg = strtok_r(p, "/", &save); seg; seg = strtok_r(NULL, "/", &save)) {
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

hev_node *hev_cfg_node_at(hev_node *root, const char *key)
{
    char path[300];
    size_t n = 0;
    for (const char *p = key; p && *p && n + 2 < sizeof path; ++p) {
        if (*p == '.' || *p == '[')
            path[n++] = '/';
        else if (*p != ']')
            path[n++] = *p;
    }
    path[n] = '\0';
    while (n > 0) { /* fall back to the nearest existing parent */
        hev_node *x = fy_node_by_path(root, path, FY_NT, FYNWF_DONT_FOLLOW);
        if (x)
            return x;
        char *slash = strrchr(path, '/');
        if (!slash)
            break;
        *slash = '\0';
        n = strlen(path);
    }
    return NULL;
}

/* Whether n is a or lies inside a. */
static bool within(hev_node *n, hev_node *a)
{
    for (; n; n = fy_node_get_parent(n))
        if (n == a)
            return true;
    return false;
}

/*
** "--set key=value" when the error at n with message msg is an override's:
** n is a value an override set (or lies inside one), or n holds an
** overridden value that msg names by its key path (a cross-field check
** reported at the mapping: "driveline.ratio 3 must equal ...").
*/
static const char *override_of(const hev_cfg *c, hev_node *n, const char *msg)
{
    for (int i = 0; i < c->n_set; ++i)
        if (c->set_node[i] && within(n, c->set_node[i]))
            return c->set_label[i];
    for (int i = 0; msg && n && i < c->n_set; ++i)
        if (c->set_node[i] && within(c->set_node[i], n) && strstr(msg, c->set_key[i]))
            return c->set_label[i];
    return NULL;
}

/* Records the error at line:col of c's file, or at the override that set n. */
static hev_status located_error(hev_cfg *c, hev_node *n, hev_status s, int line, int col,
                                const char *key, const char *msg)
{
    const char *ov = override_of(c, n, msg);
    return hev_error_set(c->err, s, ov ? ov : c->path, ov ? 0 : line, ov ? 0 : col, key, "%s",
                         msg);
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
    return located_error(c, n, s, line, col, key[0] ? key : NULL, msg);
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
    return located_error(c, map, HEV_ERR_KEY, line, col, full, "required key is missing");
}

/* --- opening ------------------------------------------------------------- */

/* A parser reporting into a diag that collects errors (none printed). */
static struct fy_parser *new_parser(struct fy_diag **diag)
{
    struct fy_diag_cfg dcfg;
    fy_diag_cfg_default(&dcfg);
    dcfg.fp = NULL;
    dcfg.output_fn = NULL;
    dcfg.colorize = false;
    *diag = fy_diag_create(&dcfg);
    if (!*diag)
        return NULL;
    fy_diag_set_collect_errors(*diag, true);
    struct fy_parse_cfg pcfg = {.search_path = "", .flags = FYPCF_QUIET, .userdata = NULL,
                                .diag = *diag};
    struct fy_parser *fyp = fy_parser_create(&pcfg);
    if (!fyp) {
        fy_diag_destroy(*diag);
        *diag = NULL;
    }
    return fyp;
}

/* The first error the diag collected, as "YAML syntax: ..." at its mark. */
static hev_status diag_error(struct fy_diag *diag, hev_error *err, const char *name,
                             const char *key, const char *fallback)
{
    void *it = NULL;
    struct fy_diag_error *e = diag ? fy_diag_errors_iterate(diag, &it) : NULL;
    if (e)
        return hev_error_set(err, HEV_ERR_PARSE, name, e->line, e->column, key,
                             "YAML syntax: %s", e->msg ? e->msg : "invalid");
    return hev_error_set(err, HEV_ERR_PARSE, name, 0, 0, key, "%s", fallback);
}

/* Nodes an alias-expanded document may hold, and how deep aliases may nest
** (docs/reliability.md): a data file needs some thousands. */
#define HEV_CFG_MAX_NODES 1000000L
#define HEV_CFG_MAX_DEPTH 200

/*
** Nodes n stands for once its aliases are expanded, counted up to budget
** (the walk stops there, so an alias bomb costs at most budget steps); a
** cycle of aliases or nesting deeper than HEV_CFG_MAX_DEPTH counts as over.
** *resolve is set when the document holds an alias or a key that is not a
** scalar (parse_one also sets it when the text holds "<<", a possible merge
** key, which libfyaml resolves or refuses). With none of these, resolving
** changes nothing: no alias to follow, no reference loop, no merge, and
** duplicate keys were refused while the document was built.
*/
static long expanded_nodes(struct fy_node *n, long budget, int depth, bool *resolve)
{
    if (!n)
        return 0;
    if (depth > HEV_CFG_MAX_DEPTH)
        return budget + 1;
    if (fy_node_is_alias(n)) {
        *resolve = true;
        n = fy_node_resolve_alias(n);
        if (!n)
            return 1; /* an undefined alias: resolving reports it */
    }
    long count = 1;
    if (fy_node_is_sequence(n)) {
        void *it = NULL;
        struct fy_node *e;
        while (count <= budget && (e = fy_node_sequence_iterate(n, &it)) != NULL)
            count += expanded_nodes(e, budget - count, depth + 1, resolve);
    } else if (fy_node_is_mapping(n)) {
        void *it = NULL;
        struct fy_node_pair *p;
        while (count <= budget && (p = fy_node_mapping_iterate(n, &it)) != NULL) {
            struct fy_node *k = fy_node_pair_key(p);
            if (!k || !fy_node_is_scalar(k))
                *resolve = true; /* a key that is not a scalar */
            count += expanded_nodes(k, budget - count, depth + 1, resolve);
            if (count <= budget)
                count += expanded_nodes(fy_node_pair_value(p), budget - count, depth + 1,
                                        resolve);
        }
    }
    return count;
}

/*
** After the first document: the stream must end. A second document is
** refused at its start (hevsim files hold one document; the rest would be
** ignored silently).
*/
static hev_status expect_stream_end(struct fy_parser *fyp, struct fy_diag *diag,
                                    const char *name, const char *key, hev_error *err)
{
    struct fy_event *ev = fy_parser_parse(fyp);
    if (!ev)
        return fy_diag_got_error(diag)
                   ? diag_error(diag, err, name, key, "not valid YAML")
                   : HEV_OK;
    hev_status s = HEV_OK;
    if (ev->type == FYET_DOCUMENT_START) {
        const struct fy_mark *m = fy_event_start_mark(ev);
        s = hev_error_set(err, HEV_ERR_PARSE, name, m ? m->line + 1 : 0, m ? m->column + 1 : 0,
                          key, "a second YAML document starts here: a hevsim file holds one "
                               "document (remove the '---' line and what follows, or merge them)");
    }
    fy_parser_event_free(fyp, ev);
    return s;
}

/*
** Parses text (malloc'd, len bytes; ownership passes to the parser's input,
** which the document keeps alive) into exactly one document with its
** aliases expanded. name and key (NULL for a file) label the messages.
*/
static hev_status parse_one(char *text, size_t len, const char *name, const char *key,
                            struct fy_document **out, hev_error *err)
{
    *out = NULL;
    /* a merge key "<<" can only be where the text holds "<<" (parse_one's
    ** caller NUL-terminates text; the parser owns it from here on) */
    bool resolve = false;
    for (const char *q = memchr(text, '<', len); q && !resolve;
         q = memchr(q + 1, '<', len - (size_t)(q + 1 - text)))
        resolve = (size_t)(q + 1 - text) < len && q[1] == '<';
    struct fy_diag *diag = NULL;
    struct fy_parser *fyp = new_parser(&diag);
    if (!fyp) {
        free(text);
        return hev_error_set(err, HEV_ERR_NOMEM, name, 0, 0, key, "cannot create parser");
    }
    if (fy_parser_set_malloc_string(fyp, text, len) != 0) {
        free(text);
        fy_parser_destroy(fyp);
        fy_diag_destroy(diag);
        return hev_error_set(err, HEV_ERR_NOMEM, name, 0, 0, key, "cannot create parser");
    }
    struct fy_document *doc = fy_parse_load_document(fyp);
    hev_status s = HEV_OK;
    if (!doc && !fy_diag_got_error(diag) && key) {
        fy_parser_destroy(fyp); /* an empty value: no document, no node */
        fy_diag_destroy(diag);
        return HEV_OK;
    }
    if (!doc && !fy_diag_got_error(diag))
        s = hev_error_set(err, HEV_ERR_PARSE, name, 1, 1, NULL,
                          "empty: no YAML document (expected a mapping of keys to values)");
    else if (!doc || fy_diag_got_error(diag))
        s = diag_error(diag, err, name, key, "not valid YAML");
    if (s == HEV_OK)
        s = expect_stream_end(fyp, diag, name, key, err);
    if (s == HEV_OK &&
        expanded_nodes(fy_document_root(doc), HEV_CFG_MAX_NODES, 0, &resolve) >
            HEV_CFG_MAX_NODES)
        s = hev_error_set(err, HEV_ERR_RESOURCE, name, 0, 0, key,
                          "its aliases expand to more than %ld nodes or nest more than %d "
                          "deep (the limit for one file: write the repeated parts out)",
                          HEV_CFG_MAX_NODES, HEV_CFG_MAX_DEPTH);
    if (s == HEV_OK && resolve && fy_document_resolve(doc) != 0)
        s = diag_error(diag, err, name, key, "cannot resolve its aliases");
    if (s == HEV_OK)
        *out = doc;
    else if (doc)
        fy_parse_document_destroy(fyp, doc);
    fy_parser_destroy(fyp);
    fy_diag_destroy(diag);
    return s;
}

/* The directory part of path ("." when it has none). */
static void dir_of(const char *path, char *dir, size_t n)
{
    snprintf(dir, n, "%s", path);
    char *slash = strrchr(dir, '/');
    if (slash == dir)
        slash[1] = '\0';
    else if (slash)
        *slash = '\0';
    else
        snprintf(dir, n, ".");
}

/*
** Reads the file (a regular file only: never blocks on a pipe), guards its
** text (yaml_guard.h) and parses it into c->doc; text given (open_string)
** is copied and treated the same.
*/
static hev_status open_common(hev_cfg *c, const char *name, const char *text, size_t len,
                              hev_error *err)
{
    memset(c, 0, sizeof *c);
    hev_error_clear(err); /* error_at keeps the first error: start clean */
    c->err = err;
    snprintf(c->path, sizeof c->path, "%s", name);
    dir_of(name, c->dir, sizeof c->dir);
    hev_csv_text t;
    memset(&t, 0, sizeof t);
    if (!text) {
        hev_status s = hev_csv_text_load_err(name, &t, "cannot open", err);
        if (s != HEV_OK)
            return s;
        if (t.read_errno) {
            int e = t.read_errno;
            hev_csv_text_free(&t);
            return hev_error_set(err, HEV_ERR_IO, name, 0, 0, NULL, "read error: %s",
                                 strerror(e));
        }
    } else {
        t.len = len;
        t.s = malloc(len + 1);
        if (!t.s)
            return hev_error_set(err, HEV_ERR_NOMEM, name, 0, 0, NULL, "out of memory");
        memcpy(t.s, text, len);
        t.s[len] = '\0';
    }
    hev_yaml_flaw f;
    if (!hev_yaml_guard(t.s, t.len, false, &f)) {
        hev_csv_text_free(&t);
        return hev_error_set(err, HEV_ERR_PARSE, name, f.line, f.col, NULL, "%s", f.what);
    }
    return parse_one(t.s, t.len, name, NULL, &c->doc, err);
}

hev_status hev_cfg_open(hev_cfg *c, const char *path, hev_error *err)
{
    return open_common(c, path, NULL, 0, err);
}

hev_status hev_cfg_open_string(hev_cfg *c, const char *name, const char *text, hev_error *err)
{
    return open_common(c, name, text ? text : "", text ? strlen(text) : 0, err);
}

hev_status hev_cfg_open_mem(hev_cfg *c, const char *name, const char *text, size_t len,
                            hev_error *err)
{
    return open_common(c, name, text ? text : "", text ? len : 0, err);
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
            char word[HEV_SUGGEST_MAX_LEN + 1] = "";
            size_t n_allowed = 0;
            while (allowed[n_allowed])
                ++n_allowed;
            if (ks && len < sizeof word)
                memcpy(word, ks, len), word[len] = '\0';
            const char *near = word[0] ? hev_suggest(word, allowed, n_allowed) : NULL;
            return hev_cfg_error_at(c, v ? v : k, HEV_ERR_KEY, "unknown key '%.*s'%s%s%s",
                                    (int)len, ks ? ks : "?", near ? " (did you mean '" : "",
                                    near ? near : "", near ? "'?)" : "");
        }
    }
    return HEV_OK;
}

/*
** The override's value as a node of c->doc: guarded and parsed as a
** one-document YAML text of its own (located syntax errors, no leak when it
** is broken), then copied into the document. An empty value is an empty
** scalar (which no number or name accepts).
*/
static hev_status override_value(hev_cfg *c, const char *label, const char *key_path,
                                 const char *yaml_value, hev_node **out)
{
    size_t len = strlen(yaml_value);
    hev_yaml_flaw f;
    if (!hev_yaml_guard(yaml_value, len, true, &f))
        return hev_error_set(c->err, HEV_ERR_PARSE, label, 0, 0, key_path,
                             "byte %d of the value: %s", f.col, f.what);
    char *text = malloc(len + 1);
    if (!text)
        return hev_error_set(c->err, HEV_ERR_NOMEM, label, 0, 0, key_path, "out of memory");
    memcpy(text, yaml_value, len + 1);
    hev_error perr;
    hev_error_clear(&perr);
    struct fy_document *vd = NULL;
    hev_status s = parse_one(text, len, label, key_path, &vd, &perr);
    if (s != HEV_OK) {
        char shown[200];
        hev_printable(yaml_value, shown, sizeof shown);
        if (perr.line > 0)
            return hev_error_set(c->err, s, label, 0, 0, key_path,
                                 "'%s' is not a YAML value (line %d, column %d: %s)", shown,
                                 perr.line, perr.column, perr.message);
        return hev_error_set(c->err, s, label, 0, 0, key_path, "'%s' is not a YAML value (%s)",
                             shown, perr.message);
    }
    hev_node *root = vd ? fy_document_root(vd) : NULL;
    *out = root ? fy_node_copy(c->doc, root) : fy_node_create_scalar_copy(c->doc, "", 0);
    if (vd)
        fy_document_destroy(vd);
    if (!*out)
        return hev_error_set(c->err, HEV_ERR_NOMEM, label, 0, 0, key_path, "cannot set the value");
    return HEV_OK;
}

/* The value under the key whose scalar text is name, comparing texts:
** libfyaml's lookup by string parses the name as YAML, and an override's key
** is user input that must never reach its parser (a `%\xff` key loops). */
static hev_node *child_named(hev_node *map, const char *name)
{
    if (!hev_cfg_is_map(map))
        return NULL;
    size_t n = strlen(name);
    void *it = NULL;
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(map, &it)) != NULL) {
        hev_node *k = fy_node_pair_key(p);
        size_t len = 0;
        const char *t = hev_cfg_is_scalar(k) ? fy_node_get_scalar(k, &len) : NULL;
        if (t && len == n && !memcmp(t, name, n))
            return fy_node_pair_value(p);
    }
    return NULL;
}

/* A key name of a data file: letters, digits, '_' and '-'. */
static bool key_name(const char *s)
{
    if (!*s)
        return false;
    for (; *s; ++s)
        if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') ||
              *s == '_' || *s == '-'))
            return false;
    return true;
}

/*
** The mapping an override's key path (split in place in path) lands in and
** its last key (*seg): every key a name, every key but the last an existing
** mapping. Errors are the override's (label, key shown).
*/
static hev_status set_target(hev_cfg *c, char *path, const char *label, const char *key,
                             hev_node **map, char **seg)
{
    *map = c->doc ? fy_document_root(c->doc) : NULL;
    *seg = path;
    for (;;) {
        char *dot = strchr(*seg, '.');
        if (dot)
            *dot = '\0';
        if (!key_name(*seg)) {
            char shown[100];
            hev_printable(*seg, shown, sizeof shown);
            return hev_error_set(c->err, HEV_ERR_KEY, label, 0, 0, key,
                                 "'%s' is not a key name (letters, digits, '_' and '-', "
                                 "joined by '.')", shown);
        }
        if (!dot)
            return hev_cfg_is_map(*map)
                       ? HEV_OK
                       : hev_error_set(c->err, HEV_ERR_KEY, label, 0, 0, key, "bad key path");
        hev_node *next = child_named(*map, *seg);
        if (!hev_cfg_is_map(next))
            return hev_error_set(c->err, HEV_ERR_KEY, label, 0, 0, key,
                                 "'%s' is not a mapping in %s", *seg, c->path);
        *map = next;
        *seg = dot + 1;
    }
}

hev_status hev_cfg_set(hev_cfg *c, const char *key_path, const char *yaml_value)
{
    return hev_cfg_set_as(c, key_path, yaml_value, key_path);
}

hev_status hev_cfg_set_as(hev_cfg *c, const char *key_path, const char *yaml_value,
                          const char *shown_key)
{
    char path[256], label[320], vshown[100], key[200];
    if (!key_path || !yaml_value || !shown_key ||
        snprintf(path, sizeof path, "%s", key_path) >= (int)sizeof path)
        return hev_error_set(c->err, HEV_ERR_ARG, NULL, 0, 0, NULL, "bad key path");
    hev_printable(yaml_value, vshown, sizeof vshown);
    hev_printable(shown_key, key, sizeof key);
    snprintf(label, sizeof label, "--set %s=%s", key, vshown);
    hev_node *map = NULL;
    char *seg = NULL;
    hev_status s = set_target(c, path, label, key, &map, &seg);
    if (s != HEV_OK)
        return s;
    if (c->n_set >= HEV_CFG_MAX_SETS)
        return hev_error_set(c->err, HEV_ERR_ARG, label, 0, 0, key,
                             "more than %d overrides of one file", HEV_CFG_MAX_SETS);
    hev_node *v = NULL;
    if ((s = override_value(c, label, key, yaml_value, &v)) != HEV_OK)
        return s;
    /* replace = remove + append: append is what sets the new node's parent,
    ** which its key path and location in messages need */
    if (child_named(map, seg)) {
        hev_node *kq = fy_node_create_scalar_copy(c->doc, seg, FY_NT); /* consumed */
        hev_node *old = kq ? fy_node_mapping_remove_by_key(map, kq) : NULL;
        for (int i = 0; old && i < c->n_set; ++i) /* forget overrides it held */
            if (c->set_node[i] && within(c->set_node[i], old))
                c->set_node[i] = NULL;
        if (old)
            fy_node_free(old);
    }
    hev_node *k = fy_node_create_scalar_copy(c->doc, seg, FY_NT);
    int rc = k ? fy_node_mapping_append(map, k, v) : -1;
    if (rc != 0 && k)
        fy_node_free(k);
    if (rc != 0) {
        fy_node_free(v);
        return hev_error_set(c->err, HEV_ERR_NOMEM, label, 0, 0, key, "cannot set the value");
    }
    c->set_node[c->n_set] = v;
    snprintf(c->set_label[c->n_set], sizeof c->set_label[0], "%s", label);
    snprintf(c->set_key[c->n_set], sizeof c->set_key[0], "%s", key_path);
    ++c->n_set;
    return HEV_OK;
}

hev_node *hev_cfg_add_map(hev_cfg *c, hev_node *map, const char *key)
{
    hev_node *have = child_named(map, key);
    if (have || !c->doc || !hev_cfg_is_map(map))
        return hev_cfg_is_map(have) ? have : NULL;
    hev_node *k = fy_node_create_scalar_copy(c->doc, key, FY_NT);
    hev_node *m = fy_node_create_mapping(c->doc);
    if (k && m && fy_node_mapping_append(map, k, m) == 0)
        return m;
    if (k)
        fy_node_free(k);
    if (m)
        fy_node_free(m);
    return NULL;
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

/*
** A scalar as a finite number: strtod (C locale) over the whole text, which
** a number must fill (its end pointer at the end). Overflow (1e999), inf and
** nan are refused, and so is a value that underflows to a subnormal or to
** zero (1e-320): no physical input of hevsim is that small, and such values
** lose precision silently.
*/
/* Only what a decimal number is written with: strtod also takes hex floats
** (0x1p13), which no YAML or hevsim file means as a number. */
static bool decimal_text(const char *s)
{
    return s[strspn(s, "+-.0123456789eE ")] == '\0';
}

hev_status hev_cfg_node_num(hev_cfg *c, hev_node *n, double *out)
{
    char b[64];
    if (!hev_cfg_is_scalar(n))
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "expected a number");
    if (!scalar_text(n, b, sizeof b))
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "expected a number (of at most %zu "
                                "characters)", sizeof b - 1);
    /* The common case first: only signs, digits and a point, which
    ** hev_csv_number reads as strtod does (exactly; strtod itself past its
    ** fast path) and accepts only when every check below would pass (the
    ** whole text a finite decimal number, not tiny). Anything else, or any
    ** doubt, takes the path below with its messages. */
    const size_t blen = strlen(b);
    if (blen > 0 && b[strspn(b, "+-.0123456789")] == '\0') {
        const hev_csv_field f = {b, (int)blen, 1};
        double x;
        if (hev_csv_number(&f, &x) == HEV_CSV_NUM_OK) {
            *out = x;
            return HEV_OK;
        }
    }
    char *end;
    errno = 0;
    double v = strtod(b, &end);
    int e = errno;
    while (*end == ' ')
        ++end;
    if (end == b || *end != '\0')
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "'%s' is not a number", b);
    if (!isfinite(v) || (e == ERANGE && fabs(v) > 1.0))
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "'%s' is not a finite number", b);
    if (!decimal_text(b))
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "'%s' is not a decimal number", b);
    if (e == ERANGE || (v != 0.0 && fabs(v) < DBL_MIN))
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE,
                                "'%s' is too small to be represented (below %g): write 0 or a "
                                "larger value", b, DBL_MIN);
    *out = v;
    return HEV_OK;
}

hev_status hev_cfg_num(hev_cfg *c, hev_node *map, const char *key, double scale,
                       double lo, double hi, bool required, double *out)
{
    hev_node *n = hev_cfg_get(c, map, key);
    if (!n)
        return required ? missing(c, map, key) : HEV_OK;
    double v = 0.0;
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

/*
** Physical magnitudes of the numbers in lists and tables, by key (in the
** file's units): a breakpoint or value beyond them is a typo or garbage,
** never data (an engine speed of -1e308 rpm). The readers check signs and
** orders of their own; these bounds only keep every number finite and
** plausible. A key not named here gets |x| <= 1e9.
*/
typedef struct key_range {
    const char *key;
    double lo, hi;
} key_range;

static const key_range key_ranges[] = {
    {"speed_rpm", 0.0, 1e6},          {"torque_nm", -1e6, 1e6},
    {"power_kw", -1e5, 1e5},          {"power_w", -1e8, 1e8},
    {"fuel_g_s", -1e4, 1e4},          {"fuel_ml_s", -1e4, 1e4},
    {"efficiency_pct", -1e3, 1e3},    {"speed_ratio", 0.0, 100.0},
    {"ratio", -1e3, 1e3},             {"rpm_per_sqrt_nm", 0.0, 1e6},
    {"factor", -1e3, 1e3},            {"temp_c", -1e4, 1e4},
    {"soc_pct", -1e3, 1e3},           {"fmep_bar", -1e3, 1e3},
    {"ratios", -1e3, 1e3},            {"efficiencies", -1e3, 1e3},
    {"voltage_v", -1e5, 1e5},         {NULL, -1e9, 1e9},
};

/* The allowed range of values listed under key (key_ranges). */
static const key_range *range_of(const char *key)
{
    const key_range *r = key_ranges;
    while (r->key && (!key || strcmp(r->key, key) != 0))
        ++r;
    return r;
}

/* The numbers of sequence n under key (NULL: unnamed), each in key's range
** (range_of) and times scale; bad (when given) marks null cells. */
static hev_status read_seq(hev_cfg *c, hev_node *n, const char *key, double scale, int max,
                           double *out, unsigned char *bad, int *count)
{
    if (!hev_cfg_is_seq(n))
        return hev_cfg_error_at(c, n, HEV_ERR_VALUE, "expected a list of numbers [a, b, ...]");
    int len = fy_node_sequence_item_count(n);
    if (len > max)
        return hev_cfg_error_at(c, n, HEV_ERR_TABLE, "%d values; at most %d are allowed", len, max);
    const key_range *r = range_of(key);
    void *it = NULL; /* the items in order (by index would walk the list each time) */
    for (int i = 0; i < len; ++i) {
        hev_node *e = fy_node_sequence_iterate(n, &it);
        if (bad && is_null_scalar(e)) {
            bad[i] = 1;
            out[i] = 0.0;
            continue;
        }
        if (bad)
            bad[i] = 0;
        double v = 0.0;
        hev_status s = hev_cfg_node_num(c, e, &v);
        if (s != HEV_OK)
            return s;
        if (v < r->lo || v > r->hi)
            return hev_cfg_error_at(c, e, HEV_ERR_VALUE, "%g is outside the allowed range [%g, %g]",
                                    v, r->lo, r->hi);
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
    return read_seq(c, v, key, scale, max, out, NULL, n);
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
        if ((s = read_seq(c, row, zkey, zscale, HEV_TABLE2D_MAX, w->z[i], w->infeasible[i],
                          &nr)))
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
