/* planetary.c - planetary gear set and Table 3.4 clutch modes (see planetary.h). */
#include "hevsim/planetary.h"

#include <math.h>
#include <stddef.h>


hev_planetary_def hev_planetary_def_default(void)
{
    hev_planetary_def d;
    d.n_sun = 30.0;
    d.n_ring = 78.0;
    d.mesh_eff = 1.0;
    d.j_sun = 0.0;
    d.j_carrier = 0.0;
    d.j_ring = 0.0;
    d.v_still = 0.1;
    return d;
}

hev_status hev_planetary_def_validate(const hev_planetary_def *d, hev_error *err)
{
    if (!(d->n_sun > 0.0 && isfinite(d->n_sun)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "n_sun", "must be > 0 (got %g)",
                             d->n_sun);
    if (!(d->n_ring > d->n_sun && isfinite(d->n_ring)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "n_ring",
                             "must be larger than n_sun = %g (got %g)", d->n_sun, d->n_ring);
    if (!(d->mesh_eff > 0.0 && d->mesh_eff <= 1.0))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "mesh_efficiency",
                             "must be in (0, 1] (got %g)", d->mesh_eff);
    if (!(d->j_sun >= 0.0 && isfinite(d->j_sun)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "j_sun_kgm2", "must be >= 0");
    if (!(d->j_carrier >= 0.0 && isfinite(d->j_carrier)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "j_carrier_kgm2", "must be >= 0");
    if (!(d->j_ring >= 0.0 && isfinite(d->j_ring)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "j_ring_kgm2", "must be >= 0");
    if (!(d->v_still > 0.0 && isfinite(d->v_still)))
        return hev_error_set(err, HEV_ERR_VALUE, NULL, 0, 0, "v_still_mps", "must be > 0");
    return HEV_OK;
}

/* ---- kinematics and statics (Eqs. 3.50-3.51) ---------------------------- */

double hev_pg_residual(const hev_planetary_def *d, double w_s, double w_c, double w_r)
{
    return d->n_sun * w_s + d->n_ring * w_r - (d->n_sun + d->n_ring) * w_c;
}

double hev_pg_sun_speed(const hev_planetary_def *d, double w_c, double w_r)
{
    return ((d->n_sun + d->n_ring) * w_c - d->n_ring * w_r) / d->n_sun;
}

double hev_pg_carrier_speed(const hev_planetary_def *d, double w_s, double w_r)
{
    return (d->n_sun * w_s + d->n_ring * w_r) / (d->n_sun + d->n_ring);
}

double hev_pg_ring_speed(const hev_planetary_def *d, double w_s, double w_c)
{
    return ((d->n_sun + d->n_ring) * w_c - d->n_sun * w_s) / d->n_ring;
}

void hev_pg_torques_from_carrier(const hev_planetary_def *d, double tau_c, double *tau_s,
                                 double *tau_r)
{
    double nt = d->n_sun + d->n_ring;
    if (tau_s)
        *tau_s = -d->n_sun / nt * tau_c;
    if (tau_r)
        *tau_r = -d->n_ring / nt * tau_c;
}

/* ---- Table 3.4 ------------------------------------------------------------ */

static const struct {
    const char *name;
    hev_pg_clutch clutch;
    hev_pg_signs signs; /* motor, engine, tx input */
} mode_table[HEV_PG_MODE_COUNT] = {
    {"regen", HEV_PG_CLUTCH_011, {-1, 0, +1}},
    {"ev", HEV_PG_CLUTCH_011, {+1, 0, -1}},
    {"engine_only", HEV_PG_CLUTCH_101, {0, +1, -1}},
    {"cranking", HEV_PG_CLUTCH_110, {+1, -1, 0}},
    {"stationary_charge", HEV_PG_CLUTCH_110, {-1, +1, 0}},
    {"hybrid_drive", HEV_PG_CLUTCH_111, {+1, +1, -1}},
    {"engine_charge", HEV_PG_CLUTCH_111, {-1, +1, -1}},
};

static bool mode_ok(hev_pg_mode m)
{
    return (int)m >= 0 && m < HEV_PG_MODE_COUNT;
}

hev_pg_clutch hev_pg_mode_clutch(hev_pg_mode m)
{
    return mode_ok(m) ? mode_table[m].clutch : HEV_PG_CLUTCH_111;
}

const char *hev_pg_mode_name(hev_pg_mode m)
{
    return mode_ok(m) ? mode_table[m].name : "invalid";
}

hev_pg_signs hev_pg_mode_signs(hev_pg_mode m)
{
    hev_pg_signs z = {0, 0, 0};
    return mode_ok(m) ? mode_table[m].signs : z;
}

/* Power a source puts on its way to the driven shaft after the mesh:
** eff*P when the source drives, P/eff when it is driven. */
static double through_mesh(double eff, double p)
{
    return p > 0.0 ? eff * p : p / eff;
}

/* Torque factor matching through_mesh for a single path. */
static double mesh_factor(double eff, double p)
{
    return p > 0.0 ? eff : 1.0 / eff;
}

static int sign_tol(double v, double tol)
{
    return v > tol ? 1 : (v < -tol ? -1 : 0);
}

static void finish_signs(hev_pg_result *r)
{
    double scale = fabs(r->p_eng) + fabs(r->p_mot) + fabs(r->p_tx);
    double tol = 1e-9 * scale + 1e-12;
    r->signs.mot = sign_tol(r->p_mot, tol);
    r->signs.eng = sign_tol(r->p_eng, tol);
    r->signs.tx = -sign_tol(r->p_tx, tol);
    hev_pg_signs want = mode_table[r->mode].signs;
    r->signs_ok = (r->signs.mot == 0 || r->signs.mot == want.mot) &&
                  (r->signs.eng == 0 || r->signs.eng == want.eng) &&
                  (r->signs.tx == 0 || r->signs.tx == want.tx);
}

static bool finite_input(const hev_pg_input *in)
{
    return isfinite(in->w_eng) && isfinite(in->tau_eng) && isfinite(in->j_eng) &&
           isfinite(in->w_mot) && isfinite(in->tau_mot) && isfinite(in->j_mot) &&
           isfinite(in->j_tx_shaft) && isfinite(in->j_eng_shaft) && isfinite(in->v_vehicle);
}

hev_status hev_pg_eval(const hev_planetary_def *d, const hev_pg_input *in, hev_pg_result *r)
{
    *r = (hev_pg_result){0};
    r->mode = mode_ok(in->mode) ? in->mode : HEV_PG_HYBRID_DRIVE;
    r->clutch = mode_table[r->mode].clutch;
    r->w_eng = isfinite(in->w_eng) ? in->w_eng : 0.0;
    r->w_mot = isfinite(in->w_mot) ? in->w_mot : 0.0;
    if (!mode_ok(in->mode) || !finite_input(in))
        return HEV_ERR_ARG;

    const double ns = d->n_sun, nr = d->n_ring, nt = ns + nr, eff = d->mesh_eff;
    switch (r->clutch) {
    case HEV_PG_CLUTCH_011: {
        /* Eqs. 3.52-3.54: carrier held, motor on the sun, ring drives tx. */
        r->w_sun = in->w_mot;
        r->w_carrier = 0.0;
        r->w_ring = -(ns / nr) * in->w_mot;
        r->tau_mot = in->tau_mot;
        r->p_mot = in->tau_mot * in->w_mot;
        r->w_tx = r->w_ring;
        r->tau_tx = -(nr / ns) * in->tau_mot * mesh_factor(eff, r->p_mot);
        r->p_tx = r->tau_tx * r->w_tx;
        r->p_loss = r->p_mot - r->p_tx;
        r->w_out = r->w_tx;
        r->tau_out = r->tau_tx;
        r->j_out = (nr / ns) * (nr / ns) * (in->j_mot + d->j_sun) + d->j_ring + in->j_tx_shaft;
        break;
    }
    case HEV_PG_CLUTCH_101: {
        /* Eqs. 3.55-3.57: sun held, engine on the carrier, ring drives tx. */
        r->w_sun = 0.0;
        r->w_carrier = in->w_eng;
        r->w_ring = (nt / nr) * in->w_eng;
        r->tau_eng = in->tau_eng;
        r->p_eng = in->tau_eng * in->w_eng;
        r->w_tx = r->w_ring;
        r->tau_tx = (nr / nt) * in->tau_eng * mesh_factor(eff, r->p_eng);
        r->p_tx = r->tau_tx * r->w_tx;
        r->p_loss = r->p_eng - r->p_tx;
        r->w_out = r->w_tx;
        r->tau_out = r->tau_tx;
        /* energy: (w_eng/w_tx)^2 = (nr/nt)^2 (the seed prints (r_S/(r_R+r_S))^2) */
        r->j_out = (nr / nt) * (nr / nt) * (in->j_eng + d->j_carrier) + d->j_ring +
                   in->j_tx_shaft;
        break;
    }
    case HEV_PG_CLUTCH_110: {
        /* Eqs. 3.58-3.60: ring held, motor on the sun drives/absorbs the engine. */
        r->w_sun = in->w_mot;
        r->w_ring = 0.0;
        r->w_carrier = (ns / nt) * in->w_mot;
        r->w_eng = r->w_carrier;
        r->tau_mot = in->tau_mot;
        r->p_mot = in->tau_mot * in->w_mot;
        r->w_out = r->w_eng;
        r->tau_out = (nt / ns) * in->tau_mot * mesh_factor(eff, r->p_mot);
        /* the engine balances the delivered torque in steady state */
        r->tau_eng = -r->tau_out;
        r->p_eng = r->tau_eng * r->w_eng;
        r->p_tx = 0.0;
        r->p_loss = r->p_mot + r->p_eng;
        /* energy: (w_mot/w_eng)^2 = (nt/ns)^2 (the seed prints (r_S/(r_R+r_S))^2) */
        r->j_out = (nt / ns) * (nt / ns) * (in->j_mot + d->j_sun) + d->j_carrier +
                   in->j_eng_shaft;
        break;
    }
    case HEV_PG_CLUTCH_111: {
        /* Eqs. 3.61-3.64: engine on the carrier, motor on the sun, ring drives tx. */
        r->w_sun = in->w_mot;
        r->w_carrier = in->w_eng;
        r->w_ring = hev_pg_ring_speed(d, in->w_mot, in->w_eng);
        r->tau_eng = in->tau_eng;
        r->tau_mot = in->tau_mot;
        r->p_eng = in->tau_eng * in->w_eng;
        r->p_mot = in->tau_mot * in->w_mot;
        r->w_tx = r->w_ring;
        double p_tx = through_mesh(eff, r->p_eng) + through_mesh(eff, r->p_mot);
        r->p_loss = r->p_eng + r->p_mot - p_tx;
        if (fabs(r->w_tx) >= 1e-9) {
            r->tau_tx = p_tx / r->w_tx; /* Eq. 3.62 */
        } else {
            r->tau_tx = (nr / nt) * in->tau_eng * mesh_factor(eff, r->p_eng);
        }
        r->p_tx = r->tau_tx * r->w_tx;
        r->w_out = r->w_tx;
        r->tau_out = r->tau_tx;
        r->j_out = (nr / nt) * (nr / nt) * (in->j_eng + d->j_carrier) +
                   (nr / ns) * (nr / ns) * (in->j_mot + d->j_sun) + d->j_ring + in->j_tx_shaft;
        r->balance_residual = in->tau_mot + ns / nt * in->tau_eng;
        break;
    }
    }
    finish_signs(r);
    if (r->clutch == HEV_PG_CLUTCH_110 && fabs(in->v_vehicle) > d->v_still)
        return HEV_ERR_MODE; /* clutch 3 open / cranking while the vehicle moves */
    if (!r->signs_ok)
        return HEV_ERR_MODE;
    return HEV_OK;
}

static hev_pg_input input_111(double w_eng, double tau_eng, double w_mot, double tau_mot)
{
    hev_pg_input in = {0};
    in.w_eng = w_eng;
    in.tau_eng = tau_eng;
    in.w_mot = w_mot;
    in.tau_mot = tau_mot;
    return in;
}

hev_status hev_pg_hybrid_split(const hev_planetary_def *d, double w_tx, double tau_tx,
                               double w_eng, double tau_eng, hev_pg_result *out)
{
    *out = (hev_pg_result){0};
    if (!isfinite(w_tx) || !isfinite(tau_tx) || !isfinite(w_eng) || !isfinite(tau_eng))
        return HEV_ERR_ARG;
    const double eff = d->mesh_eff, nt = d->n_sun + d->n_ring;
    double w_mot = hev_pg_sun_speed(d, w_eng, w_tx);
    double p_eng = tau_eng * w_eng;
    /* Eq. 3.61 solved for the motor: p_tx = m(p_eng) + m(p_mot), m = through_mesh */
    double rest = tau_tx * w_tx - through_mesh(eff, p_eng);
    double p_mot = rest > 0.0 ? rest / eff : rest * eff;
    double tau_mot;
    if (fabs(w_mot) >= 1e-6) {
        tau_mot = p_mot / w_mot;
    } else {
        double scale = fabs(p_eng) + fabs(tau_tx * w_tx) + 1e-12;
        if (fabs(p_mot) > 1e-9 * scale) {
            out->w_mot = w_mot;
            out->w_eng = w_eng;
            out->w_tx = w_tx;
            return HEV_ERR_INFEASIBLE;
        }
        tau_mot = -d->n_sun / nt * tau_eng; /* at the mechanical point: static reaction */
    }
    hev_pg_input in = input_111(w_eng, tau_eng, w_mot, tau_mot);
    in.mode = p_mot > 0.0 ? HEV_PG_HYBRID_DRIVE : HEV_PG_ENGINE_CHARGE;
    return hev_pg_eval(d, &in, out);
}

hev_status hev_pg_hybrid_static(const hev_planetary_def *d, double w_tx, double tau_tx,
                                double w_eng, hev_pg_result *out)
{
    *out = (hev_pg_result){0};
    if (!isfinite(w_tx) || !isfinite(tau_tx) || !isfinite(w_eng))
        return HEV_ERR_ARG;
    const double ns = d->n_sun, nr = d->n_ring;
    double w_mot = hev_pg_sun_speed(d, w_eng, w_tx);
    double tau_eng = (ns + nr) / nr * tau_tx;
    double tau_mot = -ns / nr * tau_tx;
    hev_pg_input in = input_111(w_eng, tau_eng, w_mot, tau_mot);
    in.mode = tau_mot * w_mot > 0.0 ? HEV_PG_HYBRID_DRIVE : HEV_PG_ENGINE_CHARGE;
    /* the static balance is exact for a lossless set; with mesh losses the
       power sum of Eq. 3.61 applies the efficiency on top */
    return hev_pg_eval(d, &in, out);
}
