#define _POSIX_C_SOURCE 200809L
/*
** study_design.c - the variables and designs of a study (study.h): the
** --set lists, the --range intervals, the full-factorial grid, Latin
** hypercube and random samples, and the small counter-based generator they
** draw from, written for hevsim:
**   - splitmix64's output function (G. Steele, D. Lea, C. Flood, "Fast
**     splittable pseudorandom number generators", OOPSLA 2014; constants as
**     published by S. Vigna, https://prng.di.unimi.it/splitmix64.c - only the
**     three constants and the shift amounts are taken) hashes (seed, key,
**     point) into 64 bits, so every number is a function of its indices:
**     any rank or thread draws the same value for the same point, with no
**     state and no memory per point;
**   - the Latin hypercube's per-key permutation of the N bins is a keyed
**     4-round Feistel network on the smallest even number of bits that
**     holds N, walked until it lands below N (a bijection of 0..N-1; the
**     textbook cycle-walking construction, Black and Rogaway, "Ciphers with
**     arbitrary finite domains", CT-RSA 2002).
*/
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study.h"

void study_init(study *st)
{
    memset(st, 0, sizeof *st);
    st->dt = -1.0;
    st->seed = 1;
    hev_vehicle_cache(true); /* the variants' loads share the unchanged component files */
}

void study_free(study *st)
{
    for (int c = 0; c < st->n_cycles; ++c)
        hev_cycle_free(&st->cycle[c]);
    for (int i = 0; i < st->n_buffers; ++i)
        free(st->buffers[i]);
    st->n_buffers = 0;
    hev_vehicle_cache(false);
}

/*
** Splits a comma-separated list in place into items[] (at most max).
** Returns the count, -1 for too many, 0 when an item is empty ("a,,b",
** "a,", "" itself): every value given is meant, none is dropped.
*/
static int split_list(char *text, char **items, int max)
{
    int n = 0;
    for (char *p = text;; ++n) {
        char *comma = strchr(p, ',');
        if (comma)
            *comma = '\0';
        if (!*p)
            return 0;
        if (n == max)
            return -1;
        items[n] = p;
        if (!comma)
            return n + 1;
        p = comma + 1;
    }
}

static char *keep(study *st, const char *text)
{
    if (st->n_buffers == (int)(sizeof st->buffers / sizeof st->buffers[0]))
        return NULL;
    char *s = strdup(text);
    if (s)
        st->buffers[st->n_buffers++] = s;
    return s;
}

int study_add_list(study *st, const char *cmd, const char *opt, const char *value)
{
    const bool cyc = !strcmp(opt, "cycle");
    if (cyc ? st->n_cycles : st->n_ems)
        return cli_usage_error("%s: give --%s once, with a comma-separated list", cmd, opt);
    char *t = keep(st, value);
    if (!t)
        return cli_nomem(cmd, opt);
    int n = split_list(t, cyc ? st->cycle_name : st->ems, STUDY_MAX_LIST);
    if (n == 0)
        return cli_usage_error("%s: --%s '%s': an empty name in the list", cmd, opt, value);
    if (n < 0)
        return cli_usage_error("%s: --%s: 1 to %d comma-separated names", cmd, opt,
                               STUDY_MAX_LIST);
    *(cyc ? &st->n_cycles : &st->n_ems) = n;
    return CLI_EXIT_OK;
}

/* KEY of "KEY=..." into k->key; false when there is no '=' or no key. */
static bool key_of(const char *kv, study_key *k)
{
    const char *eq = strchr(kv, '=');
    if (!eq || eq == kv || (size_t)(eq - kv) >= sizeof k->key)
        return false;
    snprintf(k->key, sizeof k->key, "%.*s", (int)(eq - kv), kv);
    return true;
}

static int count_kind(const study *st, bool range)
{
    int n = 0;
    for (int i = 0; i < st->n_keys; ++i)
        n += st->key[i].is_range == range;
    return n;
}

