/* yaml_guard.c - YAML text checked before libfyaml parses it (see yaml_guard.h). */
#include "io/yaml_guard.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

int hev_utf8_len(const unsigned char *s, size_t n)
{
    if (n == 0)
        return 0;
    unsigned c = s[0];
    if (c < 0x80)
        return 1;
    int len;
    unsigned cp, min;
    if (c >= 0xC2 && c <= 0xDF) {
        len = 2, cp = c & 0x1Fu, min = 0x80;
    } else if (c >= 0xE0 && c <= 0xEF) {
        len = 3, cp = c & 0x0Fu, min = 0x800;
    } else if (c >= 0xF0 && c <= 0xF4) {
        len = 4, cp = c & 0x07u, min = 0x10000;
    } else {
        return 0; /* a continuation byte, C0/C1 (overlong) or F5..FF */
    }
    if (n < (size_t)len)
        return 0;
    for (int i = 1; i < len; ++i) {
        if ((s[i] & 0xC0u) != 0x80u)
            return 0;
        cp = (cp << 6) | (s[i] & 0x3Fu);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        return 0;
    return len;
}

/* The code point of a valid sequence of len bytes (hev_utf8_len). */
static unsigned utf8_cp(const unsigned char *s, int len)
{
    static const unsigned mask[5] = {0, 0x7F, 0x1F, 0x0F, 0x07};
    unsigned cp = s[0] & mask[len];
    for (int i = 1; i < len; ++i)
        cp = (cp << 6) | (s[i] & 0x3Fu);
    return cp;
}

/* YAML's c-printable (1.2, 5.1): tab, LF, CR, the printable ASCII, NEL and
** the rest of Unicode but the C1 controls, surrogates, U+FFFE and U+FFFF. */
static bool yaml_printable(unsigned cp)
{
    if (cp == 0x09 || cp == 0x0A || cp == 0x0D || cp == 0x85)
        return true;
    if (cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp < 0xA0))
        return false;
    return cp != 0xFFFE && cp != 0xFFFF;
}

static bool blank(char c)
{
    return c == ' ' || c == '\t';
}

/* p past the directive's arguments: blanks, then the line's end or a
** comment (a '#' after at least one blank). */
static bool rest_ok(const char *p, const char *e)
{
    const char *b = p;
    while (p < e && blank(*p))
        ++p;
    return p == e || (*p == '#' && p > b);
}

/* At least one blank, skipped; false when there is none. */
static bool skip_sep(const char **p, const char *e)
{
    if (*p >= e || !blank(**p))
        return false;
    while (*p < e && blank(**p))
        ++*p;
    return true;
}

static bool word_char(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '-';
}

/*
** The directive line [p, e) (p at its '%'; e before its LF and CRs) is
** `%YAML 1.<digits>` or `%TAG <handle> <prefix>`, with blanks and an
** optional comment after: the only directives YAML 1.2 defines.
*/
static bool directive_ok(const char *p, const char *e)
{
    ++p;
    if (e - p >= 4 && !memcmp(p, "YAML", 4)) {
        p += 4;
        if (!skip_sep(&p, e) || e - p < 3 || p[0] != '1' || p[1] != '.')
            return false;
        p += 2;
        const char *d = p;
        while (p < e && *p >= '0' && *p <= '9')
            ++p;
        return p > d && rest_ok(p, e);
    }
    if (e - p >= 3 && !memcmp(p, "TAG", 3)) {
        p += 3;
        if (!skip_sep(&p, e) || p >= e || *p != '!')
            return false;
        ++p; /* handle: !, !! or !word! */
        if (p < e && *p == '!') {
            ++p;
        } else if (p < e && word_char(*p)) {
            while (p < e && word_char(*p))
                ++p;
            if (p >= e || *p != '!')
                return false;
            ++p;
        }
        if (!skip_sep(&p, e))
            return false;
        const char *q = p; /* prefix: printable ASCII, no blank */
        while (p < e && *p > 0x20 && *p < 0x7F)
            ++p;
        return p > q && rest_ok(p, e);
    }
    return false;
}

static bool flaw_at(hev_yaml_flaw *f, int line, int col, const char *what)
{
    f->line = line;
    f->col = col;
    snprintf(f->what, sizeof f->what, "%s", what);
    return false;
}

