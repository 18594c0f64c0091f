/* suggest.c - the nearest known name to a misspelt one (see suggest.h). */
#include "hevsim/suggest.h"

#include <string.h>

/*
** Optimal string alignment distance by the textbook dynamic programme over
** three rows (the previous two and the current one), O(|a| |b|) time: the
** words are option names and keys, a few dozen bytes at most.
*/
int hev_edit_distance(const char *a, const char *b)
{
    const size_t la = strlen(a), lb = strlen(b);
    if (la > HEV_SUGGEST_MAX_LEN || lb > HEV_SUGGEST_MAX_LEN)
        return 1 << 20;
    int r0[HEV_SUGGEST_MAX_LEN + 1], r1[HEV_SUGGEST_MAX_LEN + 1], r2[HEV_SUGGEST_MAX_LEN + 1];
    int *pp = r0, *p = r1, *c = r2; /* rows i-2, i-1, i */
    for (size_t j = 0; j <= lb; ++j)
        p[j] = (int)j;
    for (size_t i = 1; i <= la; ++i) {
        c[0] = (int)i;
        for (size_t j = 1; j <= lb; ++j) {
            const int sub = p[j - 1] + (a[i - 1] != b[j - 1]);
            int d = p[j] + 1 < c[j - 1] + 1 ? p[j] + 1 : c[j - 1] + 1;
            d = sub < d ? sub : d;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
                pp[j - 2] + 1 < d)
                d = pp[j - 2] + 1; /* adjacent swap */
            c[j] = d;
        }
        int *t = pp;
        pp = p;
        p = c;
        c = t;
    }
    return p[lb];
}

const char *hev_suggest(const char *word, const char *const *names, size_t n)
{
    if (!word || !names)
        return NULL;
    const size_t len = strlen(word);
    int limit = len <= 4 ? 1 : len <= 8 ? 2 : 3;
    if (limit >= (int)len)
        limit = (int)len - 1;
    const char *best = NULL;
    int best_d = limit + 1;
    for (size_t i = 0; i < n; ++i) {
        if (!names[i] || !strcmp(names[i], word))
            continue;
        const int d = hev_edit_distance(word, names[i]);
        if (d < best_d) {
            best_d = d;
            best = names[i];
        }
    }
    return best;
}
