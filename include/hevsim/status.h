/*
** status.h - one status enum and one message table for all of hevsim.
**
** Every function that can fail returns hev_status; hev_status_str() turns it
** into text. Errors that come from a file also fill a hev_error with the
** file, line, column (1-based) and the key path (engine.fuel_map.z[3][2]),
** so that a message reads "file:line:col: key: what is wrong".
*/
#ifndef HEVSIM_STATUS_H
#define HEVSIM_STATUS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HEV_STATUS_LIST(X)                                                   \
    X(HEV_OK, "ok")                                                          \
    X(HEV_ERR_ARG, "invalid argument")                                       \
    X(HEV_ERR_NOMEM, "out of memory")                                        \
    X(HEV_ERR_IO, "cannot read or write file")                               \
    X(HEV_ERR_PARSE, "malformed file")                                       \
    X(HEV_ERR_KEY, "missing or unknown key")                                 \
    X(HEV_ERR_VALUE, "value out of range")                                   \
    X(HEV_ERR_TABLE, "invalid table")                                        \
    X(HEV_ERR_INFEASIBLE, "operating point infeasible")                      \
    X(HEV_ERR_LIMIT, "request exceeds a limit")                              \
    X(HEV_ERR_MODE, "invalid mode or command")                               \
    X(HEV_ERR_NOT_FOUND, "not found")                                        \
    X(HEV_ERR_NUMERIC, "numerical failure")                                  \
    X(HEV_ERR_AUDIT, "energy audit does not close")                          \
    X(HEV_ERR_RESOURCE, "resource limit exceeded")

typedef enum hev_status {
#define HEV_X_ENUM(name, text) name,
    HEV_STATUS_LIST(HEV_X_ENUM)
#undef HEV_X_ENUM
    HEV_STATUS_COUNT
} hev_status;

/* Text for a status code ("ok", "malformed file", ...). Never NULL. */
const char *hev_status_str(hev_status s);

/* Where and why something failed. line/column are 1-based, 0 when unknown. */
typedef struct hev_error {
    hev_status status;
    char file[512];
    int line;
    int column;
    char key[256];     /* dotted key path, e.g. "engine.fuel_map.z[3][2]" */
    char message[512]; /* what is wrong, in words */
} hev_error;

/* Clears an error record (status HEV_OK, empty strings). */
void hev_error_clear(hev_error *err);

/* Sets an error; any of file/key may be NULL. Returns status for chaining. */
hev_status hev_error_set(hev_error *err, hev_status status, const char *file,
                         int line, int column, const char *key,
                         const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 7, 8)))
#endif
    ;

/* Formats "file:line:col: key: message" (parts omitted when unknown). */
void hev_error_format(const hev_error *err, char *buf, size_t size);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_STATUS_H */