int study_add_set(study *st, const char *cmd, const char *kv)
{
    if (count_kind(st, false) == STUDY_MAX_SETS)
        return cli_usage_error("%s: at most %d --set options", cmd, STUDY_MAX_SETS);
    study_key *k = &st->key[st->n_keys];
    memset(k, 0, sizeof *k);
    if (!key_of(kv, k))
        return cli_usage_error("%s: --set needs KEY=VALUE[,VALUE...], got '%s'", cmd, kv);
    const char *vals = strchr(kv, '=') + 1;
    char *t = keep(st, vals);
    if (!t)
        return cli_nomem(cmd, "--set");
    k->n = split_list(t, k->value, STUDY_MAX_VALUES);
    if (k->n == 0)
        return cli_usage_error("%s: --set %s: an empty value in '%s'", cmd, k->key, vals);
    if (k->n < 0)
        return cli_usage_error("%s: --set %s: 1 to %d comma-separated values", cmd, k->key,
                               STUDY_MAX_VALUES);
    for (int i = 0; i < k->n; ++i)
        if (strlen(k->value[i]) >= STUDY_VALUE_LEN)
            return cli_usage_error("%s: --set %s: a value longer than %d characters", cmd,
                                   k->key, STUDY_VALUE_LEN - 1);
    ++st->n_keys;
    return CLI_EXIT_OK;
}

/* A finite number written in full (no trailing text); *whole: digits only. */
static bool number_text(const char *s, double *v, bool *whole)
{
    if (!*s)
        return false;
    errno = 0;
    char *end = NULL;
    *v = strtod(s, &end);
    if (errno || !end || *end || !isfinite(*v) || (*v != 0.0 && fabs(*v) < 1e-300))
        return false;
    *whole = true;
    for (const char *p = s + (*s == '-' || *s == '+'); *p; ++p)
        *whole = *whole && *p >= '0' && *p <= '9';
    return true;
}

int study_add_range(study *st, const char *cmd, const char *opt, const char *kv)
{
    if (count_kind(st, true) == STUDY_MAX_RANGES)
        return cli_usage_error("%s: at most %d --%s options", cmd, STUDY_MAX_RANGES, opt);
    study_key *k = &st->key[st->n_keys];
    memset(k, 0, sizeof *k);
    if (!key_of(kv, k))
        return cli_usage_error("%s: --%s needs KEY=LO:HI, got '%s'", cmd, opt, kv);
    char lo[64], hi[64];
    const char *v = strchr(kv, '=') + 1, *colon = strchr(v, ':');
    const char *third = colon ? strchr(colon + 1, ':') : NULL;
    size_t hl = colon ? (third ? (size_t)(third - colon - 1) : strlen(colon + 1)) : 0;
    if (!colon || (third && strcmp(third, ":int")) || (size_t)(colon - v) >= sizeof lo ||
        hl >= sizeof hi)
        return cli_usage_error("%s: --%s %s: '%s' is not LO:HI (or LO:HI:int)", cmd, opt,
                               k->key, v);
    snprintf(lo, sizeof lo, "%.*s", (int)(colon - v), v);
    snprintf(hi, sizeof hi, "%.*s", (int)hl, colon + 1);
    bool w_lo, w_hi;
    if (!number_text(lo, &k->lo, &w_lo) || !number_text(hi, &k->hi, &w_hi))
        return cli_usage_error("%s: --%s %s: '%s' is not LO:HI with two numbers", cmd, opt,
                               k->key, v);
    if (!(k->lo < k->hi))
        return cli_usage_error("%s: --%s %s: LO %g must be below HI %g", cmd, opt, k->key,
                               k->lo, k->hi);
    k->integer = third != NULL;
    if (k->integer && (!w_lo || !w_hi || fabs(k->lo) > 1e9 || fabs(k->hi) > 1e9))
        return cli_usage_error("%s: --%s %s: LO:HI:int needs two whole numbers, got '%s'", cmd,
                               opt, k->key, v);
    k->is_range = true;
    ++st->n_keys;
    return CLI_EXIT_OK;
}

