/* cycle_io.c - drive-cycle files: the CSV and EPA text readers on the shared
** CSV reader (csv.h), and the cycle search path (see cycle.h,
** docs/cycles.md). The trace's own logic is in numerics/cycle.c. */
#define _POSIX_C_SOURCE 200809L
#include "hevsim/cycle.h"

#include <ctype.h>
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hevsim/csv.h"
#include "hevsim/io.h"
#include "hevsim/units.h"

/* ---- parsing ------------------------------------------------------------ */

enum { SPEED_MPS, SPEED_KMH, SPEED_MPH };
enum { GRADE_NONE, GRADE_FRAC, GRADE_PCT, GRADE_RAD };

/*
** Cycle text: fields separated by a comma (with optional blanks around it)
** or by runs of blanks (space/tab), so that EPA's tab- or space-separated
** schedules read as they are published; '#' comments, blank lines, CRLF and
** a UTF-8 byte-order mark allowed.
*/
static const hev_csv_dialect cycle_dialect = {
    .lead = " \t", .trail = " \t\r", .blank_sep = true, .trim_line = true,
    .comment = '#', .skip_blank = true, .bom = true};

/* Parses a field as a number: 0 ok, 1 not a number, 2 not finite, 3 too
** small to be represented (underflow, a subnormal). A cycle's numbers are
** short: 80 characters or more is not one. */
static int field_num(const hev_csv_field *f, double *out)
{
    if (f->len >= 80)
        return 1;
    double x = 0.0;
    switch (hev_csv_number(f, &x)) {
    case HEV_CSV_NUM_OK:
        *out = x;
        return 0;
    case HEV_CSV_NUM_TINY:
        return 3;
    case HEV_CSV_NUM_NONFINITE:
        return 2;
    default:
        return 1;
    }
}

/* A cycle's physical magnitudes: times within +-1e9 s (31 years), speeds up
** to 1000 m/s; beyond is a typo or garbage, never a drive cycle. */
#define CYCLE_MAX_TIME_S 1e9
#define CYCLE_MAX_SPEED_MPS 1e3

typedef struct layout {
    int ncols;       /* numeric columns expected (2 or 3); 0 = from first row */
    int speed_unit;
    int grade_unit;
} layout;

static void lower_copy(char *dst, size_t size, const char *s, int len)
{
    size_t n = 0;
    for (int i = 0; i < len && n + 1 < size; ++i)
        dst[n++] = (char)tolower((unsigned char)s[i]);
    dst[n] = '\0';
}

/* Named CSV header: every token a known column name. Returns 1 if it is one.
** n: the line's fields, negative if it has an empty one. */
static int header_named(const hev_csv_field *f, int n, layout *lay)
{
    if (n < 2 || n > 3)
        return 0;
    char tok[64];
    lower_copy(tok, sizeof tok, f[0].s, f[0].len);
    if (strcmp(tok, "time_s") && strcmp(tok, "time") && strcmp(tok, "t"))
        return 0;
    lower_copy(tok, sizeof tok, f[1].s, f[1].len);
    if (!strcmp(tok, "speed_mps") || !strcmp(tok, "speed_m_s") || !strcmp(tok, "v_mps"))
        lay->speed_unit = SPEED_MPS;
    else if (!strcmp(tok, "speed_kmh") || !strcmp(tok, "speed_kph") || !strcmp(tok, "speed_km_h"))
        lay->speed_unit = SPEED_KMH;
    else if (!strcmp(tok, "speed_mph"))
        lay->speed_unit = SPEED_MPH;
    else
        return 0;
    lay->grade_unit = GRADE_NONE;
    if (n == 3) {
        lower_copy(tok, sizeof tok, f[2].s, f[2].len);
        if (!strcmp(tok, "grade") || !strcmp(tok, "grade_frac"))
            lay->grade_unit = GRADE_FRAC;
        else if (!strcmp(tok, "grade_pct") || !strcmp(tok, "grade_percent"))
            lay->grade_unit = GRADE_PCT;
        else if (!strcmp(tok, "grade_rad"))
            lay->grade_unit = GRADE_RAD;
        else
            return 0;
    }
    lay->ncols = n;
    return 1;
}

