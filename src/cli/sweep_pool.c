#define _POSIX_C_SOURCE 200809L
/*
** sweep_pool.c - variants on several POSIX threads, rows handed back in
** order (sweep.h). Workers take the next variant from a shared counter and
** put its row in a ring of slots; the reader takes slot after slot in
** variant order. A worker does not start a variant more than `window` ahead
** of the reader, so at most `window` rows are held, however long the study.
** Output order, and therefore the bytes written, do not depend on the
** number of threads: each row is a function of its variant alone.
*/
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sweep.h"

struct sweep_pool {
    const study *st;
    sweep_fmt out_fmt, file_fmt;
    long first, stride, count;
    long next;     /* next local index to start */
    long taken;    /* rows handed to the reader */
    long window;   /* slots */
    sweep_row *slot;
    bool *ready;
    bool stop;
    int n_threads;
    pthread_t *thread;
    pthread_mutex_t mu;
    pthread_cond_t done_cv;  /* a row is ready */
    pthread_cond_t space_cv; /* a slot is free */
};

int sweep_cores(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n >= 1 && n < 4096 ? (int)n : 1;
}

/* One worker: claim a local index, run its variant, file its row. */
static void *worker(void *arg)
{
    sweep_pool *p = arg;
    pthread_mutex_lock(&p->mu);
    for (;;) {
        while (!p->stop && p->next < p->count && p->next >= p->taken + p->window)
            pthread_cond_wait(&p->space_cv, &p->mu);
        if (p->stop || p->next >= p->count)
            break;
        long j = p->next++;
        pthread_mutex_unlock(&p->mu);
        sweep_row row;
        sweep_run_variant(p->st, p->first + j * p->stride, p->out_fmt, p->file_fmt, &row);
        pthread_mutex_lock(&p->mu);
        p->slot[j % p->window] = row;
        p->ready[j % p->window] = true;
        pthread_cond_broadcast(&p->done_cv);
    }
    pthread_mutex_unlock(&p->mu);
    return NULL;
}

sweep_pool *sweep_pool_start(const study *st, sweep_fmt out_fmt, sweep_fmt file_fmt,
                             long first, long stride, long count, int jobs)
{
    sweep_pool *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    p->st = st;
    p->out_fmt = out_fmt;
    p->file_fmt = file_fmt;
    p->first = first;
    p->stride = stride;
    p->count = count;
    p->n_threads = jobs < 1 ? 1 : jobs;
    p->window = 4L * p->n_threads;
    p->slot = calloc((size_t)p->window, sizeof *p->slot);
    p->ready = calloc((size_t)p->window, sizeof *p->ready);
    p->thread = calloc((size_t)p->n_threads, sizeof *p->thread);
    if (!p->slot || !p->ready || !p->thread) {
        free(p->slot);
        free(p->ready);
        free(p->thread);
        free(p);
        return NULL;
    }
    pthread_mutex_init(&p->mu, NULL);
    pthread_cond_init(&p->done_cv, NULL);
    pthread_cond_init(&p->space_cv, NULL);
    int started = 0;
    for (; started < p->n_threads; ++started)
        if (pthread_create(&p->thread[started], NULL, worker, p) != 0)
            break;
    p->n_threads = started;
    if (started == 0) { /* no thread at all: nothing can run */
        sweep_pool_stop(p);
        return NULL;
    }
    return p;
}

bool sweep_pool_next(sweep_pool *p, sweep_row *row)
{
    pthread_mutex_lock(&p->mu);
    if (p->taken >= p->count) {
        pthread_mutex_unlock(&p->mu);
        return false;
    }
    long s = p->taken % p->window;
    while (!p->ready[s])
        pthread_cond_wait(&p->done_cv, &p->mu);
    *row = p->slot[s];
    memset(&p->slot[s], 0, sizeof p->slot[s]);
    p->ready[s] = false;
    ++p->taken;
    pthread_cond_broadcast(&p->space_cv);
    pthread_mutex_unlock(&p->mu);
    return true;
}

void sweep_pool_stop(sweep_pool *p)
{
    if (!p)
        return;
    pthread_mutex_lock(&p->mu);
    p->stop = true;
    pthread_cond_broadcast(&p->space_cv);
    pthread_mutex_unlock(&p->mu);
    for (int i = 0; i < p->n_threads; ++i)
        pthread_join(p->thread[i], NULL);
    for (long i = 0; i < p->window; ++i)
        if (p->ready[i])
            sweep_row_free(&p->slot[i]);
    pthread_cond_destroy(&p->space_cv);
    pthread_cond_destroy(&p->done_cv);
    pthread_mutex_destroy(&p->mu);
    free(p->slot);
    free(p->ready);
    free(p->thread);
    free(p);
}
