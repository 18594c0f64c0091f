/*
** plot_draw.c - what every hevsim figure shares (plot.h): the file (driver
** by the name's ending, a temporary name renamed into place), the colours,
** escaped text that fits its room, titles and legend rows placed in page
** coordinates. PLplot's C API only; the command line alone links it.
*/
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <plplot.h>

#include "cli.h"
#include "plot.h"

#if defined(__SANITIZE_ADDRESS__)
/*
** LeakSanitizer: PLplot's cairo drivers keep fontconfig's font cache and
** libltdl's handle of the loaded driver until the process ends (caches of
** those libraries, not hevsim allocations); the svg path leaks nothing.
*/
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:libfontconfig.so\nleak:libltdl.so\n";
}
const char *__lsan_default_options(void);
const char *__lsan_default_options(void)
{
    return "print_suppressions=0";
}
#endif

const char *const plot_fig_exts[] = {".svg", ".png", ".pdf", NULL};

/* Background, axes, grid, then the series: Okabe & Ito's colour-blind safe
** set (https://jfly.uni-koeln.de/color/, the RGB values only). */
static const PLINT cmap_r[] = {255, 0, 215, 230, 0, 213, 0, 204, 86, 120, 240, 238};
static const PLINT cmap_g[] = {255, 0, 215, 159, 114, 94, 158, 121, 180, 120, 228, 238};
static const PLINT cmap_b[] = {255, 0, 215, 0, 178, 0, 115, 167, 233, 120, 66, 238};
#define N_CMAP ((PLINT)(sizeof cmap_r / sizeof cmap_r[0]))

int plot_series_colour(int k)
{
    return PLOT_C_SERIES + (k % PLOT_N_SERIES_COLOURS);
}

