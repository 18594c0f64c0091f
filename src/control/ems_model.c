/* ems_model.c - reduced (R-int) store model for ECMS and DP (ems_model.h). */
#include "control/ems_model.h"

#include <math.h>

/* Largest discharge / charge power of a source V_oc with resistance R under
** a current limit i_max and a terminal-voltage limit. */
static double p_dis_limit(double voc, double r, double i_max, double v_min)
{
    double i = i_max;
    if (r > 0.0) {
        double i_v = (voc - v_min) / r; /* V_t = V_oc - i R >= v_min */
        double i_mpp = 0.5 * voc / r;  /* maximum-power point */
        if (i_v < i)
            i = i_v;
        if (i_mpp < i)
            i = i_mpp;
    }
    if (!(i > 0.0))
        return 0.0;
    return i * (voc - i * r);
}

static double p_chg_limit(double voc, double r, double i_max, double v_max)
{
    double i = i_max;
    if (r > 0.0) {
        double i_v = (v_max - voc) / r; /* V_t = V_oc + i R <= v_max */
        if (i_v < i)
            i = i_v;
    }
    if (!(i > 0.0))
        return 0.0;
    return i * (voc + i * r);
}

/* Step-average factor of the RC branch's free response over dt. */
static double rc_avg_factor(double r_dyn, double c_dyn, double dt)
{
    double tau = r_dyn * c_dyn;
    if (!(tau > 0.0) || !(dt > 0.0))
        return 1.0;
    double x = dt / tau;
    return x < 1e-8 ? 1.0 - 0.5 * x : -expm1(-x) / x;
}

void hev_store_pt_at(const hev_store *s, double soc, double dt, double v_bus, hev_store_pt *pt)
{
    pt->soc = soc;
    double sc = soc < 0.0 ? 0.0 : (soc > 1.0 ? 1.0 : soc);
    if (s->kind == HEV_STORE_BATTERY) {
        const hev_battery_def *d = &s->def.battery;
        double temp = s->state.battery.temperature;
        hev_battery_params pc, pd;
        hev_battery_params_at(d, sc, temp, true, &pc);
        hev_battery_params_at(d, sc, temp, false, &pd);
        double vmin, vmax, ic, id;
        hev_battery_voltage_limits(d, &vmin, &vmax);
        hev_battery_current_max(d, &ic, &id);
        /* V_dyn0 from the bus voltage at zero current (V_oc of the set the
        ** battery uses at I = 0: charge set when V_dyn > 0) */
        double vdyn = 0.0;
        if (v_bus > 0.0)
            vdyn = v_bus > pc.v_oc ? v_bus - pc.v_oc : v_bus - pd.v_oc;
        double fc = rc_avg_factor(pc.r_dyn, pc.c_dyn, dt), fd = rc_avg_factor(pd.r_dyn, pd.c_dyn, dt);
        pt->v_oc_c = pc.v_oc;
        pt->v_oc_d = pd.v_oc;
        pt->b_c = pc.v_oc + fc * vdyn;
        pt->b_d = pd.v_oc + fd * vdyn;
        pt->r_c = pc.r_ohm + pc.r_dyn * (1.0 - fc);
        pt->r_d = pd.r_ohm + pd.r_dyn * (1.0 - fd);
        pt->eta_c = pc.eta;
        pt->k_c = pc.eta / pc.cap_c;
        pt->k_d = 1.0 / pd.cap_c;
        pt->p_chg_max = p_chg_limit(pt->b_c, pt->r_c, ic, vmax);
        pt->p_dis_max = p_dis_limit(pt->b_d, pt->r_d, id, vmin);
    } else {
        const hev_ultracap_def *d = &s->def.ultracap;
        double vmin, vmax;
        hev_ultracap_voltage_limits(d, &vmin, &vmax);
        double vc = sqrt(vmin * vmin + sc * (vmax * vmax - vmin * vmin));
        double r = hev_ultracap_esr(d), imax = hev_ultracap_current_max(d);
        double e = hev_ultracap_usable_energy(d);
        pt->v_oc_c = pt->v_oc_d = pt->b_c = pt->b_d = vc;
        pt->r_c = pt->r_d = r;
        pt->eta_c = 1.0;
        pt->k_c = pt->k_d = vc / e;
        pt->p_chg_max = p_chg_limit(vc, r, imax, vmax);
        pt->p_dis_max = p_dis_limit(vc, r, imax, vmin);
    }
}