int study_set_design(study *st, const char *cmd, const char *text)
{
    if (!strcmp(text, "grid")) {
        st->design = STUDY_GRID;
        return CLI_EXIT_OK;
    }
    const char *colon = strchr(text, ':');
    size_t len = colon ? (size_t)(colon - text) : 0;
    study_design d = len == 3 && !strncmp(text, "lhs", 3)      ? STUDY_LHS
                     : len == 6 && !strncmp(text, "random", 6) ? STUDY_RANDOM
                                                               : STUDY_GRID;
    double n = 0.0;
    bool whole = false;
    if (d == STUDY_GRID || !number_text(colon + 1, &n, &whole) || !whole || n < 1.0 ||
        n > (double)STUDY_MAX_SAMPLES)
        return cli_usage_error("%s: --design '%s': grid, lhs:N or random:N with N a whole "
                               "number in [1, %ld]",
                               cmd, text, STUDY_MAX_SAMPLES);
    st->design = d;
    st->n_samples = (long)n;
    return CLI_EXIT_OK;
}

int study_set_seed(study *st, const char *cmd, const char *text)
{
    char *end = NULL;
    errno = 0;
    unsigned long long v = strtoull(text, &end, 10);
    if (!*text || *text == '-' || *text == '+' || errno || !end || *end)
        return cli_usage_error("%s: --seed '%s': a whole number in [0, 2^64)", cmd, text);
    st->seed = (uint64_t)v;
    return CLI_EXIT_OK;
}

int study_finish(study *st, const char *cmd)
{
    if (!st->n_cycles) {
        st->cycle_name[0] = "udds";
        st->n_cycles = 1;
    }
    if (!st->n_ems) {
        st->ems[0] = NULL;
        st->n_ems = 1;
    }
    int n_ranges = count_kind(st, true);
    if (n_ranges && st->design == STUDY_GRID)
        return cli_usage_error("%s: --range needs --design lhs:N or random:N", cmd);
    if (!n_ranges && st->design != STUDY_GRID)
        return cli_usage_error("%s: --design %s needs at least one --range KEY=LO:HI", cmd,
                               st->design == STUDY_LHS ? "lhs" : "random");
    for (int i = 0; i < st->n_keys; ++i)
        for (int j = 0; j < i; ++j)
            if (!strcmp(st->key[i].key, st->key[j].key))
                return cli_usage_error("%s: the key '%s' is given twice", cmd, st->key[i].key);
    st->n_grid = 1;
    for (int i = 0; i < st->n_keys; ++i)
        if (!st->key[i].is_range)
            st->n_grid *= st->key[i].n;
    long per = st->design == STUDY_GRID ? 1 : st->n_samples;
    long total = st->n_cycles * st->n_ems;
    if ((double)st->n_grid * (double)per * (double)total > 1e12)
        return cli_usage_error("%s: more than 10^12 runs", cmd);
    st->n_points = st->n_grid * per;
    st->n_variants = st->n_points * total;
    return CLI_EXIT_OK;
}

int study_load_cycles(study *st)
{
    hev_error err;
    for (int c = 0; c < st->n_cycles; ++c)
        if (hev_cycle_load(st->cycle_name[c], &st->cycle[c], &err) != HEV_OK) {
            for (int j = 0; j < c; ++j)
                hev_cycle_free(&st->cycle[j]);
            st->n_cycles = 0; /* nothing loaded to free */
            return cli_fail(&err);
        }
    return CLI_EXIT_OK;
}

void study_variant(const study *st, long k, int *cycle, int *ems, long *point)
{
    *point = k % st->n_points;
    k /= st->n_points;
    *ems = (int)(k % st->n_ems);
    *cycle = (int)(k / st->n_ems);
}

