/*
** check.h - validate any hevsim data file (component or vehicle).
*/
#ifndef HEVSIM_CHECK_H
#define HEVSIM_CHECK_H

#include "hevsim/status.h"

/* Parses `path`, dispatches on its `kind:` key and validates every field.
** Returns HEV_OK or the first error, located in err. */
hev_status hev_check_file(const char *path, hev_error *err);

/* Writes the comma-separated list of known kinds into buf. */
void hev_check_kinds(char *buf, size_t size);

#endif /* HEVSIM_CHECK_H */
