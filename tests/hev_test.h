/*
** hev_test.h - shared test helpers on top of cmocka.
** assert_close(a, b, tol): |a - b| <= tol, printing both values otherwise.
** assert_rel(a, b, rel): |a - b| <= rel * max(|b|, tiny).
*/
#ifndef HEV_TEST_H
#define HEV_TEST_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
/* cmocka after the headers it needs */
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define assert_close(a, b, tol)                                                  \
    do {                                                                         \
        double a_ = (a), b_ = (b), t_ = (tol);                                   \
        if (!(fabs(a_ - b_) <= t_))                                              \
            fail_msg("%s = %.12g, expected %s = %.12g within %.3g (diff %.3g)",   \
                     #a, a_, #b, b_, t_, a_ - b_);                               \
    } while (0)

#define assert_rel(a, b, rel)                                                    \
    do {                                                                         \
        double a_ = (a), b_ = (b), r_ = (rel);                                   \
        double s_ = fabs(b_) > 1e-300 ? fabs(b_) : 1e-300;                       \
        if (!(fabs(a_ - b_) <= r_ * s_))                                         \
            fail_msg("%s = %.12g, expected %s = %.12g within %.3g relative "      \
                     "(rel diff %.3g)", #a, a_, #b, b_, r_, (a_ - b_) / s_);      \
    } while (0)

#define assert_finite(a)                                                         \
    do {                                                                         \
        double a_ = (a);                                                         \
        if (!isfinite(a_))                                                       \
            fail_msg("%s is not finite (%g)", #a, a_);                           \
    } while (0)

/* Path under the shared reference data: ../shared/<rel> beside the source. */
static inline const char *hev_test_shared(const char *rel, char *buf, size_t n)
{
    snprintf(buf, n, "%s/%s", HEV_SHARED_DIR, rel);
    return buf;
}

/* Writes text to a temporary file under the build tree; returns its path. */
static inline const char *hev_test_write(const char *name, const char *text,
                                         char *buf, size_t n)
{
    const char *dir = getenv("HEV_TEST_TMP");
    if (!dir)
        dir = "/tmp";
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "mkdir -p '%s'", dir);
    if (system(cmd) != 0)
        fail_msg("cannot create %s", dir);
    snprintf(buf, n, "%s/%s", dir, name);
    FILE *f = fopen(buf, "w");
    if (!f)
        fail_msg("cannot write %s", buf);
    fputs(text, f);
    fclose(f);
    return buf;
}

#endif /* HEV_TEST_H */