uint64_t study_mix64(uint64_t x)
{
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

double study_uniform(uint64_t seed, uint64_t a, uint64_t b)
{
    uint64_t h = study_mix64(study_mix64(study_mix64(seed) ^ a) ^ (b * 0xd1b54a32d192ed03ULL));
    return (double)(h >> 11) * (1.0 / 9007199254740992.0); /* 53 bits / 2^53 */
}

uint64_t study_permute(uint64_t seed, uint64_t stream, uint64_t i, uint64_t n)
{
    int half = 1;
    while (((uint64_t)1 << (2 * half)) < n)
        ++half;
    const uint64_t mask = ((uint64_t)1 << half) - 1;
    const uint64_t key = study_mix64(seed ^ study_mix64(stream + 0x5851f42d4c957f2dULL));
    uint64_t x = i;
    do { /* cycle walking: the network permutes 0..4^half-1; stay below n */
        uint64_t l = x >> half, r = x & mask;
        for (uint64_t round = 0; round < 4; ++round) {
            uint64_t f = study_mix64(key ^ (r << 8) ^ round) & mask;
            uint64_t t = l ^ f;
            l = r;
            r = t;
        }
        x = (l << half) | r;
    } while (x >= n);
    return x;
}

/* Value of range key j (the j-th range) at sample s. */
static void range_value(const study *st, const study_key *k, int j, long s, char *buf,
                        size_t size)
{
    const uint64_t n = (uint64_t)st->n_samples;
    double u = study_uniform(st->seed, (uint64_t)j, (uint64_t)s);
    double f = st->design == STUDY_LHS
                   ? ((double)study_permute(st->seed, (uint64_t)j, (uint64_t)s, n) + u) /
                         (double)n
                   : u; /* f in [0, 1) */
    if (k->integer) {
        double m = k->hi - k->lo + 1.0; /* the whole numbers lo..hi */
        snprintf(buf, size, "%.0f", k->lo + fmin(floor(f * m), m - 1.0));
    } else {
        snprintf(buf, size, "%.10g", k->lo + f * (k->hi - k->lo));
    }
}

void study_point_values(const study *st, long p, study_values *v)
{
    long per = st->design == STUDY_GRID ? 1 : st->n_samples;
    long g = p / per, s = p % per;
    long stride = 1; /* mixed radix over the lists, the last list fastest */
    for (int i = st->n_keys - 1; i >= 0; --i) {
        const study_key *k = &st->key[i];
        if (k->is_range)
            continue;
        snprintf(v->text[i], STUDY_VALUE_LEN, "%s", k->value[(g / stride) % k->n]);
        stride *= k->n;
    }
    int j = 0;
    for (int i = 0; i < st->n_keys; ++i)
        if (st->key[i].is_range)
            range_value(st, &st->key[i], j++, s, v->text[i], STUDY_VALUE_LEN);
    for (int i = 0; i < st->n_keys; ++i) {
        v->ov[i].key = st->key[i].key;
        v->ov[i].value = v->text[i];
    }
    v->n = st->n_keys;
}

int study_probe_values(const study_key *k, char t[][STUDY_VALUE_LEN], int max)
{
    int n = 0;
    if (!k->is_range) {
        for (; n < k->n && n < max; ++n)
            snprintf(t[n], STUDY_VALUE_LEN, "%s", k->value[n]);
        return n;
    }
    const char *f = k->integer ? "%.0f" : "%.10g";
    snprintf(t[n++], STUDY_VALUE_LEN, f, k->lo);
    snprintf(t[n++], STUDY_VALUE_LEN, f, k->hi);
    double mid = k->lo + 0.3819660112501051 * (k->hi - k->lo); /* golden section */
    if (!k->integer && max > 2 && mid != floor(mid))
        snprintf(t[n++], STUDY_VALUE_LEN, "%.10g", mid);
    return n;
}
