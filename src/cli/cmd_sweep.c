#define _POSIX_C_SOURCE 200809L
/*
** cmd_sweep.c - `hevsim sweep VEHICLE [--cycle C1,C2] [--ems E1,E2]
** [--set KEY=V1,V2,...]... [--design lhs:N|random:N --range KEY=LO:HI...
** [--seed S]] [--perf] [--forward] [--dt S] [--jobs N] [--quiet]
** [--out FILE.csv|FILE.jsonl | --resume FILE] [--json]`: a design study
** (docs/sweep.md). Every variant - a cycle, a strategy and a point of the
** design - is run on a pool of threads (and MPI ranks under mpirun) and
** its row streams out as soon as it and all before it are done, in variant
** order: the output is the same bytes whatever --jobs or the number of
** ranks. The variables are checked before the first run, so a bad value
** fails at once with nothing written; a variant that fails while running
** is a row with its error, counted at the end.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli_opt.h"
#include "cli_out.h"
#include "hevsim/io.h"
#include "run_util.h"
#include "sweep.h"

typedef struct sweep_args {
    study st;
    cli_opts o; /* --json, --out */
    const char *resume;
    int jobs;   /* 0: default */
    bool quiet;
    sweep_fmt out_fmt, file_fmt;
} sweep_args;

static int list_opt(const cli_opt *opt, const char *value)
{
    return study_add_list(opt->ctx, "sweep", opt->name, value);
}
static int set_opt(const cli_opt *opt, const char *kv)
{
    return study_add_set(opt->ctx, "sweep", kv);
}
static int range_opt(const cli_opt *opt, const char *kv)
{
    return study_add_range(opt->ctx, "sweep", "range", kv);
}
static int design_opt(const cli_opt *opt, const char *v)
{
    return study_set_design(opt->ctx, "sweep", v);
}
static int seed_opt(const cli_opt *opt, const char *v)
{
    return study_set_seed(opt->ctx, "sweep", v);
}

/* A file's format by its ending: .jsonl / .json are JSON Lines, else CSV. */
static sweep_fmt file_format(const char *path)
{
    size_t n = strlen(path);
    bool jl = (n > 6 && !strcmp(path + n - 6, ".jsonl")) || (n > 5 && !strcmp(path + n - 5, ".json"));
    return jl ? SWEEP_JSONL : SWEEP_CSV;
}

