/* csv.c - the shared CSV reader: file bytes, lines and located fields, numbers,
** tables of named columns (see csv.h). */
#define _POSIX_C_SOURCE 200809L
#include "hevsim/csv.h"

#include <errno.h>
#include <fcntl.h>
#include <float.h>
#include <stdint.h>
#include <sys/stat.h>
#include <unistd.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/version_text.h"

/* ---- a file's bytes ------------------------------------------------------ */

void hev_csv_text_free(hev_csv_text *t)
{
    if (!t)
        return;
    free(t->s);
    memset(t, 0, sizeof *t);
}

/*
** Opens path for reading only when it is a regular file: open(O_NONBLOCK)
** cannot block on a named pipe with no writer (fopen would wait forever),
** and fstat of the open descriptor tells what was opened, before any read.
** Returns the FILE or NULL with t->open_errno / t->not_regular set.
*/
static FILE *open_regular(const char *path, hev_csv_text *t)
{
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) {
        t->open_errno = errno;
        return NULL;
    }
    struct stat sb;
    if (fstat(fd, &sb) != 0) {
        t->open_errno = errno;
        close(fd);
        return NULL;
    }
    if (!S_ISREG(sb.st_mode)) {
        if (S_ISDIR(sb.st_mode))
            t->open_errno = EISDIR;
        else
            t->not_regular = true;
        close(fd);
        return NULL;
    }
    int fl = fcntl(fd, F_GETFL);
    if (fl != -1)
        (void)fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    FILE *f = fdopen(fd, "rb");
    if (!f) {
        t->open_errno = errno;
        close(fd);
    }
    return f;
}

const char *hev_csv_text_why(const hev_csv_text *t)
{
    if (t->not_regular)
        return "not a regular file (a named pipe, device or socket)";
    if (t->open_errno == EISDIR)
        return "is a directory";
    return strerror(t->open_errno ? t->open_errno : EIO);
}

/* The whole file, grown by doubling; a read error keeps what came before it
** (each format decides what a failed read means for it). */
hev_status hev_csv_text_load(const char *path, hev_csv_text *t)
{
    memset(t, 0, sizeof *t);
    FILE *f = open_regular(path, t);
    if (!f)
        return HEV_ERR_IO;
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    size_t got;
    while (buf && (got = fread(buf + n, 1, cap - n - 1, f)) > 0) {
        n += got;
        if (n + 1 >= cap) {
            char *nb = cap <= SIZE_MAX / 2 ? realloc(buf, cap * 2) : NULL;
            if (!nb) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = nb;
            cap *= 2;
        }
    }
    if (buf && ferror(f))
        t->read_errno = errno ? errno : EIO;
    fclose(f);
    if (!buf)
        return HEV_ERR_NOMEM;
    buf[n] = '\0';
    t->s = buf;
    t->len = n;
    return HEV_OK;
}

/* ---- lines and fields ---------------------------------------------------- */

/* c != '\0' && strchr(set, c) != NULL, without the call: the dialects' sets
** are a few bytes and this runs for every byte at a field's ends. */
static inline bool in_set(const char *set, char c)
{
    for (; *set; ++set)
        if (*set == c)
            return true;
    return false;
}

void hev_csv_reader_init(hev_csv_reader *r, const char *file, const char *text, size_t len,
                         const hev_csv_dialect *d)
{
    memset(r, 0, sizeof *r);
    r->file_ = file ? file : "";
    r->d_ = *d;
    r->pos_ = text;
    r->end_ = text + len;
}

void hev_csv_reader_free(hev_csv_reader *r)
{
    if (!r)
        return;
    free(r->field);
    r->field = NULL;
    r->cap_ = 0;
    r->nfield = 0;
}