/* EPA-style free-text header ("seconds\tmph", "Test Time, secs  Target Speed, mph"). */
static int header_epa(const char *line, int len, layout *lay)
{
    char low[512];
    lower_copy(low, sizeof low, line, len);
    if (!strstr(low, "sec") && !strstr(low, "time"))
        return 0;
    if (strstr(low, "mph") || strstr(low, "mi/h"))
        lay->speed_unit = SPEED_MPH;
    else if (strstr(low, "km/h") || strstr(low, "kmh") || strstr(low, "kph"))
        lay->speed_unit = SPEED_KMH;
    else if (strstr(low, "m/s") || strstr(low, "mps"))
        lay->speed_unit = SPEED_MPS;
    else
        return 0;
    lay->grade_unit = GRADE_NONE;
    lay->ncols = 2;
    return 1;
}

typedef struct growbuf {
    double *t, *v, *g;
    int n, cap;
} growbuf;

static int grow_push(growbuf *b, double t, double v, double g)
{
    if (b->n == b->cap) {
        int cap = b->cap ? 2 * b->cap : 2048;
        double *nt = realloc(b->t, (size_t)cap * sizeof *nt);
        if (nt)
            b->t = nt;
        double *nv = realloc(b->v, (size_t)cap * sizeof *nv);
        if (nv)
            b->v = nv;
        double *ng = realloc(b->g, (size_t)cap * sizeof *ng);
        if (ng)
            b->g = ng;
        if (!nt || !nv || !ng)
            return 0;
        b->cap = cap;
    }
    b->t[b->n] = t;
    b->v[b->n] = v;
    b->g[b->n] = g;
    b->n++;
    return 1;
}

static void grow_free(growbuf *b)
{
    free(b->t);
    free(b->v);
    free(b->g);
}

static const char *stem_of(const char *path, char *buf, size_t size)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    snprintf(buf, size, "%s", base);
    char *dot = strrchr(buf, '.');
    if (dot && dot != buf)
        *dot = '\0';
    return buf;
}

#define MAX_HEADER_LINES 5

/* One parse: the header lines before the data, the layout, the samples. */
typedef struct cycle_reading {
    const char *file;
    int headers;      /* header lines (title or column names) before the data */
    const char *hdr;  /* the last of them, which names the columns; NULL: none */
    int hdr_len, hdr_line;
    int hdr_ok;       /* it tells the columns, as hdr_lay */
    layout hdr_lay;
    int have_layout;
    layout lay;       /* the columns of the data rows */
    growbuf b;        /* samples: s, m/s, rad */
} cycle_reading;

/*
** A line before the data whose first field is not a number. Only the last
** such line names the columns: it is read now, judged at the first data row.
*/
static hev_status take_header_line(cycle_reading *c, const hev_csv_reader *r, int nf,
                                   hev_error *err)
{
    if (++c->headers > MAX_HEADER_LINES)
        return hev_error_set(err, HEV_ERR_PARSE, c->file, r->line, 1, NULL,
                             "more than %d header lines before the first data row",
                             MAX_HEADER_LINES);
    c->hdr = r->text;
    c->hdr_len = r->len;
    c->hdr_line = r->line;
    c->hdr_lay = (layout){0, SPEED_MPS, GRADE_NONE};
    c->hdr_ok = header_named(r->field, nf, &c->hdr_lay) ||
                header_epa(r->text, r->len, &c->hdr_lay);
    return HEV_OK;
}