/* Returns -1 when parsed, else the exit code (message printed). */
static int parse(int argc, char **argv, sweep_args *a)
{
    study *st = &a->st;
    const cli_opt opts[] = {
        CLI_OPT_JSON_OUT(&a->o),
        cli_forward_opt(&st->forward),
        cli_dynamic_opt(&st->dynamic),
        cli_run_dt_opt(&st->dt),
        {.name = "cycle", .kind = CLI_OPT_CALL, .ctx = st, .call = list_opt, .unit = "C1,C2,...",
         .def = "udds", .help = "drive cycles"},
        {.name = "ems", .kind = CLI_OPT_CALL, .ctx = st, .call = list_opt, .unit = "E1,E2,...",
         .def = "the vehicle's", .help = "energy management strategies"},
        {.name = "set", .kind = CLI_OPT_CALL, .ctx = st, .call = set_opt,
         .unit = "KEY=V1,V2,...", .help = "vehicle-file values to sweep (repeatable)"},
        {.name = "range", .kind = CLI_OPT_CALL, .ctx = st, .call = range_opt,
         .unit = "KEY=LO:HI", .help = "an interval sampled by --design (repeatable)"},
        {.name = "design", .kind = CLI_OPT_CALL, .ctx = st, .call = design_opt,
         .unit = "grid|lhs:N|random:N", .def = "grid", .help = "how the ranges are sampled"},
        {.name = "seed", .kind = CLI_OPT_CALL, .ctx = st, .call = seed_opt, .unit = "S",
         .def = "1", .help = "seed of the sampled designs"},
        {.name = "perf", .kind = CLI_OPT_FLAG, .b = &st->perf,
         .help = "also the performance tests (0-60 mph, top speed, gradeability)"},
        {.name = "jobs", .kind = CLI_OPT_INT, .i = &a->jobs, .lo = 1, .hi = 1024,
         .unit = "N", .def = "all cores", .help = "variants run at once"},
        {.name = "quiet", .kind = CLI_OPT_FLAG, .b = &a->quiet,
         .help = "no progress line on stderr"},
        {.name = "resume", .kind = CLI_OPT_STRING, .s = &a->resume, .unit = "FILE",
         .help = "write FILE in place, skipping the variants it already holds"},
        {.name = NULL},
    };
    const cli_optspec spec = cli_vehicle_spec("sweep", opts);
    cli_args pos;
    int rc = cli_opt_parse(&spec, argc, argv, &pos);
    if (rc >= 0 || (rc = cli_mode_check("sweep", st->forward, st->dynamic)) >= 0)
        return rc;
    st->vehicle = pos.v[0];
    if (a->o.out && a->resume)
        return cli_usage_error("sweep: give --out or --resume, not both");
    const char *file = a->o.out ? a->o.out : a->resume;
    if (file && (rc = cli_out_check("sweep", a->o.out ? "out" : "resume", file, NULL)) !=
                    CLI_EXIT_OK)
        return rc;
    a->out_fmt = a->o.json ? SWEEP_JSONL : SWEEP_TABLE;
    a->file_fmt = file ? file_format(file) : SWEEP_NONE;
    return study_finish(st, "sweep") == CLI_EXIT_OK ? -1 : CLI_EXIT_INPUT;
}

/* Loads (and creates a simulation of) the vehicle with overrides ov on the
** first cycle with every strategy: the checks a run would make first. */
static int check_point(const study *st, const hev_override *ov, int n, bool create)
{
    hev_error err;
    hev_vehicle *v = NULL;
    if (hev_vehicle_load_with(st->vehicle, ov, n, &v, &err) != HEV_OK)
        return cli_fail(&err);
    int rc = CLI_EXIT_OK;
    for (int e = 0; e < st->n_ems && rc == CLI_EXIT_OK; ++e) {
        if (st->ems[e] && !hev_ems_find(st->ems[e])) {
            rc = cli_usage_error("sweep: unknown energy management '%s'", st->ems[e]);
            cli_did_you_mean(CLI_NAME_EMS, st->ems[e]);
            break;
        }
        hev_sim_options opt = cli_sim_options(st->forward, st->dynamic, st->dt, st->ems[e], -1.0);
        hev_sim *sim = NULL;
        if (create && hev_sim_create(v, &st->cycle[0], &opt, &sim, &err) != HEV_OK)
            rc = cli_fail(&err);
        hev_sim_free(sim);
    }
    hev_vehicle_free(v);
    return rc;
}

/*
** Before any run: every value of every list and both ends of every range,
** each alone (so a bad one is named by its own --set / --range), then the
** first design point whole, with a simulation created for each strategy
** (limits, strategies the architecture cannot use). A grid of at most 64
** points is checked point by point, as the file reader would.
*/
static int precheck(const study *st)
{
    int rc = CLI_EXIT_OK;
    for (int i = 0; i < st->n_keys && rc == CLI_EXIT_OK; ++i) {
        char t[STUDY_MAX_VALUES][STUDY_VALUE_LEN];
        int n = study_probe_values(&st->key[i], t, STUDY_MAX_VALUES);
        for (int j = 0; j < n && rc == CLI_EXIT_OK; ++j) {
            hev_override ov = {st->key[i].key, t[j]};
            rc = check_point(st, &ov, 1, false);
        }
    }
    long n_check = st->design == STUDY_GRID && st->n_points <= 64 ? st->n_points : 1;
    for (long p = 0; p < n_check && rc == CLI_EXIT_OK; ++p) {
        study_values v;
        study_point_values(st, p, &v);
        rc = check_point(st, v.ov, v.n, p == 0);
    }
    return rc;
}

