/*
** bench_process.c - whole-process wall time of hevsim commands against a
** process that does nothing, timed side by side: each round runs
** `/bin/true` and then every command once, alternating, so that the load of
** a shared machine falls on both alike. Prints the medians over the rounds
** and each command's ratio to /bin/true's median (issue 9's start-up figure).
**
**   bench_process HEVSIM [ROUNDS] [VEHICLE...]
**
** HEVSIM is the program to time (build/hevsim); the commands are
** `HEVSIM run VEHICLE --cycle udds --json` for each vehicle (default: the
** shipped ones) and `HEVSIM --version`. Output goes to /dev/null. A figure,
** never a pass or a fail.
*/
#include "bench_util.h"

#include <fcntl.h>
#include <spawn.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

#define MAX_CMDS 16
#define MAX_ROUNDS 1000

/* Wall time (s) of one run of argv, stdout and stderr to /dev/null; < 0 when
** it cannot be started or does not exit 0. */
static double time_once(char *const argv[])
{
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    const double t0 = bench_now();
    pid_t pid;
    int rc = posix_spawn(&pid, argv[0], &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0)
        return -1.0;
    int status = 0;
    if (waitpid(pid, &status, 0) < 0)
        return -1.0;
    const double t = bench_now() - t0;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? t : -1.0;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_process HEVSIM [ROUNDS] [VEHICLE...]\n");
        return 2;
    }
    char *hevsim = argv[1];
    int rounds = argc > 2 ? atoi(argv[2]) : 41;
    if (rounds < 1 || rounds > MAX_ROUNDS)
        rounds = 41;
    static char *shipped[] = {"bev", "conventional", "power-split", "seed-series",
                              "seed-parallel", "p2"};
    char **veh = argc > 3 ? argv + 3 : shipped;
    int nv = argc > 3 ? argc - 3 : (int)(sizeof shipped / sizeof shipped[0]);
    if (nv > MAX_CMDS - 2)
        nv = MAX_CMDS - 2;
    /* command 0: /bin/true; 1: --version; 2..: run VEHICLE */
    char *cmd[MAX_CMDS][8];
    const int nc = nv + 2;
    cmd[0][0] = "/bin/true";
    cmd[0][1] = NULL;
    cmd[1][0] = hevsim;
    cmd[1][1] = "--version";
    cmd[1][2] = NULL;
    for (int i = 0; i < nv; ++i) {
        char **c = cmd[i + 2];
        c[0] = hevsim;
        c[1] = "run";
        c[2] = veh[i];
        c[3] = "--cycle";
        c[4] = "udds";
        c[5] = "--json";
        c[6] = NULL;
    }
    static double t[MAX_CMDS][MAX_ROUNDS];
    for (int r = 0; r < rounds; ++r)
        for (int c = 0; c < nc; ++c)
            if ((t[c][r] = time_once(cmd[c])) < 0.0) {
                fprintf(stderr, "bench_process: '%s %s' did not run or failed\n", cmd[c][0],
                        cmd[c][1] ? cmd[c][1] : "");
                return 1;
            }
    const double base = bench_median(t[0], rounds);
    printf("whole processes, medians of %d alternating rounds (ms; ratio to /bin/true):\n",
           rounds);
    printf("  %-40s %8.3f\n", "/bin/true", base * 1e3);
    for (int c = 1; c < nc; ++c) {
        char label[128];
        snprintf(label, sizeof label, "%s%s%s", c == 1 ? "--version" : "run ",
                 c == 1 ? "" : cmd[c][2], c == 1 ? "" : " --cycle udds --json");
        const double m = bench_median(t[c], rounds);
        printf("  %-40s %8.3f  %5.2fx\n", label, m * 1e3, m / base);
    }
    return 0;
}
