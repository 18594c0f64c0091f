#define _POSIX_C_SOURCE 200809L
/*
** sweep_mpi.c - a sweep spread over MPI ranks (sweep.h; docs/sweep.md).
** Built with HEV_WITH_MPI (cmake/study.cmake, on when Open MPI is found);
** otherwise every function is the single-process one.
**
** MPI is started only when the process was launched by an MPI starter
** (mpirun / srun put OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_SIZE in its
** environment), so a plain `hevsim sweep` never initialises MPI. Rank r
** runs the variants start + r, start + r + size, ...; each worker rank sends
** its rows to rank 0 in its own order with synchronous sends (so no rank
** runs more than its thread pool's window ahead of the writer), and rank 0
** receives them in variant order (both wait by polling with short sleeps,
** not MPI's spinning waits): the output is the serial run's, byte for
** byte. A row travels as one message: four ints (failed, fatal, lengths of
** the stdout text and the file text, -1 for none) then the texts and the
** fatal message.
*/
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sweep.h"

#ifdef HEV_WITH_MPI
#include <mpi.h>

static bool mpi_on;

/*
** A wait for a message without spinning: MPI's blocking calls poll at full
** speed, which takes a core from the rank's own worker threads (measured: a
** 2-rank run on 2 cores used 1.8x the CPU of the serial one). A row costs
** milliseconds, so sleeping 0.1 ms between polls costs nothing.
*/
static void idle(void)
{
    struct timespec t = {0, 100000};
    nanosleep(&t, NULL);
}

/* Launched by an MPI starter? */
static bool launched(void)
{
    return getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMIX_RANK") || getenv("PMI_SIZE");
}

bool sweep_mpi_built(void)
{
    return true;
}

void sweep_mpi_begin(int *rank, int *size, int *local)
{
    *rank = 0;
    *size = *local = 1;
    if (!launched() || MPI_Init(NULL, NULL) != MPI_SUCCESS)
        return;
    mpi_on = true;
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, size);
    const char *l = getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
    *local = l && atoi(l) > 0 ? atoi(l) : 1;
}

int sweep_mpi_agree(int rc)
{
    int all = rc;
    if (mpi_on)
        MPI_Allreduce(&rc, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return all;
}

long sweep_mpi_bcast(long v)
{
    if (mpi_on)
        MPI_Bcast(&v, 1, MPI_LONG, 0, MPI_COMM_WORLD);
    return v;
}

static int len_of(const char *s)
{
    return s ? (int)strlen(s) : -1;
}

int sweep_mpi_send(const sweep_row *r)
{
    int head[5] = {r->failed, r->fatal, len_of(r->out), len_of(r->file), len_of(r->msg)};
    size_t n = sizeof head;
    for (int i = 2; i < 5; ++i)
        n += head[i] > 0 ? (size_t)head[i] : 0;
    char *buf = malloc(n);
    if (!buf)
        return CLI_EXIT_FAIL;
    memcpy(buf, head, sizeof head);
    size_t at = sizeof head;
    const char *parts[3] = {r->out, r->file, r->msg};
    for (int i = 0; i < 3; ++i)
        if (head[2 + i] > 0) {
            memcpy(buf + at, parts[i], (size_t)head[2 + i]);
            at += (size_t)head[2 + i];
        }
    MPI_Request req;
    int rc = MPI_Issend(buf, (int)n, MPI_BYTE, 0, 1, MPI_COMM_WORLD, &req);
    int done = 0;
    while (rc == MPI_SUCCESS && !done && (rc = MPI_Test(&req, &done, MPI_STATUS_IGNORE)) ==
                                             MPI_SUCCESS && !done)
        idle();
    free(buf);
    return rc == MPI_SUCCESS ? CLI_EXIT_OK : CLI_EXIT_FAIL;
}

int sweep_mpi_recv(int from, sweep_row *r)
{
    memset(r, 0, sizeof *r);
    MPI_Status s;
    int n = 0, there = 0;
    while (MPI_Iprobe(from, 1, MPI_COMM_WORLD, &there, &s) == MPI_SUCCESS && !there)
        idle();
    if (!there ||
        MPI_Get_count(&s, MPI_BYTE, &n) != MPI_SUCCESS || n < (int)(5 * sizeof(int)))
        return CLI_EXIT_FAIL;
    char *buf = malloc((size_t)n);
    if (!buf || MPI_Recv(buf, n, MPI_BYTE, from, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE) !=
                    MPI_SUCCESS) {
        free(buf);
        return CLI_EXIT_FAIL;
    }
    int head[5];
    memcpy(head, buf, sizeof head);
    r->failed = head[0] != 0;
    r->fatal = head[1];
    size_t at = sizeof head;
    char **parts[3] = {&r->out, &r->file, &r->msg};
    for (int i = 0; i < 3; ++i) {
        if (head[2 + i] < 0)
            continue;
        *parts[i] = malloc((size_t)head[2 + i] + 1);
        if (!*parts[i] || at + (size_t)head[2 + i] > (size_t)n) {
            free(buf);
            sweep_row_free(r);
            return CLI_EXIT_FAIL;
        }
        memcpy(*parts[i], buf + at, (size_t)head[2 + i]);
        (*parts[i])[head[2 + i]] = '\0';
        at += (size_t)head[2 + i];
    }
    free(buf);
    return CLI_EXIT_OK;
}

void sweep_mpi_abort(int rc)
{
    if (mpi_on)
        MPI_Abort(MPI_COMM_WORLD, rc);
}

void sweep_mpi_end(void)
{
    if (mpi_on)
        MPI_Finalize();
    mpi_on = false;
}

#else /* a single process */

bool sweep_mpi_built(void)
{
    return false;
}

void sweep_mpi_begin(int *rank, int *size, int *local)
{
    *rank = 0;
    *size = *local = 1;
}

int sweep_mpi_agree(int rc)
{
    return rc;
}

long sweep_mpi_bcast(long v)
{
    return v;
}

int sweep_mpi_send(const sweep_row *r)
{
    (void)r;
    return CLI_EXIT_FAIL;
}

int sweep_mpi_recv(int from, sweep_row *r)
{
    (void)from;
    memset(r, 0, sizeof *r);
    return CLI_EXIT_FAIL;
}

void sweep_mpi_abort(int rc)
{
    (void)rc;
}

void sweep_mpi_end(void) {}

#endif
