/*
** ecvt.h - one-mode input-split ECVT (seed Sections 2.4, 3.5.1, Figs. 2.16,
** 3.30): engine on the carrier, MG1 on the sun, ring on the output shaft
** with MG2 (through an optional reduction mg2_ratio = w_MG2/w_ring), then a
** final drive (w_ring = fd_ratio * w_wheel).
**
** Kinematics (Eq. 3.50): w_MG1 = ((N_S+N_R)*w_eng - N_R*w_ring)/N_S.
** Steady lossless torque balance of the set (engine torque tau_eng > 0):
**   tau_MG1      = -N_S/(N_S+N_R) * tau_eng   (MG1 shaft torque, reacts)
**   tau_ring_pg  =  N_R/(N_S+N_R) * tau_eng   (delivered to the ring/output)
**   tau_MG2      = (tau_ring_demand - tau_ring_pg) / mg2_ratio
** Power paths: P_eng = P_mech + P_split with
**   P_mech  = tau_ring_pg*w_ring  (mechanical path, through the gears)
**   P_split = -P_MG1_shaft        (into MG1 = electrical path; < 0 when MG1
**                                  motors: power recirculation)
**   elec_share = P_split / P_eng
** Sign conventions: machine torque > 0 along its positive rotation; shaft
** power P = tau*w > 0 motoring; electrical power > 0 drawn from the bus;
** battery terminal power p_batt > 0 CHARGES:
**   p_batt = -(P_MG1_elec + P_MG2_elec)   (no auxiliaries here).
** Modes (classification rule, docs/ecvt.md): ELECTRIC (engine off: w_eng = 0
** and tau_eng = 0), SERIES (engine on, |w_ring| <= w_still: all engine power
** through MG1), POWER_SPLIT (engine on, MG1 generating, P_MG1 < 0),
** LOAD_SHARING (engine on, MG1 not generating: ICE + MG2 propel; includes the
** mechanical point w_MG1 = 0 and MG1 motoring).
*/
#ifndef HEVSIM_ECVT_H
#define HEVSIM_ECVT_H

#include <stdbool.h>

#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Electrical power (W, > 0 drawn from the bus) of a machine at shaft torque
** tau (N*m) and speed w (rad/s), e.g. a wrapper of hev_motor_elec_power. */
typedef double (*hev_elec_power_fn)(const void *ctx, double tau, double w);

typedef struct hev_ecvt_def {
    double n_sun;        /* sun teeth N_S, > 0 */
    double n_ring;       /* ring teeth N_R, > N_S */
    double fd_ratio;     /* ring speed / wheel speed (final drive incl. counter gears), > 0 */
    double fd_eta;       /* final drive efficiency, (0, 1], by power direction */
    double mg2_ratio;    /* MG2 speed / ring speed, > 0 (1 = MG2 on the ring, seed) */
    double wheel_radius; /* m, > 0: only for speed conversions in reports/examples */
    double w_still;      /* ring speed treated as standstill, rad/s, > 0 */
} hev_ecvt_def;

/* Prius-like preset data/ecvt/prius_like.yaml, built in: N_S 30, N_R 78,
** fd 3.267, mg2_ratio 2.636, fd_eta 1, wheel radius 0.30 m (sources there). */
hev_ecvt_def hev_ecvt_def_default(void);
hev_status hev_ecvt_def_validate(const hev_ecvt_def *def, hev_error *err);
/* Reads a file of kind `ecvt`. */
hev_status hev_ecvt_def_load(const char *path, hev_ecvt_def *def, hev_error *err);

typedef enum hev_ecvt_mode {
    HEV_ECVT_ELECTRIC = 0,
    HEV_ECVT_LOAD_SHARING,
    HEV_ECVT_SERIES,
    HEV_ECVT_POWER_SPLIT
} hev_ecvt_mode;
const char *hev_ecvt_mode_name(hev_ecvt_mode m);

/* MG1 speed command that holds the engine at w_eng for a ring speed w_ring
** (Eq. 3.50), rad/s. */
double hev_ecvt_mg1_speed(const hev_ecvt_def *def, double w_eng, double w_ring);

/* How the machines' electrical power is obtained: a callback per machine, or
** (callback NULL) a constant efficiency: P_elec = P/eta motoring, P*eta
** generating. */
typedef struct hev_ecvt_machines {
    hev_elec_power_fn mg1_elec; const void *mg1_ctx;
    hev_elec_power_fn mg2_elec; const void *mg2_ctx;
    double mg1_eta;  /* used when mg1_elec is NULL, (0, 1] */
    double mg2_eta;  /* used when mg2_elec is NULL, (0, 1] */
} hev_ecvt_machines;

typedef struct hev_ecvt_input {
    double w_eng;      /* engine (carrier) speed, rad/s, >= 0 */
    double tau_eng;    /* engine shaft torque, N*m */
    double w_wheel;    /* wheel speed, rad/s (the ring turns at fd_ratio*w_wheel) */
    double tau_wheel;  /* total wheel torque demand, N*m (> 0 propels) */
    bool at_ring;      /* (last field; prefer designated initializers) true:
                          w_wheel/tau_wheel are given at the RING (output
                          shaft) instead: the final drive is bypassed */
} hev_ecvt_input;

typedef struct hev_ecvt_result {
    hev_ecvt_mode mode;
    double w_eng, w_ring, w_mg1, w_mg2;    /* rad/s */
    double tau_eng, tau_mg1, tau_mg2;      /* machine shaft torques, N*m */
    double tau_ring_pg;     /* torque the set delivers to the ring, N*m */
    double tau_ring_demand; /* ring torque needed for the wheel demand, N*m */
    double p_eng;           /* W */
    double p_mech;          /* mechanical path tau_ring_pg*w_ring, W */
    double p_split;         /* electrical path -P_MG1, W */
    double elec_share;      /* p_split/p_eng (0 when p_eng = 0), - */
    double p_mg1, p_mg2;    /* shaft powers, W (> 0 motoring) */
    double p_mg1_elec, p_mg2_elec; /* W drawn from the bus */
    double p_batt;          /* battery terminal power, W, > 0 charges */
    double p_wheel;         /* tau_wheel*w_wheel, W */
    double p_fd_loss;       /* final-drive loss, W, >= 0 */
} hev_ecvt_result;

/*
** Steady solve: engine speed & torque, wheel speed & torque demand -> MG1
** speed/torque, MG2 torque, path powers, battery power. mach may be NULL
** (lossless machines). HEV_ERR_ARG for non-finite input, w_eng < 0 or a
** machine efficiency outside (0, 1].
*/
hev_status hev_ecvt_solve(const hev_ecvt_def *def, const hev_ecvt_machines *mach,
                          const hev_ecvt_input *in, hev_ecvt_result *out);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_ECVT_H */