/*
** Whether the 8 bytes at p are all printable ASCII (0x20..0x7E), as eight
** checks of the loop below would find: no byte with the high bit; then per
** byte b, (b | 0x80) - 0x20 = b + 0x60 has bit 7 set exactly when b >= 0x20,
** and b + 1 has it set exactly when b = 0x7F, neither borrowing nor carrying
** into the next byte.
*/
static bool ascii8(const unsigned char *p)
{
    uint64_t x;
    memcpy(&x, p, sizeof x);
    const uint64_t hi = 0x8080808080808080u;
    if (x & hi)
        return false;
    const uint64_t ge20 = ((x | hi) - 0x2020202020202020u) & hi;
    const uint64_t is7f = (x + 0x0101010101010101u) & hi;
    return ge20 == hi && is7f == 0;
}

/* The bytes of one line [s, e): each one UTF-8 and YAML-printable. */
static bool check_bytes(const unsigned char *s, const unsigned char *e, int line,
                        hev_yaml_flaw *flaw)
{
    for (const unsigned char *p = s; p < e;) {
        if (e - p >= 8 && ascii8(p)) {
            p += 8; /* eight printable ASCII bytes at once */
            continue;
        }
        if ((*p >= 0x20 && *p < 0x7F) || *p == '\t' || *p == '\r') {
            ++p; /* printable ASCII, tab, CR: valid and printable (the common case) */
            continue;
        }
        char what[160];
        int col = (int)(p - s) + 1;
        if (*p == 0)
            return flaw_at(flaw, line, col, "NUL byte: this is not a text file");
        int len = hev_utf8_len(p, (size_t)(e - p));
        if (len == 0) {
            snprintf(what, sizeof what, "byte 0x%02x is not valid UTF-8 (data files are UTF-8 text)",
                     *p);
            return flaw_at(flaw, line, col, what);
        }
        unsigned cp = utf8_cp(p, len);
        if (!yaml_printable(cp)) {
            snprintf(what, sizeof what, "control character U+%04X is not allowed in YAML text", cp);
            return flaw_at(flaw, line, col, what);
        }
        p += len;
    }
    return true;
}

bool hev_yaml_guard(const char *text, size_t len, bool value, hev_yaml_flaw *flaw)
{
    const unsigned char *s = (const unsigned char *)text, *end = s + len;
    int line = 1;
    for (const unsigned char *ls = s; ls < end; ++line) {
        const unsigned char *nl = memchr(ls, '\n', (size_t)(end - ls));
        const unsigned char *le = nl ? nl : end;
        if (!check_bytes(ls, le, line, flaw))
            return false;
        const unsigned char *p = ls;
        if (line == 1 && le - p >= 3 && p[0] == 0xEF && p[1] == 0xBB && p[2] == 0xBF)
            p += 3; /* a byte-order mark */
        if (p < le && *p == '%') {
            const unsigned char *de = le;
            while (de > p && de[-1] == '\r')
                --de;
            int col = (int)(p - ls) + 1;
            if (value)
                return flaw_at(flaw, line, col,
                               "a value cannot hold a YAML directive (a line starting with '%')");
            if (!directive_ok((const char *)p, (const char *)de))
                return flaw_at(flaw, line, col,
                               "a line starting with '%' is a YAML directive: only '%YAML 1.x' "
                               "and '%TAG !handle! prefix' are accepted (indent the line if "
                               "it is text)");
        }
        ls = nl ? nl + 1 : end;
    }
    return true;
}

void hev_printable(const char *s, char *buf, size_t size)
{
    size_t n = 0;
    const unsigned char *p = (const unsigned char *)s;
    size_t left = strlen(s);
    while (*p && n + 5 < size) {
        int len = hev_utf8_len(p, left);
        if (len == 1 && *p >= 0x20 && *p < 0x7F) {
            buf[n++] = (char)*p;
        } else if (len > 1 && n + (size_t)len < size - 1) {
            memcpy(buf + n, p, (size_t)len);
            n += (size_t)len;
        } else {
            n += (size_t)snprintf(buf + n, size - n, "\\x%02x", *p);
            len = 1;
        }
        p += len;
        left -= (size_t)len;
    }
    buf[n] = '\0';
}
