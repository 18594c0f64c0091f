/*
** check.h - validate any hevsim data file (component or vehicle).
*/
#ifndef HEVSIM_CHECK_H
#define HEVSIM_CHECK_H

#include <stddef.h>

#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Parses `path`, dispatches on its `kind:` key and validates every field.
** Returns HEV_OK or the first error, located in err. */
hev_status hev_check_file(const char *path, hev_error *err);

/* The same for len bytes of YAML text held in memory: `name` labels the
** messages and its folder is where the text's file references resolve
** (the fuzzers' entry, tests/fuzz/). */
hev_status hev_check_text(const char *name, const char *text, size_t len, hev_error *err);

/* Writes the comma-separated list of known kinds into buf. */
void hev_check_kinds(char *buf, size_t size);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_CHECK_H */