typedef struct sweep_out {
    hev_outfile of;   /* --out: written under a temporary name */
    FILE *f;          /* where file rows go (of.f or the --resume file) */
    bool resume;
    long done, total, failed;
    bool progress;
    struct timespec t0, last;
} sweep_out;

static double seconds_since(const struct timespec *t)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)(now.tv_sec - t->tv_sec) + 1e-9 * (double)(now.tv_nsec - t->tv_nsec);
}

/* "sweep: 120/1000 runs  35.2 runs/s  ETA 25 s" at most 4 times a second. */
static void progress(sweep_out *w, long done_now, bool last)
{
    if (!w->progress || (!last && seconds_since(&w->last) < 0.25))
        return;
    clock_gettime(CLOCK_MONOTONIC, &w->last);
    double dt = seconds_since(&w->t0), rate = dt > 0.0 ? (double)done_now / dt : 0.0;
    double eta = rate > 0.0 ? (double)(w->total - done_now) / rate : 0.0;
    fprintf(stderr, "\rsweep: %ld/%ld runs  %.1f runs/s  ETA %.0f s   %s", w->done + done_now,
            w->done + w->total, rate, eta, last ? "\n" : "");
    fflush(stderr);
}

/* Writes one row where it goes. Returns CLI_EXIT_OK or an exit status. */
static int put_row(sweep_out *w, const sweep_row *r)
{
    if (r->fatal) {
        if (w->progress)
            fputc('\n', stderr);
        fprintf(stderr, "hevsim: sweep: %s\n", r->msg ? r->msg : "a run failed");
        return r->fatal;
    }
    w->failed += r->failed;
    if (r->out) {
        fputs(r->out, stdout);
        fflush(stdout); /* rows stream, also into a pipe */
    }
    if (w->f && r->file) {
        fputs(r->file, w->f);
        if (w->resume && fflush(w->f) != 0) /* complete rows on disk, for a later resume */
            return cli_usage_error("sweep: --resume: cannot write the file");
    }
    return ferror(stdout) || (w->f && ferror(w->f)) ? CLI_EXIT_FAIL : CLI_EXIT_OK;
}

/* Opens the file output (rank 0) and writes the headers. */
static int open_outputs(const sweep_args *a, sweep_out *w)
{
    hev_error err;
    if (a->resume) {
        w->f = fopen(a->resume, "a");
        if (!w->f)
            return cli_usage_error("sweep: --resume %s: cannot open the file for appending",
                                   a->resume);
        w->resume = true;
    } else if (a->o.out) {
        if (hev_outfile_open(&w->of, a->o.out, &err) != HEV_OK)
            return cli_fail(&err);
        w->f = w->of.f;
    }
    char *h = sweep_header(&a->st, a->file_fmt);
    if (h && w->f && (!w->resume || ftell(w->f) == 0))
        fputs(h, w->f);
    free(h);
    if (a->out_fmt == SWEEP_TABLE && (h = sweep_header(&a->st, SWEEP_TABLE)) != NULL) {
        fputs(h, stdout);
        free(h);
    }
    return CLI_EXIT_OK;
}

static int close_outputs(sweep_out *w, int rc)
{
    hev_error err;
    if (w->resume) {
        if (w->f && fclose(w->f) != 0 && rc == CLI_EXIT_OK)
            rc = cli_usage_error("sweep: --resume: cannot write the file");
    } else if (w->of.f) {
        if (rc == CLI_EXIT_OK && hev_outfile_commit(&w->of, &err) != HEV_OK)
            rc = cli_fail(&err);
        if (rc != CLI_EXIT_OK)
            hev_outfile_abort(&w->of);
    }
    return rc;
}

/* This rank's variants: start + rank, start + rank + size, ... below n. */
static long rank_count(long n, long start, int rank, int size)
{
    long left = n - start - rank;
    return left > 0 ? (left + size - 1) / size : 0;
}

