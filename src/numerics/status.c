/* status.c - status names and error records (see status.h). */
#include "hevsim/status.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static const char *const status_text[] = {
#define HEV_X_TEXT(name, text) text,
    HEV_STATUS_LIST(HEV_X_TEXT)
#undef HEV_X_TEXT
};

const char *hev_status_str(hev_status s)
{
    if ((int)s < 0 || s >= HEV_STATUS_COUNT)
        return "unknown status";
    return status_text[s];
}

void hev_error_clear(hev_error *err)
{
    if (err)
        memset(err, 0, sizeof *err);
}

hev_status hev_error_set(hev_error *err, hev_status status, const char *file,
                         int line, int column, const char *key,
                         const char *fmt, ...)
{
    if (!err)
        return status;
    err->status = status;
    snprintf(err->file, sizeof err->file, "%s", file ? file : "");
    err->line = line;
    err->column = column;
    snprintf(err->key, sizeof err->key, "%s", key ? key : "");
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    return status;
}

void hev_error_format(const hev_error *err, char *buf, size_t size)
{
    if (!buf || size == 0)
        return;
    buf[0] = '\0';
    if (!err)
        return;
    size_t n = 0;
#define APPEND(...)                                                          \
    do {                                                                     \
        int w_ = snprintf(buf + n, n < size ? size - n : 0, __VA_ARGS__);    \
        if (w_ > 0)                                                          \
            n += (size_t)w_;                                                 \
    } while (0)
    if (err->file[0]) {
        APPEND("%s", err->file);
        if (err->line > 0)
            APPEND(":%d:%d", err->line, err->column > 0 ? err->column : 1);
        APPEND(": ");
    }
    if (err->key[0])
        APPEND("%s: ", err->key);
    APPEND("%s", err->message[0] ? err->message : hev_status_str(err->status));
#undef APPEND
}
