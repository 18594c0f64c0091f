/*
** pt_internal.h - private: the powertrain dispatch table and helpers shared
** by the architecture files src/powertrains/pt_<arch>.c.
**
** Adding an architecture: write src/powertrains/pt_<arch>.c defining a `const
** hev_pt_ops hev_pt_<arch>_ops` (eval is required; prepare, range and
** zero_store may be NULL), declare it below and add one line to the table
** in src/powertrains/powertrain.c.
*/
#ifndef HEVSIM_PT_INTERNAL_H
#define HEVSIM_PT_INTERNAL_H

#include <string.h>

#include "hevsim/numerics.h"
#include "hevsim/powertrain.h"
#include "hevsim/vehicle.h"

typedef struct hev_pt_ops {
    hev_arch arch;
    /* Checks the components this architecture needs and precomputes what
    ** eval uses (called by hev_vehicle_prepare after the common part). */
    hev_status (*prepare)(hev_vehicle *veh, hev_error *err);
    hev_status (*eval)(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                       double p_engine, hev_eval *ev);
    hev_status (*range)(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                        double *pmin, double *pmax);
    double (*zero_store)(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d);
    /* Stepped gearbox: the controller's schedule and callbacks (powertrain.h,
    ** hev_pt_shift_inputs); NULL without a gearbox. */
    hev_status (*shift_inputs)(const hev_vehicle *veh, bool engine_on, hev_shift_def *sh,
                               hev_shift_input *in);
    /* What a step memo may hold (powertrain.h, hev_pt_step_memo):
    ** PT_MEMO_NONE; PT_MEMO_PURE: zero_store depends on the demand alone
    ** (eval takes its engine-off point through hev_pt_step_slot);
    ** PT_MEMO_PROPELLING: so do zero_store and the traction motor's point
    ** while the demand propels (hev_pt_motor_drive takes it) */
    int step_memo;
} hev_pt_ops;

enum { PT_MEMO_NONE, PT_MEMO_PURE, PT_MEMO_PROPELLING };

extern const hev_pt_ops hev_pt_conventional_ops; /* pt_conventional.c */
extern const hev_pt_ops hev_pt_series_ops;       /* pt_series.c */
extern const hev_pt_ops hev_pt_bev_ops;          /* pt_bev.c */
extern const hev_pt_ops hev_pt_power_split_ops; /* pt_power_split.c */
extern const hev_pt_ops hev_pt_parallel_ops;    /* pt_parallel.c */
extern const hev_pt_ops hev_pt_ideal_parallel_ops; /* pt_ideal_parallel.c */
extern const hev_pt_ops hev_pt_p2_ops;          /* pt_p2.c */

/* The ops of an architecture, NULL when not implemented. */
const hev_pt_ops *hev_pt_ops_for(hev_arch arch);

/* ---- shared helpers (powertrain.c) ------------------------------------- */

/* Clears ev (feasible = true, everything 0, engine off). Inline: the
** memset of a known size becomes a few stores instead of a call. */
static inline void hev_pt_eval_clear(hev_eval *ev)
{
    memset(ev, 0, sizeof *ev);
    ev->feasible = true;
}

/*
** The step memo slot of st for demand d (powertrain.h, hev_pt_step_memo):
** NULL without one or when the slot holds entries of another demand (a step
** that fell behind its trace evaluates other demands); an empty slot is
** taken for d.
*/
static inline hev_pt_step_memo *hev_pt_step_slot_of(hev_pt_memo *memo, const hev_demand *d)
{
    hev_pt_step_memo *m = memo ? memo->step : NULL;
    if (!m)
        return NULL;
    if (m->have == 0) {
        m->d = *d;
        return m;
    }
    return memcmp(&m->d, d, sizeof *d) == 0 ? m : NULL; /* 8 doubles: no padding */
}

static inline hev_pt_step_memo *hev_pt_step_slot(const hev_pt_state *st, const hev_demand *d)
{
    return hev_pt_step_slot_of(st->memo, d);
}

/*
** The motor's envelope at speed w (hev_motor_max_torque, regen: _regen_),
** through the memo m (NULL: just the look-up): held values for the same
** motor and the same speed bits are returned, anything else is looked up
** and held (a new motor or speed replaces the entry).
*/
static inline double hev_pt_memo_envelope(hev_pt_memo *m, const hev_motor_def *mot, double w,
                                          bool regen)
{
    if (!m)
        return regen ? hev_motor_max_regen_torque(mot, w) : hev_motor_max_torque(mot, w);
    const unsigned long long bits = hev_double_bits(w);
    if (m->motor != mot || m->w != bits) {
        m->motor = mot;
        m->w = bits;
        m->have = 0;
    }
    if (regen) {
        if (!(m->have & 2u)) {
            m->t_regen = hev_motor_max_regen_torque(mot, w);
            m->have |= 2u;
        }
        return m->t_regen;
    }
    if (!(m->have & 1u)) {
        m->t_max = hev_motor_max_torque(mot, w);
        m->have |= 1u;
    }
    return m->t_max;
}