/* At the first data row: the columns from the header line, or (no header)
** time_s,speed_mps[,grade] from the row itself. */
static hev_status settle_layout(cycle_reading *c, hev_error *err)
{
    if (c->hdr) {
        if (!c->hdr_ok)
            return hev_error_set(err, HEV_ERR_PARSE, c->file, c->hdr_line, 1, NULL,
                                 "cannot tell the columns from the header line "
                                 "'%.*s' (expected time_s,speed_mps[,grade] with "
                                 "speed_kmh/speed_mph allowed, or an EPA header "
                                 "such as 'seconds<TAB>mph')",
                                 c->hdr_len > 120 ? 120 : c->hdr_len, c->hdr);
        c->lay = c->hdr_lay;
    } else {
        c->lay.ncols = 0; /* time_s,speed_mps[,grade] from the first row */
    }
    c->have_layout = 1;
    return HEV_OK;
}

/* The row has the layout's columns (nf: its fields, negative if one is empty). */
static hev_status check_columns(cycle_reading *c, const hev_csv_reader *r, int nf,
                                hev_error *err)
{
    if (nf < 0)
        return hev_error_set(err, HEV_ERR_PARSE, c->file, r->line, -nf, NULL,
                             "empty field");
    if (c->lay.ncols == 0) {
        if (nf == 3)
            c->lay.grade_unit = GRADE_FRAC;
        c->lay.ncols = nf >= 3 ? 3 : 2;
    }
    if (nf < 2)
        return hev_error_set(err, HEV_ERR_PARSE, c->file, r->line, r->len + 1, "speed",
                             "missing speed column (a row is: time, speed%s)",
                             c->lay.ncols == 3 ? ", grade" : "");
    if (nf < c->lay.ncols)
        return hev_error_set(err, HEV_ERR_PARSE, c->file, r->line, r->len + 1, "grade",
                             "missing grade column");
    if (nf > c->lay.ncols)
        return hev_error_set(err, HEV_ERR_PARSE, c->file, r->line,
                             r->field[c->lay.ncols].col, NULL,
                             "unexpected extra column (expected %d columns)", c->lay.ncols);
    return HEV_OK;
}

/* The row's numbers as written: time, speed[, grade]. res0 >= 0: field 0
** already read (field_num's result res0, its value x0). */
static hev_status row_numbers(const cycle_reading *c, const hev_csv_reader *r, double val[3],
                              int res0, double x0, hev_error *err)
{
    static const char *const keys[] = {"time", "speed", "grade"};
    for (int k = 0; k < r->nfield; ++k) {
        const hev_csv_field *f = &r->field[k];
        int res;
        if (k == 0 && res0 >= 0) {
            res = res0;
            if (res == 0)
                val[0] = x0;
        } else {
            res = field_num(f, &val[k]);
        }
        if (res == 1)
            return hev_error_set(err, HEV_ERR_PARSE, c->file, r->line, f->col, keys[k],
                                 "'%.*s' is not a number", f->len > 40 ? 40 : f->len, f->s);
        if (res == 2)
            return hev_error_set(err, HEV_ERR_VALUE, c->file, r->line, f->col, keys[k],
                                 "'%.*s' is not a finite number", f->len > 40 ? 40 : f->len,
                                 f->s);
        if (res == 3)
            return hev_error_set(err, HEV_ERR_VALUE, c->file, r->line, f->col, keys[k],
                                 "'%.*s' is too small to be represented (write 0)",
                                 f->len > 40 ? 40 : f->len, f->s);
    }
    return HEV_OK;
}

