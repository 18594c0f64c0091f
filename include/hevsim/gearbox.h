/*
** gearbox.h - step-ratio gearbox (seed Section 3.4.3, Eqs. 3.74-3.76).
**
**   w_out   = w_in / g_r                                   (3.74)
**   tau_out = g_r * eta_gr * tau_in     engine side drives  (3.75)
**   tau_out = g_r * tau_in / eta_gr     wheels drive        (Interpretation)
**   J_out   = g_r^2 * J_in + J_gr                           (3.76)
** Interpretation of 3.75: the efficiency follows the power flow. Power flows
** from the engine side when tau_in*w_in > 0 (and, at zero speed, when
** tau_in > 0); otherwise the wheels drive and the loss is taken on the wheel
** side, so |P_out| <= |P_in| in both directions.
** Gear numbers: 1..n_gears forward, 0 = neutral (no torque passes, w_out
** given by the caller), -1 = reverse (g_r = -reverse_ratio).
*/
#ifndef HEVSIM_GEARBOX_H
#define HEVSIM_GEARBOX_H

#include "hevsim/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HEV_GEARBOX_MAX_GEARS 12

typedef struct hev_gearbox_def {
    int n_gears;                          /* forward gears, 1..HEV_GEARBOX_MAX_GEARS */
    double ratio[HEV_GEARBOX_MAX_GEARS];  /* g_r of gear k+1 (input/output speed), > 0,
                                             strictly decreasing */
    double eta[HEV_GEARBOX_MAX_GEARS];    /* efficiency of gear k+1, (0, 1] */
    double reverse_ratio;                 /* > 0 (applied as -reverse_ratio); 0 = none */
    double reverse_eta;                   /* (0, 1] */
    double j_gear;                        /* gearbox inertia J_gr at the output, kg*m^2 */
} hev_gearbox_def;

/* The preset data/transmissions/at6.yaml (ZF 6HP26 ratios), built in. */
hev_gearbox_def hev_gearbox_def_default(void);
hev_status hev_gearbox_def_validate(const hev_gearbox_def *def, hev_error *err);
/* Reads a file of kind `gearbox`. */
hev_status hev_gearbox_def_load(const char *path, hev_gearbox_def *def, hev_error *err);

/* Ratio of a gear (1..n, -1 reverse); 0 for neutral or an invalid gear. */
double hev_gearbox_ratio(const hev_gearbox_def *def, int gear);
/* Efficiency of a gear; 1 for neutral. */
double hev_gearbox_eta(const hev_gearbox_def *def, int gear);

typedef struct hev_gearbox_output {
    double w_out;   /* rad/s */
    double tau_out; /* N*m */
    double j_out;   /* kg*m^2 */
    double p_loss;  /* W, >= 0 */
} hev_gearbox_output;

/* Forward: input shaft (turbine) -> output shaft (Eqs. 3.74-3.76). Neutral:
** tau_out = 0, w_out = 0 (unknown here), j_out = J_gr. HEV_ERR_ARG for a bad
** gear or non-finite input. */
hev_status hev_gearbox_forward(const hev_gearbox_def *def, int gear, double w_in,
                               double tau_in, double j_in, hev_gearbox_output *out);
/* Backward: the input speed and torque that deliver w_out, tau_out at the
** output (same power-direction rule). Neutral: HEV_ERR_MODE. */
hev_status hev_gearbox_backward(const hev_gearbox_def *def, int gear, double w_out,
                                double tau_out, double *w_in, double *tau_in);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_GEARBOX_H */