/*
** Takes the next line's bytes: up to and with the LF, or at most max_line
** bytes when the dialect sets it (fgets). Returns false at the end. *n gets
** the line's length without the LF, from a NUL byte on, and without the
** CRs before the LF; *too_long whether fgets would have filled its buffer
** without reaching the LF (no NUL shortened the line).
*/
static bool take_line(hev_csv_reader *r, const char **line, int *n, bool *too_long)
{
    if (r->pos_ >= r->end_)
        return false;
    size_t avail = (size_t)(r->end_ - r->pos_);
    size_t max = (size_t)r->d_.max_line;
    size_t lim = max > 0 && max < avail ? max : avail;
    const char *p = r->pos_;
    const char *nl = memchr(p, '\n', lim);
    size_t take = nl ? (size_t)(nl - p) + 1 : lim;
    r->pos_ += take;
    *too_long = max > 0 && !nl && take == max && !memchr(p, '\0', take);
    size_t k = nl ? take - 1 : take;
    const char *z = memchr(p, '\0', k);
    if (z)
        k = (size_t)(z - p);
    while (k > 0 && p[k - 1] == '\r')
        --k;
    *line = p;
    *n = k > (size_t)0x7fffffff ? 0x7fffffff : (int)k;
    return true;
}

static bool push_field(hev_csv_reader *r, const char *s, int len, int col)
{
    if (r->nfield == r->cap_) {
        int nc = r->cap_ ? 2 * r->cap_ : 16;
        hev_csv_field *nf = realloc(r->field, (size_t)nc * sizeof *nf);
        if (!nf)
            return false;
        r->field = nf;
        r->cap_ = nc;
    }
    r->field[r->nfield++] = (hev_csv_field){s, len, col};
    return true;
}

/* Comma-separated fields of text[0, n), each trimmed of lead/trail blanks. */
static bool split_commas(hev_csv_reader *r, int n)
{
    const char *t = r->text;
    int start = 0;
    for (;;) {
        int e = start;
        while (e < n && t[e] != ',')
            ++e;
        int b = start, fe = e;
        while (b < fe && in_set(r->d_.lead, t[b]))
            ++b;
        while (fe > b && in_set(r->d_.trail, t[fe - 1]))
            --fe;
        if (!push_field(r, t + b, fe - b, b + 1))
            return false;
        if (e >= n)
            return true;
        start = e + 1;
    }
}

/* Fields of text[0, n) separated by a comma (blanks around it allowed) or
** by runs of blanks; a trailing comma is ignored, an empty field between
** commas (or before the first) is noted in empty_col. */
static bool split_blanks(hev_csv_reader *r, int n)
{
    const char *t = r->text;
    int i = 0;
    bool expect = true; /* a field is required before the next comma */
    while (i < n) {
        if (in_set(r->d_.lead, t[i])) {
            ++i;
            continue;
        }
        if (t[i] == ',') {
            if (expect && !r->empty_col)
                r->empty_col = i + 1;
            expect = true;
            ++i;
            continue;
        }
        int start = i;
        while (i < n && t[i] != ',' && !in_set(r->d_.lead, t[i]))
            ++i;
        if (!push_field(r, t + start, i - start, start + 1))
            return false;
        expect = false;
    }
    return true;
}

/*
** One line: the line end and a NUL's tail cut (take_line), the trailing
** blanks measured, blank and comment lines skipped (or a blank one
** returned), a byte-order mark dropped, then the fields split.
*/
bool hev_csv_next(hev_csv_reader *r, hev_error *err)
{
    const char *line;
    int n;
    bool too_long;
    while (take_line(r, &line, &n, &too_long)) {
        ++r->line;
        if (too_long) {
            r->status = hev_error_set(err, HEV_ERR_PARSE, r->file_, r->line, 1, NULL,
                                      "line too long");
            return false;
        }
        int len = n;
        while (len > 0 && in_set(r->d_.trail, line[len - 1]))
            --len;
        int lead = 0;
        while (lead < len && in_set(r->d_.lead, line[lead]))
            ++lead;
        r->text = line;
        r->len = len;
        r->full_len = n;
        r->nfield = 0;
        r->empty_col = 0;
        r->blank = lead == len;
        if (r->blank && r->d_.skip_blank)
            continue;
        if (r->blank)
            return true;
        if (r->d_.comment && line[lead] == r->d_.comment)
            continue;
        if (r->d_.bom && r->line == 1 && len >= 3 && (unsigned char)line[0] == 0xEF &&
            (unsigned char)line[1] == 0xBB && (unsigned char)line[2] == 0xBF) {
            r->text += 3;
            r->len -= 3;
            r->full_len -= 3;
        }
        bool ok = r->d_.blank_sep
                      ? split_blanks(r, r->len)
                      : split_commas(r, r->d_.trim_line ? r->len : r->full_len);
        if (!ok) {
            r->status = hev_error_set(err, HEV_ERR_NOMEM, r->file_, r->line, 0, NULL,
                                      "out of memory");
            return false;
        }
        return true;
    }
    return false;
}

