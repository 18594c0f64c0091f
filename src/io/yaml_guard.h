/*
** yaml_guard.h - private: checks YAML text before libfyaml sees it.
**
** libfyaml 0.7.12 loops forever on a directive line (`%...`) that holds a
** byte sequence which is not UTF-8 (`printf '%%\xff'` is a 2-byte
** reproducer; docs/reliability.md). The guard makes that input
** unreachable: the text must be UTF-8 throughout (no overlong forms, no
** surrogates, nothing above U+10FFFF), hold no NUL byte, and every line
** that starts with '%' (a YAML directive) must be a well-formed `%YAML 1.x`
** or `%TAG !handle! prefix`. An override value (--set) may hold no
** directive at all. Errors are located at the line and byte column of the
** offending byte.
*/
#ifndef HEVSIM_YAML_GUARD_H
#define HEVSIM_YAML_GUARD_H

#include <stdbool.h>
#include <stddef.h>

/* Where and what: line and byte column (1-based) and a message. */
typedef struct hev_yaml_flaw {
    int line, col;
    char what[160];
} hev_yaml_flaw;

/*
** Checks text[0, len). value: the text is one override value (no directive
** lines allowed). Returns true when the text may be given to libfyaml, else
** false with *flaw filled.
*/
bool hev_yaml_guard(const char *text, size_t len, bool value, hev_yaml_flaw *flaw);

/*
** Length of the valid UTF-8 sequence at s[0, n) (1 to 4), or 0 when the
** bytes there are not one (a stray continuation byte, an overlong form, a
** surrogate, a code point above U+10FFFF, a truncated sequence).
*/
int hev_utf8_len(const unsigned char *s, size_t n);

/* Copies s into buf for a message: printable ASCII and valid UTF-8 as they
** are, any other byte as \xNN; truncated to fit (size > 0). */
void hev_printable(const char *s, char *buf, size_t size);

#endif /* HEVSIM_YAML_GUARD_H */