/* Checks the row's values and appends the sample in SI units (grade as the
** slope angle). */
static hev_status add_sample(cycle_reading *c, const hev_csv_reader *r, const double val[3],
                             hev_error *err)
{
    static const double speed_scale[] = {1.0, HEV_KMH_TO_MPS, HEV_MPH_TO_MPS};
    const growbuf *b = &c->b;
    const hev_csv_field *f = r->field;
    if (b->n > 0 && !(val[0] > b->t[b->n - 1]))
        return hev_error_set(err, HEV_ERR_VALUE, c->file, r->line, f[0].col, "time",
                             "time %g s is not after the previous row's %g s "
                             "(time must increase strictly)", val[0], b->t[b->n - 1]);
    if (val[1] < 0.0)
        return hev_error_set(err, HEV_ERR_VALUE, c->file, r->line, f[1].col, "speed",
                             "negative speed %g", val[1]);
    if (fabs(val[0]) > CYCLE_MAX_TIME_S)
        return hev_error_set(err, HEV_ERR_VALUE, c->file, r->line, f[0].col, "time",
                             "time %g s is beyond +-%g s", val[0], CYCLE_MAX_TIME_S);
    if (val[1] * speed_scale[c->lay.speed_unit] > CYCLE_MAX_SPEED_MPS)
        return hev_error_set(err, HEV_ERR_VALUE, c->file, r->line, f[1].col, "speed",
                             "speed %g is above %g m/s", val[1], CYCLE_MAX_SPEED_MPS);
    double theta = 0.0;
    if (c->lay.ncols == 3) {
        if (c->lay.grade_unit == GRADE_FRAC)
            theta = atan(val[2]);
        else if (c->lay.grade_unit == GRADE_PCT)
            theta = atan(val[2] / 100.0);
        else
            theta = val[2];
        if (!(fabs(theta) < 0.5 * HEV_PI))
            return hev_error_set(err, HEV_ERR_VALUE, c->file, r->line, f[2].col, "grade",
                                 "grade angle %g rad is not within (-pi/2, pi/2)", theta);
    }
    if (!grow_push(&c->b, val[0], val[1] * speed_scale[c->lay.speed_unit], theta))
        return hev_error_set(err, HEV_ERR_NOMEM, c->file, r->line, 0, NULL, "out of memory");
    return HEV_OK;
}

/* A data row: layout (at the first), columns, numbers, sample. */
static hev_status take_data_row(cycle_reading *c, const hev_csv_reader *r, int nf, int res0,
                                double x0, hev_error *err)
{
    hev_status st = c->have_layout ? HEV_OK : settle_layout(c, err);
    if (st == HEV_OK)
        st = check_columns(c, r, nf, err);
    double val[3] = {0.0, 0.0, 0.0};
    if (st == HEV_OK)
        st = row_numbers(c, r, val, res0, x0, err);
    if (st == HEV_OK)
        st = add_sample(c, r, val, err);
    return st;
}

/* The cycle from the samples (at least 2), named by the file's stem. */
static hev_status finish_cycle(const cycle_reading *c, int last_line, hev_cycle *out,
                               hev_error *err)
{
    if (c->b.n < 2)
        return hev_error_set(err, HEV_ERR_PARSE, c->file, last_line > 0 ? last_line : 1, 1,
                             NULL, "a cycle needs at least 2 data rows (found %d)", c->b.n);
    char stem[128];
    hev_status st = hev_cycle_from_arrays(c->b.n, c->b.t, c->b.v, c->b.g,
                                          stem_of(c->file, stem, sizeof stem), out, err);
    if (st == HEV_OK)
        snprintf(out->path, sizeof out->path, "%s", c->file);
    return st;
}

hev_status hev_cycle_parse(const char *file, const char *text, hev_cycle *out,
                           hev_error *err)
{
    if (!text || !out)
        return hev_error_set(err, HEV_ERR_ARG, file, 0, 0, NULL, "no text");
    if (!file)
        file = "";
    cycle_reading c = {.file = file, .lay = {0, SPEED_MPS, GRADE_NONE}};
    hev_csv_reader r;
    hev_csv_reader_init(&r, file, text, strlen(text), &cycle_dialect);
    hev_status st = HEV_OK;
    while (st == HEV_OK && hev_csv_next(&r, err)) {
        int nf = r.empty_col ? -r.empty_col : r.nfield;
        double x0 = 0.0;
        const int res0 = nf > 0 ? field_num(&r.field[0], &x0) : -1; /* -1: not read */
        int first_numeric = nf > 0 && res0 != 1;
        if (!first_numeric && c.b.n == 0)
            st = take_header_line(&c, &r, nf, err);
        else
            st = take_data_row(&c, &r, nf, res0, x0, err);
    }
    if (st == HEV_OK)
        st = r.status;
    if (st == HEV_OK)
        st = finish_cycle(&c, r.line, out, err);
    hev_csv_reader_free(&r);
    grow_free(&c.b);
    return st;
}

