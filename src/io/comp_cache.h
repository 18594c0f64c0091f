/*
** comp_cache.h - private: the component files a study's loads share
** (hev_vehicle_cache, vehicle.h; comp_cache.c).
*/
#ifndef HEVSIM_IO_COMP_CACHE_H
#define HEVSIM_IO_COMP_CACHE_H

#include <stdbool.h>
#include <stddef.h>
#include <sys/stat.h>

#include "io/loaders.h"

/* One read of a component file: the reader, the file, the overrides applied
** to it (as "key=value\n" lines) and the definition it starts from. */
typedef struct comp_cache_key {
    hev_def_read_fn rd;
    const char *path;
    const char *overrides;
    const void *before; /* the definition's bytes before the read */
    size_t size;        /* sizeof the definition */
    struct stat id;     /* the file before the read (comp_cache_get fills it) */
    bool id_ok;
} comp_cache_key;

/* True while hev_vehicle_cache(true) is in force. */
bool comp_cache_enabled(void);
/* The definition a read with key k gave before, into def (true), or false
** (not held, or the file changed since: device, inode, size or time). It
** takes the file's identity into k first, before the caller reads it. */
bool comp_cache_get(comp_cache_key *k, void *def);
/* Holds the definition after (size k->size) that a successful read with key
** k gave, under the identity comp_cache_get took before the read (a file
** changed during the read is then never matched); the oldest entry makes
** room. Out of memory: nothing is held. */
void comp_cache_put(const comp_cache_key *k, const void *after);

#endif /* HEVSIM_IO_COMP_CACHE_H */
