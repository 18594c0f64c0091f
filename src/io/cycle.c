/* cycle.c - drive cycles: readers, search path, resampling, statistics,
** EPA speed tolerance (see cycle.h, docs/cycles.md). */
#define _POSIX_C_SOURCE 200809L
#include "hevsim/cycle.h"

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hevsim/io.h"
#include "hevsim/units.h"

void hev_cycle_free(hev_cycle *c)
{
    if (!c)
        return;
    free(c->t);
    free(c->v);
    free(c->grade);
    memset(c, 0, sizeof *c);
}

static hev_status cycle_alloc(hev_cycle *c, int n)
{
    memset(c, 0, sizeof *c);
    c->t = malloc((size_t)n * sizeof *c->t);
    c->v = malloc((size_t)n * sizeof *c->v);
    c->grade = calloc((size_t)n, sizeof *c->grade);
    if (!c->t || !c->v || !c->grade) {
        hev_cycle_free(c);
        return HEV_ERR_NOMEM;
    }
    c->n = n;
    return HEV_OK;
}

hev_status hev_cycle_from_arrays(int n, const double *t, const double *v,
                                 const double *grade, const char *name,
                                 hev_cycle *out, hev_error *err)
{
    if (!out || !t || !v || n < 2)
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, NULL,
                             "a cycle needs at least 2 samples");
    for (int i = 0; i < n; ++i) {
        char key[32];
        if (!isfinite(t[i]) || (i > 0 && !(t[i] > t[i - 1]))) {
            snprintf(key, sizeof key, "t[%d]", i);
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key,
                                 "time must be finite and strictly increasing");
        }
        if (!isfinite(v[i]) || v[i] < 0.0) {
            snprintf(key, sizeof key, "v[%d]", i);
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key,
                                 "speed must be finite and >= 0");
        }
        if (grade && (!isfinite(grade[i]) || fabs(grade[i]) >= 0.5 * HEV_PI)) {
            snprintf(key, sizeof key, "grade[%d]", i);
            return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, key,
                                 "grade angle must be finite and within (-pi/2, pi/2) rad");
        }
    }
    hev_cycle tmp;
    if (cycle_alloc(&tmp, n) != HEV_OK)
        return hev_error_set(err, HEV_ERR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    memcpy(tmp.t, t, (size_t)n * sizeof *t);
    memcpy(tmp.v, v, (size_t)n * sizeof *v);
    if (grade)
        memcpy(tmp.grade, grade, (size_t)n * sizeof *grade);
    snprintf(tmp.name, sizeof tmp.name, "%s", name ? name : "");
    *out = tmp;
    return HEV_OK;
}

/* ---- parsing ------------------------------------------------------------ */

enum { SPEED_MPS, SPEED_KMH, SPEED_MPH };
enum { GRADE_NONE, GRADE_FRAC, GRADE_PCT, GRADE_RAD };

typedef struct field {
    const char *s;
    int len;
    int col; /* 1-based */
} field;

#define MAX_FIELDS 8

/*
** Splits a line into fields separated by a comma (with optional blanks
** around it) or by runs of blanks (space/tab). Returns the number of fields,
** or -(column) of an empty field between separators.
*/
static int split_fields(const char *line, int len, field *f, int max)
{
    int n = 0, i = 0;
    int expect = 1; /* a field is required before the next comma */
    while (i < len) {
        char ch = line[i];
        if (ch == ' ' || ch == '\t') {
            ++i;
            continue;
        }
        if (ch == ',') {
            if (expect)
                return -(i + 1);
            expect = 1;
            ++i;
            continue;
        }
        int start = i;
        while (i < len && line[i] != ',' && line[i] != ' ' && line[i] != '\t')
            ++i;
        if (n < max) {
            f[n].s = line + start;
            f[n].len = i - start;
            f[n].col = start + 1;
        }
        ++n;
        expect = 0;
    }
    return n;
}

/* Parses a field as a number: 0 ok, 1 not a number, 2 not finite. */
static int field_num(const field *f, double *out)
{
    char buf[80];
    if (f->len <= 0 || f->len >= (int)sizeof buf)
        return 1;
    memcpy(buf, f->s, (size_t)f->len);
    buf[f->len] = '\0';
    char *end = NULL;
    errno = 0;
    double x = strtod(buf, &end);
    if (end == buf || *end != '\0')
        return 1;
    if (!isfinite(x))
        return 2;
    *out = x;
    return 0;
}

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