hev_status hev_cycle_read_file(const char *path, hev_cycle *out, hev_error *err)
{
    hev_csv_text txt;
    hev_status s = hev_csv_text_load_err(path, &txt, "cannot open", err);
    if (s != HEV_OK)
        return s;
    if (txt.read_errno)
        s = hev_error_set(err, HEV_ERR_IO, path, 0, 0, NULL, "read error");
    else if (memchr(txt.s, '\0', txt.len))
        s = hev_error_set(err, HEV_ERR_PARSE, path, 0, 0, NULL,
                          "binary file (NUL byte), not a cycle text file");
    else
        s = hev_cycle_parse(path, txt.s, out, err);
    hev_csv_text_free(&txt);
    return s;
}

/* ---- search path ---------------------------------------------------------- */

bool hev_cycle_search_dir(int i, char *out, size_t size)
{
    if (i < 0 || !out || size == 0)
        return false;
    const char *env = getenv(HEV_CYCLE_PATH_ENV);
    int k = 0;
    if (env && *env) {
        const char *p = env;
        while (*p) {
            const char *e = strchr(p, ':');
            size_t len = e ? (size_t)(e - p) : strlen(p);
            if (len > 0) {
                if (k == i) {
                    snprintf(out, size, "%.*s", (int)len, p);
                    return true;
                }
                ++k;
            }
            p += len + (e ? 1 : 0);
        }
    }
    /* then cycles/ of each data search directory (HEVSIM_DATA_PATH, the
    ** data directory: io.h) and the shared reference cycles when known */
    char data[1024];
    for (int j = 0; hev_data_search_dir(j, data, sizeof data); ++j)
        if (i == k++) {
            snprintf(out, size, "%s/cycles", data);
            return true;
        }
    const char *shared = hev_shared_dir();
    if (shared[0] && i == k) {
        snprintf(out, size, "%s/cycles", shared);
        return true;
    }
    return false;
}

static int readable_file(const char *p)
{
    struct stat sb;
    return stat(p, &sb) == 0 && S_ISREG(sb.st_mode) && access(p, R_OK) == 0;
}

static int has_cycle_ext(const char *name)
{
    size_t n = strlen(name);
    return n > 4 && (!strcmp(name + n - 4, ".csv") || !strcmp(name + n - 4, ".txt"));
}

hev_status hev_cycle_find(const char *name, char *out, size_t size, hev_error *err)
{
    if (!name || !*name || !out || size == 0)
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, "cycle", "no cycle name given");
    int with_ext = has_cycle_ext(name);
    static const char *const exts[] = {".csv", ".txt"};
    char dirs[1200] = "";
    size_t dn = 0;
    char dir[1024];
    for (int i = 0; hev_cycle_search_dir(i, dir, sizeof dir); ++i) {
        for (int e = 0; e < (with_ext ? 1 : 2); ++e) {
            snprintf(out, size, "%s/%s%s", dir, name, with_ext ? "" : exts[e]);
            if (readable_file(out))
                return HEV_OK;
        }
        int w = snprintf(dirs + dn, sizeof dirs - dn, "%s%s", dn ? ", " : "", dir);
        if (w > 0)
            dn += (size_t)w;
        if (dn >= sizeof dirs)
            dn = sizeof dirs - 1;
    }
    out[0] = '\0';
    const char *env = getenv(HEV_CYCLE_PATH_ENV);
    char looked[300];
    if (with_ext)
        snprintf(looked, sizeof looked, "%.120s", name);
    else
        snprintf(looked, sizeof looked, "%.120s.csv, %.120s.txt", name, name);
    /* Keep the directory list within the message, eliding the end if huge. */
    if (dn > 280) {
        memcpy(dirs + 277, "...", 4);
        dn = 280;
    }
    return hev_error_set(err, HEV_ERR_NOT_FOUND, NULL, 0, 0, "cycle",
                         "no cycle '%.120s': looked for %s in %s (%s); give a file path "
                         "or add its directory to %s. EPA schedules: %s",
                         name, looked, dirs,
                         env && *env ? "HEVSIM_CYCLE_PATH first, then built-in"
                                     : "HEVSIM_CYCLE_PATH unset; built-in",
                         HEV_CYCLE_PATH_ENV, HEV_EPA_SCHEDULES_URL);
}

