/*
** hevsim.h - umbrella header of libhevsim.
** Layers: numerics -> components -> powertrains -> control -> simulation -> io.
*/
#ifndef HEVSIM_HEVSIM_H
#define HEVSIM_HEVSIM_H

#include "hevsim/status.h"
#include "hevsim/units.h"
#include "hevsim/numerics.h"
#include "hevsim/table.h"
#include "hevsim/io.h"
#include "hevsim/csv.h"
#include "hevsim/check.h"
/* components (each module adds its header here) */
#include "hevsim/motor.h"
#include "hevsim/store_out.h"
#include "hevsim/battery.h"
#include "hevsim/ultracap.h"
#include "hevsim/store.h"
#include "hevsim/engine.h"
#include "hevsim/planetary.h"
#include "hevsim/torque_converter.h"
#include "hevsim/gearbox.h"
#include "hevsim/shift.h"
#include "hevsim/ecvt.h"
#include "hevsim/cycle.h"
#include "hevsim/driveline.h"
#include "hevsim/body.h"
#include "hevsim/brakes.h"
#include "hevsim/driver.h"

#include "hevsim/chemistry.h"
#include "hevsim/hppc.h"
/* powertrains, control, simulation */
#include "hevsim/powertrain.h"
#include "hevsim/ems_params.h" /* the strategy's parameters a vehicle file holds */
#include "hevsim/vehicle.h"
#include "hevsim/ems.h"
#include "hevsim/results.h"
#include "hevsim/sim.h"
#include "hevsim/dp.h"          /* control: generic SOC-grid DP */
#include "hevsim/ems_opt.h"     /* control: ECMS and DP strategies */
#include "hevsim/soc_correct.h" /* control: SOC-corrected fuel economy */

#endif /* HEVSIM_HEVSIM_H */