/* Rank 0: every row in variant order, its own from the pool, the others'
** received from their ranks. */
static int write_rows(const sweep_args *a, sweep_pool *pool, sweep_out *w, long start,
                      int size)
{
    int rc = CLI_EXIT_OK;
    for (long k = start; k < a->st.n_variants && rc == CLI_EXIT_OK; ++k) {
        int owner = (int)((k - start) % size);
        sweep_row r;
        if (owner == 0 ? !sweep_pool_next(pool, &r) : sweep_mpi_recv(owner, &r) != CLI_EXIT_OK)
            return cli_nomem("sweep", "a row");
        rc = put_row(w, &r);
        sweep_row_free(&r);
        progress(w, k - start + 1, k + 1 == a->st.n_variants);
    }
    return rc;
}

/* Runs the checked study: rank 0 writes, the other ranks send their rows. */
static int run_study(sweep_args *a, int rank, int size, int local)
{
    sweep_out w;
    memset(&w, 0, sizeof w);
    int rc = CLI_EXIT_OK;
    if (rank == 0 && a->resume)
        rc = sweep_resume_scan(&a->st, a->resume, a->file_fmt, &w.done);
    if (rank == 0 && rc == CLI_EXIT_OK)
        rc = open_outputs(a, &w);
    if ((rc = sweep_mpi_agree(rc)) != CLI_EXIT_OK)
        return rank == 0 ? close_outputs(&w, rc) : rc;
    const long start = sweep_mpi_bcast(w.done);
    w.total = a->st.n_variants - start;
    w.progress = rank == 0 && !a->quiet && isatty(STDERR_FILENO) && w.total > 0;
    clock_gettime(CLOCK_MONOTONIC, &w.t0);
    w.last = w.t0;
    int jobs = a->jobs ? a->jobs : (sweep_cores() / local > 1 ? sweep_cores() / local : 1);
    long count = rank_count(a->st.n_variants, start, rank, size);
    sweep_pool *pool = sweep_pool_start(&a->st, a->out_fmt, a->file_fmt, start + rank, size,
                                        count, jobs);
    if (!pool && count > 0)
        rc = cli_nomem("sweep", "threads");
    else if (rank == 0)
        rc = write_rows(a, pool, &w, start, size);
    else {
        sweep_row r;
        while (rc == CLI_EXIT_OK && sweep_pool_next(pool, &r)) {
            rc = sweep_mpi_send(&r);
            sweep_row_free(&r);
        }
    }
    sweep_pool_stop(pool);
    if (rank != 0)
        return rc;
    if (rc != CLI_EXIT_OK && size > 1) { /* the other ranks are still sending */
        close_outputs(&w, rc);
        sweep_mpi_abort(rc);
    }
    rc = close_outputs(&w, rc);
    if (rc == CLI_EXIT_OK && w.failed)
        fprintf(stderr, "hevsim: sweep: %ld of %ld runs failed (rows with an error)\n", w.failed,
                w.total);
    return rc;
}

int cmd_sweep(int argc, char **argv)
{
    int rank, size, local;
    sweep_mpi_begin(&rank, &size, &local);
    if (rank > 0) { /* rank 0 speaks for the job */
        FILE *quiet = freopen("/dev/null", "w", stderr);
        (void)quiet;
    }
    sweep_args a;
    memset(&a, 0, sizeof a);
    study_init(&a.st);
    int rc = parse(argc, argv, &a);
    const bool parsed = rc < 0;
    if (parsed)
        rc = study_load_cycles(&a.st);
    if (parsed && rc == CLI_EXIT_OK)
        rc = precheck(&a.st);
    rc = sweep_mpi_agree(rc);
    if (parsed && rc == CLI_EXIT_OK)
        rc = run_study(&a, rank, size, local);
    study_free(&a.st);
    sweep_mpi_end();
    return rc;
}