const char *plot_device_for(const char *path)
{
    size_t n = strlen(path);
    if (n <= 4)
        return NULL;
    char ext[5];
    for (int i = 0; i < 4; ++i) {
        char ch = path[n - 4 + (size_t)i];
        ext[i] = (char)(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
    }
    ext[4] = '\0';
    if (!strcmp(ext, ".svg"))
        return "svg";
    if (!strcmp(ext, ".png"))
        return "pngcairo";
    if (!strcmp(ext, ".pdf"))
        return "pdfcairo";
    return NULL;
}

static bool have_device(const char *dev)
{
    enum { NDEV = 128 };
    const char *menu[NDEV], *names[NDEV];
    const char **pm = menu, **pn = names;
    int n = NDEV;
    plgDevs(&pm, &pn, &n);
    for (int i = 0; i < n; ++i)
        if (names[i] && !strcmp(names[i], dev))
            return true;
    return false;
}

/* Reference page of the stacked panels (cmd_plot.c): 1000 x 1120. */
double plot_char_scale(int w, int h)
{
    return 0.72 * (1000.0 + 1120.0) / ((double)w + (double)h);
}

int plot_page_begin(plot_page *pg, const char *out, const char *dest, int w, int h)
{
    pg->out = out;
    pg->dest = dest ? dest : out;
    const char *dev = plot_device_for(out);
    if (!dev)
        return cli_usage_error("plot: '%s': give a .svg, .png or .pdf file name", out);
    if (!have_device(dev)) {
        fprintf(stderr, "%s: PLplot has no '%s' output driver here%s\n", out, dev,
                strcmp(dev, "svg") ? " (install plplot-driver-cairo, or write .svg)" : "");
        return CLI_EXIT_FAIL;
    }
    snprintf(pg->tmp, sizeof pg->tmp, "%s.tmp.%ld", pg->dest, (long)getpid());
    /* PLplot retries and then exits the process when it cannot open its file:
    ** find out first */
    FILE *probe = fopen(pg->tmp, "wb");
    if (!probe) {
        fprintf(stderr, "%s: cannot write: %s\n", out, strerror(errno));
        return CLI_EXIT_INPUT;
    }
    fclose(probe);
    plsdev(dev);
    plsfnam(pg->tmp);
    plspage(0.0, 0.0, w, h, 0, 0);
    plscmap0(cmap_r, cmap_g, cmap_b, N_CMAP);
    plinit();
    pladv(0);
    plsxax(7, 0); /* plain tick numbers up to 7 digits, no "x10^3" beside the label */
    plsyax(7, 0);
    return CLI_EXIT_OK;
}

int plot_page_end(plot_page *pg)
{
    plend();
    struct stat st;
    errno = 0;
    if (stat(pg->tmp, &st) != 0 || st.st_size == 0 || rename(pg->tmp, pg->dest) != 0) {
        int e = errno;
        remove(pg->tmp);
        fprintf(stderr, "%s: PLplot wrote no figure (%s)\n", pg->out, e ? strerror(e) : "empty");
        return CLI_EXIT_FAIL;
    }
    return CLI_EXIT_OK;
}

void plot_text(char *dst, size_t size, const char *s)
{
    size_t n = 0;
    for (; *s && n + 2 < size; ++s) {
        if (*s == '#')
            dst[n++] = '#';
        dst[n++] = *s;
    }
    dst[n] = '\0';
}

/* The page in mm (the one subpage), for text lengths in page units. */
static void page_mm(double *w, double *h)
{
    PLFLT x0, x1, y0, y1;
    plgspa(&x0, &x1, &y0, &y1);
    *w = x1 - x0;
    *h = y1 - y0;
}

/* The whole page as world coordinates 0..1, for text and keys placed on it. */
static void on_page(void)
{
    plvpor(0.0, 1.0, 0.0, 1.0);
    plwind(0.0, 1.0, 0.0, 1.0);
}

/*
** Length of text (escaped) at scale ch, in page units: PLplot's C API has
** no public measure of a string, so it is estimated from the letters'
** height, 0.72 of it per character (code point) of the sans-serif fonts
** the svg and cairo drivers use, a little more than their mean advance so
** that an estimate errs on the long side.
*/
static double text_len(const char *esc, double ch)
{
    double w, h;
    page_mm(&w, &h);
    plschr(0.0, ch);
    PLFLT def, cur;
    plgchr(&def, &cur);
    int n = 0;
    for (const unsigned char *p = (const unsigned char *)esc; *p; ++p)
        n += (*p & 0xC0) != 0x80; /* count UTF-8 lead bytes */
    return w > 0.0 ? 0.72 * cur * n / w : 0.0;
}

void plot_page_text(double x, double y, double just, double ch, double w, const char *text)
{
    char esc[1024];
    plot_text(esc, sizeof esc, text);
    on_page();
    double c = ch;
    double len = text_len(esc, c);
    if (len > w && len > 0.0)
        c *= w / len;
    plschr(0.0, c);
    plptex(x, y, 1.0, 0.0, just, esc);
    plschr(0.0, ch);
}

void plot_titles(const plot_area *a, double top, const char *title, const char *sub)
{
    double pw, ph;
    page_mm(&pw, &ph);
    /* a line of letters of scale ch in page units: PLplot's default height
    ** is in mm (plgchr), scaled */
    PLFLT def, cur;
    plschr(0.0, a->ch);
    plgchr(&def, &cur);
    plcol0(PLOT_C_AXES);
    const double line = ph > 0.0 ? 1.6 * cur / ph : 0.02;
    const double w = a->x1 - a->x0;
    bool two = sub && sub[0];
    if (title && title[0])
        plot_page_text(a->x0, top + (two ? 1.9 : 0.8) * line, 0.0, 1.25 * a->ch, w, title);
    if (two)
        plot_page_text(a->x0, top + 0.7 * line, 0.0, 0.9 * a->ch, w, sub);
    plschr(0.0, a->ch);
}

/* One key at (x, y) in page units: its line or symbol, then its text. */
static double draw_key(const plot_key *k, const char *esc, double x, double y, double sw,
                       double ch, double th)
{
    plcol0(k->colour);
    double ym = y + 0.05 * th; /* plptex centres its letters on y */
    if (k->width > 0.0) {
        PLFLT xs[2] = {x, x + sw}, ys[2] = {ym, ym};
        plwidth(k->width);
        plline(2, xs, ys);
        plwidth(1.0);
    }
    if (k->symbol >= 0) {
        PLFLT xs[1] = {x + 0.5 * sw}, ys[1] = {ym};
        plssym(0.0, 1.3 * ch);
        plpoin(1, xs, ys, k->symbol);
    }
    plschr(0.0, ch);
    plptex(x + 1.2 * sw, y, 1.0, 0.0, 0.0, esc);
    return x + 1.2 * sw + text_len(esc, ch);
}

void plot_legend_row(const plot_key *k, int n, double x0, double x1, double y, double ch)
{
    char esc[8][160];
    if (n > 8)
        n = 8;
    for (int i = 0; i < n; ++i)
        plot_text(esc[i], sizeof esc[i], k[i].text);
    on_page();
    double pw, ph;
    page_mm(&pw, &ph);
    double c = ch;
    for (int pass = 0; pass < 8; ++pass) { /* shrink until the row fits */
        PLFLT def, cur;
        plschr(0.0, c);
        plgchr(&def, &cur);
        double th = ph > 0.0 ? cur / ph : 0.01, sw = pw > 0.0 ? 4.0 * cur / pw : 0.02;
        /* text_len is an average letter's width: the row is laid out with
        ** room for wider ones, so its end stays inside x1 */
        double total = 0.0;
        for (int i = 0; i < n; ++i)
            total += 1.2 * sw + 1.15 * text_len(esc[i], c) + (i ? 1.2 * sw : 0.0);
        if (total <= x1 - x0 || pass == 7) {
            double x = x1 - total;
            if (x < x0)
                x = x0;
            /* the letters are centred on their y: half a letter up clears
            ** the frame below the row */
            for (int i = 0; i < n; ++i)
                x = draw_key(&k[i], esc[i], x, y + 0.5 * th, sw, c, th) + 1.2 * sw;
            break;
        }
        c *= 0.9 * (x1 - x0) / total;
    }
    plcol0(PLOT_C_AXES);
    plschr(0.0, ch);
}