/*
** A cycle argument: a path when it holds a '/' (read as it is: a pipe or a
** directory is refused by the reader, never waited on); a file name with an
** extension when the current directory has it (whatever it is, so that a
** pipe or directory there is reported rather than skipped); else a name
** looked up with hev_cycle_find, never in the current directory (a file
** there named like a cycle cannot shadow it).
*/
hev_status hev_cycle_load(const char *path_or_name, hev_cycle *out, hev_error *err)
{
    if (!path_or_name || !*path_or_name)
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, "cycle", "no cycle given");
    const char *dot = strrchr(path_or_name, '.');
    struct stat sb;
    if (strchr(path_or_name, '/') ||
        (dot && dot != path_or_name && stat(path_or_name, &sb) == 0))
        return hev_cycle_read_file(path_or_name, out, err);
    char path[1200];
    hev_status s = hev_cycle_find(path_or_name, path, sizeof path, err);
    if (s != HEV_OK)
        return s;
    return hev_cycle_read_file(path, out, err);
}

typedef struct list_entry {
    char *name;
    char *path;
} list_entry;

static int entry_cmp(const void *a, const void *b)
{
    return strcmp(((const list_entry *)a)->name, ((const list_entry *)b)->name);
}

int hev_cycle_list(hev_cycle_list_fn fn, void *ctx)
{
    list_entry *v = NULL;
    int n = 0, cap = 0, fail = 0;
    char dir[1024];
    for (int i = 0; !fail && hev_cycle_search_dir(i, dir, sizeof dir); ++i) {
        DIR *d = opendir(dir);
        if (!d)
            continue;
        struct dirent *de;
        while (!fail && (de = readdir(d)) != NULL) {
            if (de->d_name[0] == '.' || !has_cycle_ext(de->d_name))
                continue;
            char path[2100];
            snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
            if (!readable_file(path))
                continue;
            char stem[256];
            stem_of(de->d_name, stem, sizeof stem);
            int dup = 0;
            for (int k = 0; k < n && !dup; ++k)
                dup = !strcmp(v[k].name, stem);
            if (dup)
                continue;
            if (n == cap) {
                int nc = cap ? 2 * cap : 32;
                list_entry *nv = realloc(v, (size_t)nc * sizeof *nv);
                if (!nv) {
                    fail = 1;
                    break;
                }
                v = nv;
                cap = nc;
            }
            v[n].name = strdup(stem);
            v[n].path = strdup(path);
            if (!v[n].name || !v[n].path) {
                free(v[n].name);
                free(v[n].path);
                fail = 1;
                break;
            }
            ++n;
        }
        closedir(d);
    }
    if (!fail && n > 0) {
        qsort(v, (size_t)n, sizeof *v, entry_cmp);
        for (int k = 0; k < n; ++k)
            if (fn)
                fn(v[k].name, v[k].path, ctx);
    }
    for (int k = 0; k < n; ++k) {
        free(v[k].name);
        free(v[k].path);
    }
    free(v);
    return fail ? -1 : n;
}
