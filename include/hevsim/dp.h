/*
** dp.h - deterministic dynamic programming over a fixed horizon on a
** uniform one-dimensional state grid (the battery's state of charge).
**
** Problem: N steps k = 0..N-1, state s (SOC, fraction 0..1) on a uniform
** grid of n_soc points between soc_min and soc_max, a finite candidate set
** of controls u = 0..n_controls-1 per step. A stage callback gives, for
** (k, u, s): feasible?, stage cost c (e.g. fuel in kg over the step) and the
** next state s' = f_k(s, u). The solver minimises
**
**     J = sum_k c_k(s_k, u_k) + phi(s_N)
**
** with the terminal cost (charge-sustaining constraint s_N = soc_target):
**
**     phi(s) = terminal_penalty * max(0, |s - soc_target| - soc_tol)
**
** (terminal_penalty = INFINITY makes the window hard: phi = +inf outside).
** The state window [soc_min, soc_max] is hard by default (states outside are
** infeasible); with a finite window_penalty W it is an exact (L1) penalty:
** ending any step at s outside costs W * (distance to the window), and
** V_{k+1} there is its value at the nearest window edge. With W above the
** marginal value of SOC the window is kept whenever it can be, and a step
** that cannot keep it (all candidates discharge at the floor) violates it by
** the least amount instead of making the whole problem infeasible.
**
** Backward value iteration: V_N = phi; for k = N-1..0 and every grid point
**     V_k(s_i) = min_u  c_k(s_i, u) + V_{k+1}(f_k(s_i, u)),
** where V_{k+1} off the grid is linearly interpolated in s, EXCEPT at the
** last step, where phi is evaluated exactly at s' (so the terminal
** constraint carries no grid error). Infeasible = +inf, never NaN. Between
** a feasible and an infeasible grid point the feasible end's value is used
** (the boundary of the feasible set lies somewhere in that cell; taking +inf
** instead would let infeasibility creep one cell per step whenever a step
** moves the SOC by less than a cell, as standstill steps do); both ends
** infeasible give +inf. The forward pass checks the real transitions, so a
** returned trajectory is always feasible. Ties go to the lowest control
** index (put "engine off" first to prefer it).
**
** Forward pass: from the actual s_0 the control is re-chosen at each step by
** the same minimisation with the stored V_{k+1}, evaluated at the actual
** (off-grid) state -- so the sequence is a true feasible trajectory of the
** callback's model and its cost is evaluated exactly (no grid error in the
** reported cost; the grid only affects how close to optimal it is).
**
** Memory: the cost-to-go table (N+1) x n_soc as float (4 bytes each) is
** allocated once by hev_dp_create; solving allocates nothing.
*/
#ifndef HEVSIM_DP_H
#define HEVSIM_DP_H

#include <stddef.h>

#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Result of one stage evaluation. */
typedef struct hev_dp_stage {
    int feasible;    /* 0: control not admissible here (cost/soc_next ignored) */
    double cost;     /* stage cost (e.g. kg of fuel over the step), finite */
    double soc_next; /* state after the step, fraction 0..1 */
} hev_dp_stage;

/*
** Stage callback: control u at step k from state soc. i_soc is the grid
** index of soc during the backward pass (so a caller may cache quantities per
** grid point) and -1 when soc is off the grid (forward pass). Must not keep
** state between calls that changes its answers.
*/
typedef void (*hev_dp_stage_fn)(void *ctx, int k, int u, double soc, int i_soc,
                                hev_dp_stage *out);

typedef struct hev_dp_def {
    int n_steps;             /* N, number of stages, >= 1 */
    int n_controls;          /* candidates per step, 1..65535 */
    int n_soc;               /* grid points, >= 2 */
    double soc_min;          /* lowest admissible state, fraction */
    double soc_max;          /* highest admissible state, fraction (> soc_min) */
    double soc_target;       /* terminal target (charge sustaining: s_0), fraction */
    double soc_tol;          /* terminal window half-width without penalty, fraction, >= 0 */
    double terminal_penalty; /* cost per unit SOC outside the window (cost unit / 1.0 SOC);
                                INFINITY = hard window; > 0 */
    double window_penalty;   /* cost per unit SOC outside [soc_min, soc_max] at a step's
                                end; INFINITY (default) = hard state bounds; > 0 */
} hev_dp_def;

/* Defaults: N = 0 (must be set), 101 points on [0.4, 0.8], target 0.6,
** tol 0, terminal penalty 1000 (cost units per unit SOC: 10 per 1 % SOC),
** hard state window. */
hev_dp_def hev_dp_def_default(void);

/* Checks the fields; names the wrong one in err. */
hev_status hev_dp_def_validate(const hev_dp_def *def, hev_error *err);

/* Solver object: owns the cost-to-go table. */
typedef struct hev_dp hev_dp;

/* Allocates the solver (all memory, once). */
hev_status hev_dp_create(const hev_dp_def *def, hev_dp **out, hev_error *err);
void hev_dp_free(hev_dp *dp);

/* Bytes held by the solver (table + object). */
size_t hev_dp_memory_bytes(const hev_dp *dp);

/* The definition it was created with. */
const hev_dp_def *hev_dp_get_def(const hev_dp *dp);

/* Grid point i (0..n_soc-1), fraction. */
double hev_dp_grid_soc(const hev_dp *dp, int i);

/* Terminal cost phi(s) plus the window cost of ending at s (see above). */
double hev_dp_terminal_cost(const hev_dp *dp, double soc);

/*
** Backward pass: fills V_k for k = N..0. Returns HEV_ERR_INFEASIBLE when no
** grid point at k = 0 has a finite cost-to-go (the table is still filled).
*/
hev_status hev_dp_backward(hev_dp *dp, hev_dp_stage_fn stage, void *ctx);

/* Cost-to-go V_k(soc), k = 0..N, interpolated; +inf when infeasible. */
double hev_dp_cost_to_go(const hev_dp *dp, int k, double soc);

/*
** One decision: the control minimising c_k(soc, u) + V_{k+1}(soc') (phi
** exactly at k = N-1). Returns the control index, or -1 when no control has a
** finite value; fills *chosen (if not NULL) and *value = the minimum
** (if not NULL; +inf when -1). Usable step by step inside a simulation with
** the simulation's actual SOC (closed-loop use of the DP solution).
*/
int hev_dp_decide(const hev_dp *dp, int k, double soc, hev_dp_stage_fn stage,
                  void *ctx, hev_dp_stage *chosen, double *value);

/*
** Forward pass from soc0 after hev_dp_backward: u_seq[N] (may be NULL),
** soc_seq[N+1] (may be NULL), *stage_cost = sum of stage costs, *terminal =
** phi(s_N) + the window penalties along the way (either may be NULL). HEV_ERR_INFEASIBLE if a step has no finite
** choice (the arrays are filled up to there).
*/
hev_status hev_dp_forward(const hev_dp *dp, double soc0, hev_dp_stage_fn stage,
                          void *ctx, int *u_seq, double *soc_seq,
                          double *stage_cost, double *terminal);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_DP_H */