/*
** The common case without strtod: [+-]digits[.digits] with at most 15
** significant digits and 22 after the point. The digits as an integer m <
** 10^15 < 2^53 and 10^k (k <= 22) are both exact doubles, so m / 10^k is
** the correctly rounded value, which is what glibc's strtod returns
** (Clinger's fast path: W. D. Clinger, "How to read floating point numbers
** accurately", PLDI 1990). false: any other form (exponents, blanks, more
** digits), left to strtod.
*/
static bool decimal_fast(const char *s, int len, double *x)
{
    static const double p10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                 1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    int i = 0, seen = 0, digits = 0, frac = -1; /* digits: significant ones */
    bool neg = false;
    if (i < len && (s[i] == '-' || s[i] == '+'))
        neg = s[i++] == '-';
    uint64_t m = 0;
    for (; i < len; ++i) {
        const char c = s[i];
        if (c == '.' && frac < 0) {
            frac = 0;
            continue;
        }
        if (c < '0' || c > '9')
            return false;
        ++seen;
        if (m > 0 || c != '0')
            ++digits;
        if (frac >= 0)
            ++frac;
        m = 10 * m + (uint64_t)(c - '0');
        if (digits > 15 || frac > 22)
            return false;
    }
    if (seen == 0)
        return false; /* a sign or a point alone */
    const int k = frac > 0 ? frac : 0;
    const double v = (double)m / p10[k];
    *x = neg ? -v : v;
    return true;
}

/* strtod on a NUL-terminated copy of the field (fields are not terminated
** in the line); the whole field must be the number. */
hev_csv_num hev_csv_number(const hev_csv_field *f, double *x)
{
    if (f->len <= 0)
        return HEV_CSV_NUM_NONE;
    if (decimal_fast(f->s, f->len, x))
        return HEV_CSV_NUM_OK;
    char small[128];
    char *buf = (size_t)f->len < sizeof small ? small : malloc((size_t)f->len + 1);
    if (!buf)
        return HEV_CSV_NUM_NONE;
    memcpy(buf, f->s, (size_t)f->len);
    buf[f->len] = '\0';
    char *end = NULL;
    errno = 0;
    double v = strtod(buf, &end);
    bool whole = end == buf + f->len, range = errno == ERANGE;
    if (buf != small)
        free(buf);
    if (!whole)
        return HEV_CSV_NUM_NONE;
    *x = v;
    if (!isfinite(v) || (range && fabs(v) > 1.0))
        return HEV_CSV_NUM_NONFINITE;
    return range || (v != 0.0 && fabs(v) < DBL_MIN) ? HEV_CSV_NUM_TINY : HEV_CSV_NUM_OK;
}

/* ---- a table of named columns ------------------------------------------- */

/* hevsim's CSV: commas, any isspace() blank trimmed, '#' comment lines (the
** ones hev_csv_write_meta opens every CSV with). */
#define TABLE_BLANKS " \t\n\v\f\r"
static const hev_csv_dialect table_dialect = {.lead = TABLE_BLANKS, .trail = TABLE_BLANKS,
                                              .comment = '#'};

/* One "# key: value" line, control characters shown as '?'. */
static void meta_line(FILE *f, const char *key, const char *value)
{
    fprintf(f, "# %s: ", key);
    if (!value || !value[0])
        value = "-";
    for (const unsigned char *p = (const unsigned char *)value; *p; ++p)
        fputc(*p < 0x20 || *p == 0x7f ? '?' : *p, f);
    fputc('\n', f);
}

void hev_csv_write_meta(FILE *f, const hev_csv_meta *m)
{
    fprintf(f, "# hevsim %s\n", HEV_VERSION_STRING);
    meta_line(f, "vehicle", m ? m->vehicle : NULL);
    meta_line(f, "cycle", m ? m->cycle : NULL);
    meta_line(f, "mode", m ? m->mode : NULL);
    meta_line(f, "ems", m ? m->ems : NULL);
    if (m && m->dt > 0.0)
        fprintf(f, "# dt: %g s\n", m->dt);
    else
        fprintf(f, "# dt: -\n");
}

