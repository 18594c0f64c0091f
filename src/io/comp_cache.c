/*
** comp_cache.c - the component files a study's loads share (comp_cache.h,
** hev_vehicle_cache in vehicle.h). A study loads one vehicle file many
** times with different overrides; most of its component files are read
** with the same overrides (often none) into the same default definition
** each time, and reading is a pure function of those: the file's bytes,
** the overrides and the starting definition. So the definition a
** successful read gave is held and copied out the next time, while the
** file is unchanged (device, inode, size and modification time agree).
** Definitions are flat structs (no pointers), so a byte copy is the read's
** result. Off unless a study turns it on; one mutex guards it (the loads
** run in worker threads).
*/
#define _POSIX_C_SOURCE 200809L
#include "io/comp_cache.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "hevsim/vehicle.h"

#define COMP_CACHE_N 32 /* entries: the components of a few vehicles */

typedef struct entry {
    hev_def_read_fn rd;
    char *path, *overrides;
    struct stat id;        /* the file when it was read */
    size_t size;
    unsigned char *before; /* the definition it started from */
    unsigned char *after;  /* the definition the read gave */
} entry;

static pthread_mutex_t cache_mu = PTHREAD_MUTEX_INITIALIZER;
static bool cache_on;
static entry cache[COMP_CACHE_N];
static int cache_next;

static void entry_free(entry *e)
{
    free(e->path);
    free(e->overrides);
    free(e->before);
    free(e->after);
    memset(e, 0, sizeof *e);
}

void hev_vehicle_cache(bool on)
{
    pthread_mutex_lock(&cache_mu);
    cache_on = on;
    if (!on) {
        for (int i = 0; i < COMP_CACHE_N; ++i)
            entry_free(&cache[i]);
        cache_next = 0;
    }
    pthread_mutex_unlock(&cache_mu);
}

bool comp_cache_enabled(void)
{
    pthread_mutex_lock(&cache_mu);
    const bool on = cache_on;
    pthread_mutex_unlock(&cache_mu);
    return on;
}

static bool same_file(const struct stat *a, const struct stat *b)
{
    return a->st_dev == b->st_dev && a->st_ino == b->st_ino && a->st_size == b->st_size &&
           a->st_mtim.tv_sec == b->st_mtim.tv_sec && a->st_mtim.tv_nsec == b->st_mtim.tv_nsec;
}

static bool matches(const entry *e, const comp_cache_key *k, const struct stat *id)
{
    return e->after && e->rd == k->rd && e->size == k->size && !strcmp(e->path, k->path) &&
           !strcmp(e->overrides, k->overrides) && same_file(&e->id, id) &&
           !memcmp(e->before, k->before, k->size);
}

bool comp_cache_get(comp_cache_key *k, void *def)
{
    k->id_ok = stat(k->path, &k->id) == 0;
    if (!k->id_ok)
        return false;
    bool hit = false;
    pthread_mutex_lock(&cache_mu);
    for (int i = 0; cache_on && i < COMP_CACHE_N && !hit; ++i)
        if (matches(&cache[i], k, &k->id)) {
            memcpy(def, cache[i].after, k->size);
            hit = true;
        }
    pthread_mutex_unlock(&cache_mu);
    return hit;
}

void comp_cache_put(const comp_cache_key *k, const void *after)
{
    if (!k->id_ok)
        return;
    entry e = {k->rd, strdup(k->path), strdup(k->overrides), k->id, k->size, malloc(k->size),
               malloc(k->size)};
    if (!e.path || !e.overrides || !e.before || !e.after) {
        entry_free(&e);
        return;
    }
    memcpy(e.before, k->before, k->size);
    memcpy(e.after, after, k->size);
    pthread_mutex_lock(&cache_mu);
    if (cache_on) {
        entry_free(&cache[cache_next]);
        cache[cache_next] = e;
        cache_next = (cache_next + 1) % COMP_CACHE_N;
        e.path = NULL; /* held now */
    }
    pthread_mutex_unlock(&cache_mu);
    if (e.path)
        entry_free(&e);
}