/*
** Runs the engine at speed w (rad/s) delivering load torque tau_load (N*m)
** to what it drives (generator, gearbox): adds its own mechanical
** accessories (hev_engine_access_torque) to the map torque, looks up fuel
** and emissions hot, and fills ev's engine fields, fuel, emissions, CO2,
** loss.engine and adds the accessory power to loss.accessory. Returns the
** HEV_LOOKUP_* flags (INFEASIBLE: fuel not defined there; ev untouched).
** The rate look-up goes through memo->rates (memo or its rates NULL: none;
** a hit is the computed value).
*/
unsigned hev_pt_engine_run(const hev_vehicle *veh, hev_pt_memo *memo, double w, double tau_load,
                           hev_eval *ev);
/* Engine speed on the operating line for a load power p (W). */
double hev_pt_op_speed(const hev_vehicle *veh, double p);

/*
** Traction / regeneration through one motor geared to the final drive
** (series, BEV): fills mot_* fields, p_mot_elec, wheel/brake forces,
** loss.motor, loss.final_drive, loss.friction_brake, shortfall for the
** requested wheel force at the demand's wheel speed. regen_elec_max (W,
** >= 0) bounds the electrical power regen may feed to the bus. ev must come
** cleared (hev_pt_eval_clear; loss.accessory may be set): the point is then
** the same for the same inputs, and memo (NULL: none) holds it for the
** step's other evaluations (powertrain.h, hev_pt_drive_memo).
*/
void hev_pt_motor_drive(const hev_vehicle *veh, hev_pt_memo *memo, const hev_demand *d,
                        double regen_elec_max, hev_eval *ev);
/* Reduces the motor's traction torque so that its electrical draw is at
** most p_elec_max (W; 0 torque when p_elec_max < 0) and recomputes the
** dependent fields. A regenerating motor is left as it is (only flagged):
** less regen would draw more. */
void hev_pt_motor_limit_draw(const hev_vehicle *veh, const hev_demand *d, double p_elec_max,
                             hev_eval *ev);

/* The shift controller's input for a powertrain (hev_pt_shift_inputs): all
** zero but the load-rate source, a locked converter (s_r 1) and the
** maximum-torque callbacks (either may be NULL), both with ctx veh. */
void hev_pt_shift_input_set(hev_shift_input *in, hev_shift_source source, hev_tmax_fn eng,
                            hev_tmax_fn mot, const hev_vehicle *veh);
/* The controller's rules (shift.h, Eqs. 3.80-3.82) for one step from
** (st->gear, st->gear_time) with schedule sh and input in (its w_out and
** tau_in set here: the final-drive input w_fd and the gearbox input torque
** of tau_fd > 0 in the current gear): the gear for the step. */
int hev_pt_rule_gear(const hev_vehicle *veh, const hev_pt_state *st, const hev_demand *d,
                     const hev_shift_def *sh, hev_shift_input *in, double w_fd, double tau_fd);

/* Opens the evaluation of a hybrid whose store feeds one traction motor and
** the accessories (parallel, P2): ev cleared, the accessory load booked, the
** engine request p_engine capped at the engine's maximum (flagged as an
** infeasible engine limit); returns the request to use. */
double hev_pt_hybrid_begin(const hev_vehicle *veh, double p_engine, hev_eval *ev);
/* Closes it: the store's terminal power from the bus balance p_mot_elec +
** P_acc + p_batt = 0, flagged (infeasible) beyond the store's limits. */
void hev_pt_hybrid_close(const hev_vehicle *veh, const hev_pt_state *st, hev_eval *ev);

/* The gear k adjusted for the step (a quasi-static run's own shifts): up
** while the gearbox input would turn faster than sh->w_in_max, whatever the
** time in gear; then down while gear k cannot carry the final-drive torque
** tau_fd at w_fd (tmax at the input speed, ctx veh) and the lower gear
** keeps the input within w_in_max. */
int hev_pt_gear_adjust(const hev_vehicle *veh, const hev_shift_def *sh, int k, double w_fd,
                       double tau_fd, hev_tmax_fn tmax);

/* Sets ev->mode from the filled fields (and d). */
void hev_pt_classify(const hev_demand *d, hev_eval *ev);

#endif /* HEVSIM_PT_INTERNAL_H */