void hev_csv_table_free(hev_csv_table *t)
{
    if (!t)
        return;
    for (int i = 0; i < t->ncol; ++i) {
        free(t->col[i].name);
        free(t->col[i].v);
    }
    free(t->col);
    memset(t, 0, sizeof *t);
}

int hev_csv_table_find(const hev_csv_table *t, const char *name)
{
    for (int i = 0; i < t->ncol; ++i)
        if (!strcmp(t->col[i].name, name))
            return i;
    return -1;
}

/* The header line: one named column per field (checked as csv.h says). */
static hev_status read_header(hev_csv_table *t, const hev_csv_reader *r, hev_error *err)
{
    const int n = r->nfield;
    const hev_csv_field *f = r->field;
    if (n > HEV_CSV_MAX_COLUMNS)
        return hev_error_set(err, HEV_ERR_PARSE, t->file, r->line,
                             f[HEV_CSV_MAX_COLUMNS - 1].col, NULL, "more than %d columns",
                             HEV_CSV_MAX_COLUMNS);
    t->col = calloc((size_t)n, sizeof *t->col);
    if (!t->col)
        return hev_error_set(err, HEV_ERR_NOMEM, t->file, r->line, 1, NULL, "out of memory");
    for (int i = 0; i < n; ++i) {
        size_t len = (size_t)f[i].len;
        if (len == 0)
            return hev_error_set(err, HEV_ERR_PARSE, t->file, r->line, f[i].col, NULL,
                                 "column %d has no name", i + 1);
        char *name = malloc(len + 1);
        if (!name)
            return hev_error_set(err, HEV_ERR_NOMEM, t->file, r->line, f[i].col, NULL,
                                 "out of memory");
        memcpy(name, f[i].s, len);
        name[len] = '\0';
        t->col[i].name = name;
        t->col[i].header_col = f[i].col;
        t->ncol = i + 1;
        for (int j = 0; j < i; ++j)
            if (!strcmp(t->col[j].name, name))
                return hev_error_set(err, HEV_ERR_PARSE, t->file, r->line, f[i].col, name,
                                     "column name repeated (first at column %d)",
                                     t->col[j].header_col);
        /* a header of numbers is a missing header */
        double x;
        if (hev_csv_number(&f[i], &x) == HEV_CSV_NUM_OK)
            return hev_error_set(err, HEV_ERR_PARSE, t->file, r->line, f[i].col, NULL,
                                 "'%s' is a number: the first line must name the columns",
                                 name);
    }
    return HEV_OK;
}

/* Appends a row's values (numeric columns) at index t->nrow, growing the
** arrays; the first row decides which columns are numeric. */
static hev_status add_row(hev_csv_table *t, const hev_csv_reader *r, int *cap, hev_error *err)
{
    const hev_csv_field *f = r->field;
    if (t->nrow == 0)
        for (int i = 0; i < t->ncol; ++i) {
            double x;
            t->col[i].numeric = hev_csv_number(&f[i], &x) != HEV_CSV_NUM_NONE;
            t->col[i].first_line = r->line;
            t->col[i].first_col = f[i].col;
        }
    if (t->nrow == *cap) {
        int nc = *cap ? 2 * *cap : 1024;
        for (int i = 0; i < t->ncol; ++i) {
            if (!t->col[i].numeric)
                continue;
            double *v = realloc(t->col[i].v, (size_t)nc * sizeof *v);
            if (!v)
                return hev_error_set(err, HEV_ERR_NOMEM, t->file, r->line, 1, NULL,
                                     "out of memory");
            t->col[i].v = v;
        }
        *cap = nc;
    }
    for (int i = 0; i < t->ncol; ++i) {
        if (!t->col[i].numeric)
            continue;
        double x;
        hev_csv_num k = hev_csv_number(&f[i], &x);
        if (k != HEV_CSV_NUM_OK) {
            int len = f[i].len;
            if (len == 0)
                return hev_error_set(err, HEV_ERR_PARSE, t->file, r->line, f[i].col,
                                     t->col[i].name, "empty value, expected a number");
            if (k == HEV_CSV_NUM_TINY)
                return hev_error_set(err, HEV_ERR_PARSE, t->file, r->line, f[i].col,
                                     t->col[i].name, "'%.*s' is too small to be represented "
                                     "(write 0)", len > 40 ? 40 : len, f[i].s);
            return hev_error_set(err, HEV_ERR_PARSE, t->file, r->line, f[i].col,
                                 t->col[i].name, "'%.*s' is not a finite number",
                                 len > 40 ? 40 : len, f[i].s);
        }
        t->col[i].v[t->nrow] = x;
    }
    t->nrow++;
    return HEV_OK;
}