/* Named CSV header: every token a known column name. Returns 1 if it is one. */
static int header_named(const char *line, int len, layout *lay)
{
    field f[MAX_FIELDS];
    int n = split_fields(line, len, f, MAX_FIELDS);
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

hev_status hev_cycle_parse(const char *file, const char *text, hev_cycle *out,
                           hev_error *err)
{
    if (!text || !out)
        return hev_error_set(err, HEV_ERR_ARG, file, 0, 0, NULL, "no text");
    if (!file)
        file = "";
    static const double speed_scale[] = {1.0, HEV_KMH_TO_MPS, HEV_MPH_TO_MPS};
    layout lay = {0, SPEED_MPS, GRADE_NONE};
    int headers = 0, have_layout = 0, last_header_line = 0;
    const char *hdr = NULL;
    int hdr_len = 0;
    growbuf b = {0};
    hev_status st = HEV_OK;
    int line_no = 0;
    const char *p = text;
    while (*p) {
        const char *eol = strchr(p, '\n');
        int len = eol ? (int)(eol - p) : (int)strlen(p);
        const char *line = p;
        p = eol ? eol + 1 : p + len;
        ++line_no;
        while (len > 0 && (line[len - 1] == '\r' || line[len - 1] == ' ' ||
                           line[len - 1] == '\t'))
            --len;
        int lead = 0;
        while (lead < len && (line[lead] == ' ' || line[lead] == '\t'))
            ++lead;
        if (lead == len || line[lead] == '#')
            continue;
        if (line_no == 1 && len >= 3 && (unsigned char)line[0] == 0xEF &&
            (unsigned char)line[1] == 0xBB && (unsigned char)line[2] == 0xBF) {
            line += 3; /* UTF-8 byte-order mark */
            len -= 3;
        }
        field f[MAX_FIELDS];
        int nf = split_fields(line, len, f, MAX_FIELDS);
        double x0;
        int first_numeric = nf > 0 && field_num(&f[0], &x0) != 1;
        if (!first_numeric && b.n == 0) {
            /* A header line (title or column names) before the data. */
            if (++headers > MAX_HEADER_LINES) {
                st = hev_error_set(err, HEV_ERR_PARSE, file, line_no, 1, NULL,
                                   "more than %d header lines before the first data row",
                                   MAX_HEADER_LINES);
                goto fail;
            }
            hdr = line;
            hdr_len = len;
            last_header_line = line_no;
            continue;
        }
        if (!have_layout) {
            if (hdr) {
                if (!header_named(hdr, hdr_len, &lay) && !header_epa(hdr, hdr_len, &lay)) {
                    st = hev_error_set(err, HEV_ERR_PARSE, file, last_header_line, 1, NULL,
                                       "cannot tell the columns from the header line "
                                       "'%.*s' (expected time_s,speed_mps[,grade] with "
                                       "speed_kmh/speed_mph allowed, or an EPA header "
                                       "such as 'seconds<TAB>mph')",
                                       hdr_len > 120 ? 120 : hdr_len, hdr);
                    goto fail;
                }
            } else {
                lay.ncols = 0; /* time_s,speed_mps[,grade] from the first row */
            }
            have_layout = 1;
        }
        if (nf < 0) {
            st = hev_error_set(err, HEV_ERR_PARSE, file, line_no, -nf, NULL,
                               "empty field");
            goto fail;
        }
        if (lay.ncols == 0) {
            if (nf == 3)
                lay.grade_unit = GRADE_FRAC;
            lay.ncols = nf >= 3 ? 3 : 2;
        }
        if (nf < 2) {
            st = hev_error_set(err, HEV_ERR_PARSE, file, line_no, len + 1, "speed",
                               "missing speed column (a row is: time, speed%s)",
                               lay.ncols == 3 ? ", grade" : "");
            goto fail;
        }
        if (nf < lay.ncols) {
            st = hev_error_set(err, HEV_ERR_PARSE, file, line_no, len + 1, "grade",
                               "missing grade column");
            goto fail;
        }
        if (nf > lay.ncols) {
            st = hev_error_set(err, HEV_ERR_PARSE, file, line_no, f[lay.ncols].col, NULL,
                               "unexpected extra column (expected %d columns)", lay.ncols);
            goto fail;
        }
        static const char *const keys[] = {"time", "speed", "grade"};
        double val[3] = {0.0, 0.0, 0.0};
        for (int k = 0; k < nf; ++k) {
            int r = field_num(&f[k], &val[k]);
            if (r == 1) {
                st = hev_error_set(err, HEV_ERR_PARSE, file, line_no, f[k].col, keys[k],
                                   "'%.*s' is not a number", f[k].len > 40 ? 40 : f[k].len,
                                   f[k].s);
                goto fail;
            }
            if (r == 2) {
                st = hev_error_set(err, HEV_ERR_VALUE, file, line_no, f[k].col, keys[k],
                                   "'%.*s' is not a finite number", f[k].len > 40 ? 40 : f[k].len,
                                   f[k].s);
                goto fail;
            }
        }
        if (b.n > 0 && !(val[0] > b.t[b.n - 1])) {
            st = hev_error_set(err, HEV_ERR_VALUE, file, line_no, f[0].col, "time",
                               "time %g s is not after the previous row's %g s "
                               "(time must increase strictly)", val[0], b.t[b.n - 1]);
            goto fail;
        }
        if (val[1] < 0.0) {
            st = hev_error_set(err, HEV_ERR_VALUE, file, line_no, f[1].col, "speed",
                               "negative speed %g", val[1]);
            goto fail;
        }
        double theta = 0.0;
        if (lay.ncols == 3) {
            if (lay.grade_unit == GRADE_FRAC)
                theta = atan(val[2]);
            else if (lay.grade_unit == GRADE_PCT)
                theta = atan(val[2] / 100.0);
            else
                theta = val[2];
            if (!(fabs(theta) < 0.5 * HEV_PI)) {
                st = hev_error_set(err, HEV_ERR_VALUE, file, line_no, f[2].col, "grade",
                                   "grade angle %g rad is not within (-pi/2, pi/2)", theta);
                goto fail;
            }
        }
        if (!grow_push(&b, val[0], val[1] * speed_scale[lay.speed_unit], theta)) {
            st = hev_error_set(err, HEV_ERR_NOMEM, file, line_no, 0, NULL, "out of memory");
            goto fail;
        }
    }
    if (b.n < 2) {
        st = hev_error_set(err, HEV_ERR_PARSE, file, line_no > 0 ? line_no : 1, 1, NULL,
                           "a cycle needs at least 2 data rows (found %d)", b.n);
        goto fail;
    }
    {
        char stem[128];
        st = hev_cycle_from_arrays(b.n, b.t, b.v, b.g, stem_of(file, stem, sizeof stem),
                                   out, err);
        if (st == HEV_OK)
            snprintf(out->path, sizeof out->path, "%s", file);
    }
fail:
    grow_free(&b);
    return st;
}

hev_status hev_cycle_read_file(const char *path, hev_cycle *out, hev_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return hev_error_set(err, HEV_ERR_IO, path, 0, 0, NULL, "cannot open: %s",
                             strerror(errno));
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    size_t got;
    while (buf && (got = fread(buf + n, 1, cap - n - 1, f)) > 0) {
        n += got;
        if (n + 1 >= cap) {
            char *nb = realloc(buf, cap * 2);
            if (!nb) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = nb;
            cap *= 2;
        }
    }
    int bad = ferror(f);
    fclose(f);
    if (!buf)
        return hev_error_set(err, HEV_ERR_NOMEM, path, 0, 0, NULL, "out of memory");
    if (bad) {
        free(buf);
        return hev_error_set(err, HEV_ERR_IO, path, 0, 0, NULL, "read error");
    }
    buf[n] = '\0';
    if (memchr(buf, '\0', n)) {
        free(buf);
        return hev_error_set(err, HEV_ERR_PARSE, path, 0, 0, NULL,
                             "binary file (NUL byte), not a cycle text file");
    }
    hev_status s = hev_cycle_parse(path, buf, out, err);
    free(buf);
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
    if (i == k) {
        snprintf(out, size, "%s/cycles", HEV_DATA_DIR);
        return true;
    }
    if (i == k + 1) {
        snprintf(out, size, "%s/cycles", hev_shared_dir());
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

hev_status hev_cycle_load(const char *path_or_name, hev_cycle *out, hev_error *err)
{
    if (!path_or_name || !*path_or_name)
        return hev_error_set(err, HEV_ERR_ARG, NULL, 0, 0, "cycle", "no cycle given");
    if (readable_file(path_or_name) || strchr(path_or_name, '/'))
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

/* ---- resampling, interpolation ------------------------------------------ */

/* Index j with t[j] <= x < t[j+1] (clamped to [0, n-2]). */
static int seg_index(const hev_cycle *c, double x)
{
    int lo = 0, hi = c->n - 1;
    if (x <= c->t[0])
        return 0;
    if (x >= c->t[hi])
        return hi - 1;
    while (hi - lo > 1) {
        int mid = lo + (hi - lo) / 2;
        if (c->t[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

static double interp(const hev_cycle *c, const double *y, double x)
{
    if (c->n < 1)
        return 0.0;
    if (c->n == 1 || x <= c->t[0])
        return y[0];
    if (x >= c->t[c->n - 1])
        return y[c->n - 1];
    int j = seg_index(c, x);
    double f = (x - c->t[j]) / (c->t[j + 1] - c->t[j]);
    return y[j] + f * (y[j + 1] - y[j]);
}

double hev_cycle_speed_at(const hev_cycle *c, double t)
{
    return interp(c, c->v, t);
}

double hev_cycle_grade_at(const hev_cycle *c, double t)
{
    return interp(c, c->grade, t);
}

hev_status hev_cycle_resample(const hev_cycle *in, double dt, hev_cycle *out)
{
    if (!in || !out || in == out || in->n < 2 || !(dt > 0.0) || !isfinite(dt))
        return HEV_ERR_ARG;
    double t0 = in->t[0], span = in->t[in->n - 1] - t0;
    double kmax = floor(span / dt + 1e-9);
    if (kmax < 1.0 || kmax > 1e8)
        return HEV_ERR_ARG;
    int n = (int)kmax + 1;
    hev_cycle r;
    if (cycle_alloc(&r, n) != HEV_OK)
        return HEV_ERR_NOMEM;
    int j = 0;
    for (int k = 0; k < n; ++k) {
        double t = t0 + (double)k * dt;
        if (k == n - 1 && t > in->t[in->n - 1])
            t = in->t[in->n - 1]; /* round-off guard */
        while (j < in->n - 2 && in->t[j + 1] <= t)
            ++j;
        double f = (t - in->t[j]) / (in->t[j + 1] - in->t[j]);
        if (f < 0.0)
            f = 0.0;
        if (f > 1.0)
            f = 1.0;
        r.t[k] = t;
        r.v[k] = in->v[j] + f * (in->v[j + 1] - in->v[j]);
        r.grade[k] = in->grade[j] + f * (in->grade[j + 1] - in->grade[j]);
        if (r.v[k] < 0.0)
            r.v[k] = 0.0;
    }
    snprintf(r.name, sizeof r.name, "%s", in->name);
    snprintf(r.path, sizeof r.path, "%s", in->path);
    *out = r;
    return HEV_OK;
}

/* ---- statistics ----------------------------------------------------------- */

hev_status hev_cycle_stats(const hev_cycle *c, hev_cycle_summary *s)
{
    if (!c || !s || c->n < 2)
        return HEV_ERR_ARG;
    memset(s, 0, sizeof *s);
    s->points = c->n;
    s->duration_s = c->t[c->n - 1] - c->t[0];
    int idle = 0;
    double amax = -INFINITY, amin = INFINITY, vmax = 0.0, dist = 0.0;
    for (int i = 0; i < c->n; ++i) {
        if (c->v[i] == 0.0)
            ++idle;
        if (c->v[i] > vmax)
            vmax = c->v[i];
        if (i + 1 < c->n) {
            double h = c->t[i + 1] - c->t[i];
            dist += 0.5 * (c->v[i] + c->v[i + 1]) * h;
            double a = (c->v[i + 1] - c->v[i]) / h;
            if (a > amax)
                amax = a;
            if (a < amin)
                amin = a;
        }
    }
    s->distance_m = dist;
    s->max_speed_mps = vmax;
    s->avg_speed_mps = s->duration_s > 0.0 ? dist / s->duration_s : 0.0;
    s->idle_fraction = (double)idle / (double)c->n;
    s->max_accel_mps2 = amax;
    s->max_decel_mps2 = amin;
    return HEV_OK;
}

/* ---- EPA speed tolerance ------------------------------------------------ */

void hev_cycle_epa_band(const hev_cycle *c, double t, double *lower, double *upper)
{
    double a = t - HEV_EPA_TIME_TOL_S, b = t + HEV_EPA_TIME_TOL_S;
    double t0 = c->t[0], t1 = c->t[c->n - 1];
    if (a < t0)
        a = t0;
    if (b > t1)
        b = t1;
    if (a > b) /* t entirely outside the trace: use the nearest end */
        a = b = (t < t0 ? t0 : t1);
    double va = hev_cycle_speed_at(c, a), vb = hev_cycle_speed_at(c, b);
    double lo = va < vb ? va : vb, hi = va > vb ? va : vb;
    for (int i = seg_index(c, a); i < c->n && c->t[i] <= b; ++i) {
        if (c->t[i] < a)
            continue;
        if (c->v[i] < lo)
            lo = c->v[i];
        if (c->v[i] > hi)
            hi = c->v[i];
    }
    if (lower)
        *lower = lo - HEV_EPA_SPEED_TOL_MPS;
    if (upper)
        *upper = hi + HEV_EPA_SPEED_TOL_MPS;
}

/* Exact integral of the piecewise-linear trace speed over [a, b], m. */
static double trace_integral(const hev_cycle *c, double a, double b)
{
    if (!(b > a))
        return 0.0;
    double s = 0.0;
    /* parts outside the trace's span: constant end values */
    if (a < c->t[0]) {
        double e = b < c->t[0] ? b : c->t[0];
        s += c->v[0] * (e - a);
        a = e;
    }
    if (b > c->t[c->n - 1]) {
        double e = a > c->t[c->n - 1] ? a : c->t[c->n - 1];
        s += c->v[c->n - 1] * (b - e);
        b = e;
    }
    if (!(b > a))
        return s;
    for (int j = seg_index(c, a); j < c->n - 1 && c->t[j] < b; ++j) {
        double x0 = c->t[j] > a ? c->t[j] : a;
        double x1 = c->t[j + 1] < b ? c->t[j + 1] : b;
        if (x1 > x0)
            s += 0.5 * (interp(c, c->v, x0) + interp(c, c->v, x1)) * (x1 - x0);
    }
    return s;
}

hev_status hev_cycle_trace_check(const hev_cycle *trace, const double *t,
                                 const double *v, int n, hev_trace_check *out)
{
    if (!trace || trace->n < 2 || !t || !v || n < 1 || !out)
        return HEV_ERR_ARG;
    memset(out, 0, sizeof *out);
    out->points = n;
    double run_start = 0.0, dist = 0.0;
    int in_run = 0;
    for (int i = 0; i < n; ++i) {
        if (!isfinite(v[i]) || !isfinite(t[i]))
            return HEV_ERR_NUMERIC;
        double lo, hi;
        hev_cycle_epa_band(trace, t[i], &lo, &hi);
        double spacing = i + 1 < n ? t[i + 1] - t[i] : (i > 0 ? t[i] - t[i - 1] : 0.0);
        int miss = v[i] < lo || v[i] > hi;
        if (miss) {
            out->misses++;
            if (!in_run) {
                in_run = 1;
                run_start = t[i];
            }
            double len = t[i] - run_start + spacing;
            if (len > out->longest_miss_s)
                out->longest_miss_s = len;
        } else {
            in_run = 0;
        }
        if (lo - v[i] > out->max_shortfall_mps)
            out->max_shortfall_mps = lo - v[i];
        if (v[i] - hi > out->max_excess_mps)
            out->max_excess_mps = v[i] - hi;
        if (i + 1 < n)
            dist += 0.5 * (v[i] + v[i + 1]) * (t[i + 1] - t[i]);
    }
    out->distance_actual_m = dist;
    out->distance_trace_m = trace_integral(trace, t[0], t[n - 1]);
    out->distance_error_m = out->distance_actual_m - out->distance_trace_m;
    out->distance_error_rel =
        out->distance_trace_m > 0.0 ? out->distance_error_m / out->distance_trace_m : 0.0;
    return HEV_OK;
}
