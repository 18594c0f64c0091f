/*
** motor_internal.h - private: the motor's blank definition, shared by the
** model (motor.c) and its file reader (motor_io.c, in the io layer), which
** starts from it.
*/
#ifndef HEV_MOTOR_INTERNAL_H
#define HEV_MOTOR_INTERNAL_H

#include "hevsim/motor.h"

/* eta_floor of a blank definition (and of a zeroed one a reader is given). */
#define HEV_MOTOR_ETA_FLOOR_DEFAULT 0.05

/* A definition with every field zero but eta_floor (no tables, no fit). */
hev_motor_def hev_motor_def_blank(void);

#endif /* HEV_MOTOR_INTERNAL_H */