/* Reads the table from text; read_errno: a read that failed after the text
** (reported once the text read is found sound). */
static hev_status table_from_text(hev_csv_table *t, const char *text, size_t len,
                                  int read_errno, hev_error *err)
{
    hev_csv_reader r;
    hev_csv_reader_init(&r, t->file, text, len, &table_dialect);
    bool have_header = false;
    int cap = 0;
    hev_status s = HEV_OK;
    while (s == HEV_OK && hev_csv_next(&r, err)) {
        if (r.blank) {
            if (!have_header)
                s = hev_error_set(err, HEV_ERR_PARSE, t->file, r.line, 1, NULL,
                                  "blank line where the header (column names) should be");
            continue; /* blank lines between or after rows are harmless */
        }
        if (!have_header) {
            s = read_header(t, &r, err);
            have_header = true;
            continue;
        }
        if (r.nfield != t->ncol) {
            int col = r.nfield > t->ncol && t->ncol < HEV_CSV_MAX_COLUMNS
                          ? r.field[t->ncol].col
                          : r.full_len + 1;
            s = hev_error_set(err, HEV_ERR_PARSE, t->file, r.line, col, NULL,
                              "%d field%s, the header names %d columns", r.nfield,
                              r.nfield == 1 ? "" : "s", t->ncol);
            break;
        }
        s = add_row(t, &r, &cap, err);
    }
    if (s == HEV_OK)
        s = r.status;
    if (s == HEV_OK && read_errno)
        s = hev_error_set(err, HEV_ERR_IO, t->file, 0, 0, NULL, "read error: %s",
                          strerror(read_errno));
    else if (s == HEV_OK && !have_header)
        s = hev_error_set(err, HEV_ERR_PARSE, t->file, 1, 1, NULL,
                          "empty file: expected a header naming the columns");
    else if (s == HEV_OK && t->nrow == 0)
        s = hev_error_set(err, HEV_ERR_PARSE, t->file, r.line + 1, 1, NULL,
                          "no data rows after the header");
    hev_csv_reader_free(&r);
    return s;
}

hev_status hev_csv_table_parse(const char *file, const char *text, size_t len,
                               hev_csv_table *t, hev_error *err)
{
    hev_error_clear(err);
    memset(t, 0, sizeof *t);
    snprintf(t->file, sizeof t->file, "%s", file ? file : "");
    hev_status s = table_from_text(t, text, len, 0, err);
    if (s != HEV_OK)
        hev_csv_table_free(t);
    return s;
}

hev_status hev_csv_text_load_err(const char *path, hev_csv_text *t, const char *verb,
                                 hev_error *err)
{
    hev_status s = hev_csv_text_load(path, t);
    if (s == HEV_ERR_IO)
        return hev_error_set(err, HEV_ERR_IO, path, 0, 0, NULL, "%s: %s", verb,
                             hev_csv_text_why(t));
    if (s != HEV_OK)
        return hev_error_set(err, HEV_ERR_NOMEM, path, 0, 0, NULL, "out of memory");
    return HEV_OK;
}

hev_status hev_csv_table_read(const char *path, hev_csv_table *t, hev_error *err)
{
    hev_error_clear(err);
    memset(t, 0, sizeof *t);
    snprintf(t->file, sizeof t->file, "%s", path);
    hev_csv_text txt;
    hev_status s = hev_csv_text_load_err(path, &txt, "cannot read", err);
    if (s != HEV_OK)
        return s;
    s = table_from_text(t, txt.s, txt.len, txt.read_errno, err);
    hev_csv_text_free(&txt);
    if (s != HEV_OK)
        hev_csv_table_free(t);
    return s;
}