int hev_store_pt_power(const hev_store_pt *pt, double p, double dt, double *current,
                       double *p_chem, double *dsoc)
{
    int ok = 1;
    if (p > pt->p_chg_max) {
        p = pt->p_chg_max;
        ok = 0;
    } else if (-p > pt->p_dis_max) {
        p = -pt->p_dis_max;
        ok = 0;
    }
    double b, r, k, voc, eta;
    if (p >= 0.0) {
        b = pt->b_c;
        r = pt->r_c;
        k = pt->k_c;
        voc = pt->v_oc_c;
        eta = pt->eta_c;
    } else {
        b = pt->b_d;
        r = pt->r_d;
        k = pt->k_d;
        voc = pt->v_oc_d;
        eta = 1.0;
    }
    /* Eqs. 3.37-3.41 averaged over the step (b = V_oc + f*V_dyn0, r = R_eff):
    ** P = (b + r*I)*I, solved for I */
    double disc = b * b + 4.0 * r * p; /* >= 0 below the maximum-power point */
    if (disc < 0.0)
        disc = 0.0;
    double i = 2.0 * p / (b + sqrt(disc)); /* stable root of R I^2 + b I - P = 0 */
    *current = i;
    *p_chem = voc * eta * i;
    *dsoc = k * i * dt; /* Eq. 3.43: k = eta / capacity in coulombs (battery) */
    return ok;
}

void hev_ems_soc_window(const hev_vehicle *veh, double *soc_min, double *soc_max)
{
    double lo = veh->soc_min, hi = veh->soc_max, slo = 0.0, shi = 1.0;
    if (veh->store.kind == HEV_STORE_BATTERY) {
        slo = veh->store.def.battery.soc_min;
        shi = veh->store.def.battery.soc_max;
    }
    if (lo < slo + HEV_EMS_STORE_MARGIN)
        lo = slo + HEV_EMS_STORE_MARGIN;
    if (hi > shi - HEV_EMS_STORE_MARGIN)
        hi = shi - HEV_EMS_STORE_MARGIN;
    if (!(hi > lo)) { /* degenerate: keep the vehicle's */
        lo = veh->soc_min;
        hi = veh->soc_max;
    }
    *soc_min = lo;
    *soc_max = hi;
}

void hev_ems_check_store(const hev_pt_state *pst, hev_eval *ev)
{
    double dis = pst->p_store_discharge_max, chg = pst->p_store_charge_max;
    if (ev->p_batt < -(dis * (1.0 + 1e-9) + 1e-6) || ev->p_batt > chg * (1.0 + 1e-9) + 1e-6) {
        ev->feasible = false;
        ev->flags |= HEV_PT_STORE_LIMIT | HEV_EMS_BEYOND_STORE;
    }
}

int hev_ems_admissible(const hev_eval *ev, int n, int *adm)
{
    const unsigned miss = HEV_PT_MOTOR_LIMIT | HEV_PT_SHORTFALL | HEV_PT_MAP_EXTRAPOLATED;
    double smin = INFINITY, smin_any = INFINITY;
    int count = 0;
    for (int i = 0; i < n; ++i) {
        adm[i] = ev[i].feasible ? 1 : 0;
        count += adm[i];
        if (ev[i].feasible || ev[i].flags == ~0u || (ev[i].flags & HEV_EMS_BEYOND_STORE) ||
            !isfinite(ev[i].fuel_kg_s) || !isfinite(ev[i].p_batt))
            continue;
        if ((ev[i].flags & ~miss) == 0 && ev[i].shortfall_force < smin)
            smin = ev[i].shortfall_force;
        if (ev[i].shortfall_force < smin_any)
            smin_any = ev[i].shortfall_force;
    }
    if (count > 0)
        return count;
    /* the smallest miss; among those, the misses due to the motor alone if
    ** one is (a motor-only miss larger than the smallest is not taken) */
    const double lim = smin_any * (1.0 + 1e-9) + 1e-6;
    if (!isfinite(lim))
        return 0;
    const int any = !(smin <= lim);
    for (int i = 0; i < n; ++i) {
        if (ev[i].feasible || ev[i].flags == ~0u || (ev[i].flags & HEV_EMS_BEYOND_STORE) ||
            !isfinite(ev[i].fuel_kg_s) || !isfinite(ev[i].p_batt))
            continue;
        if ((any || (ev[i].flags & ~miss) == 0) && ev[i].shortfall_force <= lim) {
            adm[i] = 1;
            ++count;
        }
    }
    return count;
}
