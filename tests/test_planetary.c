/* test_planetary.c - planetary gear set and the Table 3.4 clutch modes. */
#include "hev_test.h"

#include <float.h>
#include <string.h>

#include "hevsim/planetary.h"

#define NS 30.0
#define NR 78.0
#define NT (NS + NR)

static hev_planetary_def seed_def(void)
{
    hev_planetary_def d = hev_planetary_def_default();
    d.n_sun = NS;
    d.n_ring = NR;
    return d;
}

/* |residual| of Eq. 3.50 relative to its terms: round-off only. */
static void assert_constraint(const hev_planetary_def *d, const hev_pg_result *r)
{
    double res = hev_pg_residual(d, r->w_sun, r->w_carrier, r->w_ring);
    double scale = NS * fabs(r->w_sun) + NR * fabs(r->w_ring) + NT * fabs(r->w_carrier);
    assert_true(fabs(res) <= 4.0 * DBL_EPSILON * scale);
}

static void assert_power_conserved(const hev_pg_result *r)
{
    double scale = fabs(r->p_eng) + fabs(r->p_mot) + fabs(r->p_tx);
    assert_true(scale > 0.0);
    assert_close(r->p_eng + r->p_mot - r->p_tx, 0.0, 1e-12 * scale);
    assert_close(r->p_loss, 0.0, 1e-12 * scale);
}

/* A valid input per mode: positive vehicle speed (w_tx > 0) except 110. */
static hev_pg_input valid_input(hev_pg_mode m)
{
    hev_pg_input in;
    memset(&in, 0, sizeof in);
    in.mode = m;
    in.j_eng = 0.2;
    in.j_mot = 0.05;
    switch (m) {
    case HEV_PG_REGEN: /* ring forward at 100 rad/s -> sun at -260 rad/s */
        in.w_mot = -260.0;
        in.tau_mot = 30.0; /* p_mot = -7800 W: generating */
        in.v_vehicle = 10.0;
        break;
    case HEV_PG_EV:
        in.w_mot = -260.0;
        in.tau_mot = -39.0; /* p_mot = +10140 W */
        in.v_vehicle = 10.0;
        break;
    case HEV_PG_ENGINE_ONLY:
        in.w_eng = 200.0;
        in.tau_eng = 120.0;
        in.v_vehicle = 20.0;
        break;
    case HEV_PG_CRANKING:
        in.w_mot = 360.0;
        in.tau_mot = 20.0;
        break;
    case HEV_PG_STATIONARY_CHARGE:
        in.w_mot = 540.0;
        in.tau_mot = -25.0;
        break;
    case HEV_PG_HYBRID_DRIVE: /* sun backwards, motor torque negative: motoring */
        in.w_eng = 150.0;
        in.tau_eng = 100.0;
        in.w_mot = -80.0;
        in.tau_mot = -27.0;
        in.v_vehicle = 25.0;
        break;
    case HEV_PG_ENGINE_CHARGE:
        in.w_eng = 250.0;
        in.tau_eng = 110.0;
        in.w_mot = 200.0;
        in.tau_mot = -30.0;
        in.v_vehicle = 12.0;
        break;
    default:
        break;
    }
    return in;
}

static void constraint_and_power_every_mode(void **s)
{
    (void)s;
    hev_planetary_def d = seed_def();
    for (int m = 0; m < HEV_PG_MODE_COUNT; ++m) {
        hev_pg_input in = valid_input((hev_pg_mode)m);
        hev_pg_result r;
        hev_status st = hev_pg_eval(&d, &in, &r);
        if (st != HEV_OK)
            fail_msg("mode %s: %s", hev_pg_mode_name((hev_pg_mode)m), hev_status_str(st));
        assert_true(r.signs_ok);
        assert_constraint(&d, &r);
        assert_power_conserved(&r);
        /* Table 3.4 pattern (power into the set): observed == expected */
        hev_pg_signs w = hev_pg_mode_signs((hev_pg_mode)m);
        assert_int_equal(r.signs.mot, w.mot);
        assert_int_equal(r.signs.eng, w.eng);
        assert_int_equal(r.signs.tx, w.tx);
    }
}

/* The relations printed in Table 3.4, each written out independently. */
static void table_3_4_relations(void **s)
{
    (void)s;
    hev_planetary_def d = seed_def();
    hev_pg_result r;
    hev_pg_input in = valid_input(HEV_PG_REGEN);
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_OK);
    assert_int_equal(r.clutch, 3);
    assert_rel(r.w_sun, -(NR / NS) * r.w_ring, 1e-15);    /* w_S = -(N_R/N_S) w_R */
    assert_close(r.w_carrier, 0.0, 0.0);
    assert_rel(r.w_tx, 100.0, 1e-15);                     /* 30/78 * 260 */
    assert_rel(r.tau_tx, -(NR / NS) * 30.0, 1e-15);       /* Eq. 3.53: -78 N*m */

    in = valid_input(HEV_PG_EV);
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_OK);
    assert_rel(r.w_ring, -(NS / NR) * r.w_sun, 1e-15);    /* w_R = -(N_S/N_R) w_S */
    assert_rel(r.tau_tx, 101.4, 1e-14);                   /* -(78/30)(-39) */
    assert_rel(r.p_tx, 10140.0, 1e-14);

    in = valid_input(HEV_PG_ENGINE_ONLY);
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_OK);
    assert_int_equal(r.clutch, 5);
    assert_rel(r.w_ring, (NT / NR) * r.w_carrier, 1e-15); /* w_R = ((N_S+N_R)/N_R) w_C */
    assert_rel(r.w_tx, 200.0 * 108.0 / 78.0, 1e-15);
    assert_rel(r.tau_tx, 120.0 * 78.0 / 108.0, 1e-15);    /* Eq. 3.56 */

    in = valid_input(HEV_PG_CRANKING);
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_OK);
    assert_int_equal(r.clutch, 6);
    assert_rel(r.w_carrier, NS / (NR + NS) * r.w_sun, 1e-15); /* w_C = N_S/(N_R+N_S) w_S */
    assert_rel(r.w_eng, 100.0, 1e-15);                         /* 360*30/108 */
    assert_rel(r.tau_out, 20.0 * 108.0 / 30.0, 1e-15);         /* Eq. 3.59: 72 N*m */
    assert_close(r.w_ring, 0.0, 0.0);

    in = valid_input(HEV_PG_STATIONARY_CHARGE);
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_OK);
    assert_rel(r.w_sun, (NR + NS) / NS * r.w_carrier, 1e-15); /* w_S = ((N_R+N_S)/N_S) w_C */

    in = valid_input(HEV_PG_HYBRID_DRIVE);
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_OK);
    assert_int_equal(r.clutch, 7);
    /* w_R = (N_S/N_R)(w_C - w_S) + w_C */
    assert_rel(r.w_ring, NS / NR * (r.w_carrier - r.w_sun) + r.w_carrier, 1e-15);
    /* Eq. 3.62: tau_tx = (P_mot + P_eng)/w_tx */
    assert_rel(r.tau_tx, (100.0 * 150.0 + 27.0 * 80.0) / r.w_tx, 1e-15);

    in = valid_input(HEV_PG_ENGINE_CHARGE);
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_OK);
    /* w_R + (N_S/N_R) w_S = ((N_S+N_R)/N_R) w_C */
    assert_rel(r.w_ring + NS / NR * r.w_sun, NT / NR * r.w_carrier, 1e-15);
}

static void speeds_solved_for_each_member(void **s)
{
    (void)s;
    hev_planetary_def d = seed_def();
    double ws = -123.4, wc = 56.7;
    double wr = hev_pg_ring_speed(&d, ws, wc);
    assert_rel(hev_pg_sun_speed(&d, wc, wr), ws, 1e-14);
    assert_rel(hev_pg_carrier_speed(&d, ws, wr), wc, 1e-14);
    /* torque balance: N_S : N_R : -(N_S+N_R), zero power for any speeds */
    double ts, tr, tc = 150.0;
    hev_pg_torques_from_carrier(&d, tc, &ts, &tr);
    assert_rel(ts / NS, tr / NR, 1e-15);
    assert_rel(ts / NS, -tc / NT, 1e-15);
    assert_close(ts * ws + tr * wr + tc * wc, 0.0, 1e-12 * (fabs(tc * wc) + fabs(ts * ws)));
}

/* Reflected inertia = energy equivalence: J_out*w_out^2 = J_src*w_src^2. */
static void reflected_inertia_from_energy(void **s)
{
    (void)s;
    hev_planetary_def d = seed_def();
    hev_pg_result r;
    hev_pg_input in = valid_input(HEV_PG_EV);
    hev_pg_eval(&d, &in, &r);
    assert_rel(r.j_out * r.w_tx * r.w_tx, in.j_mot * in.w_mot * in.w_mot, 1e-14);
    in = valid_input(HEV_PG_ENGINE_ONLY);
    hev_pg_eval(&d, &in, &r);
    assert_rel(r.j_out * r.w_tx * r.w_tx, in.j_eng * in.w_eng * in.w_eng, 1e-14);
    /* the seed's printed (r_S/(r_R+r_S))^2 would be 6.8x smaller: not used */
    assert_true(fabs(r.j_out - (NS / NT) * (NS / NT) * in.j_eng) > 0.1 * r.j_out);
    in = valid_input(HEV_PG_CRANKING);
    hev_pg_eval(&d, &in, &r);
    assert_rel(r.j_out * r.w_eng * r.w_eng, in.j_mot * in.w_mot * in.w_mot, 1e-14);
    /* 111: each path with the other input held: dw_tx/dw_eng = N_T/N_R, dw_tx/dw_mot = -N_S/N_R */
    in = valid_input(HEV_PG_HYBRID_DRIVE);
    hev_pg_eval(&d, &in, &r);
    double ke = in.j_eng / ((NT / NR) * (NT / NR));
    double km = in.j_mot / ((NS / NR) * (NS / NR));
    assert_rel(r.j_out, ke + km, 1e-14);
    /* tx shaft inertia adds directly */
    in.j_tx_shaft = 0.3;
    hev_pg_eval(&d, &in, &r);
    assert_rel(r.j_out, ke + km + 0.3, 1e-14);
}

static void invalid_commands_reported(void **s)
{
    (void)s;
    hev_planetary_def d = seed_def();
    hev_pg_result r;
    /* clutch 3 open (110) while the vehicle moves */
    hev_pg_input in = valid_input(HEV_PG_STATIONARY_CHARGE);
    in.v_vehicle = 5.0;
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_ERR_MODE);
    in = valid_input(HEV_PG_CRANKING);
    in.v_vehicle = -3.0;
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_ERR_MODE);
    in.v_vehicle = 0.05; /* below v_still: fine */
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_OK);
    /* "regen" commanded with a motoring torque */
    in = valid_input(HEV_PG_EV);
    in.mode = HEV_PG_REGEN;
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_ERR_MODE);
    assert_false(r.signs_ok);
    /* "cranking" with the motor absorbing power */
    in = valid_input(HEV_PG_STATIONARY_CHARGE);
    in.mode = HEV_PG_CRANKING;
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_ERR_MODE);
    /* "hybrid drive" while the motor generates */
    in = valid_input(HEV_PG_ENGINE_CHARGE);
    in.mode = HEV_PG_HYBRID_DRIVE;
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_ERR_MODE);
    /* engine-only with the engine absorbing power */
    in = valid_input(HEV_PG_ENGINE_ONLY);
    in.tau_eng = -10.0;
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_ERR_MODE);
    /* bad mode / non-finite input */
    in.mode = (hev_pg_mode)42;
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_ERR_ARG);
    in = valid_input(HEV_PG_EV);
    in.w_mot = NAN;
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_ERR_ARG);
    assert_finite(r.p_tx);
}

static void hybrid_helpers(void **s)
{
    (void)s;
    hev_planetary_def d = seed_def();
    hev_pg_result r;
    /* demand 150 N*m at 300 rad/s; engine 2000 rpm, 120 N*m */
    double w_tx = 300.0, tau_tx = 150.0, w_eng = 209.4395, tau_eng = 120.0;
    assert_int_equal(hev_pg_hybrid_split(&d, w_tx, tau_tx, w_eng, tau_eng, &r), HEV_OK);
    double w_mot = (NT * w_eng - NR * w_tx) / NS; /* Eq. 3.50 by hand */
    assert_rel(r.w_mot, w_mot, 1e-14);
    assert_rel(r.tau_mot * w_mot, tau_tx * w_tx - tau_eng * w_eng, 1e-12);
    assert_rel(r.tau_tx, tau_tx, 1e-12);
    assert_power_conserved(&r);
    assert_int_equal(r.mode, r.p_mot > 0 ? HEV_PG_HYBRID_DRIVE : HEV_PG_ENGINE_CHARGE);
    /* static balance: tau_eng = N_T/N_R tau_tx, tau_mot = -N_S/N_R tau_tx */
    assert_int_equal(hev_pg_hybrid_static(&d, 100.0, 50.0, 150.0, &r), HEV_OK);
    assert_rel(r.tau_eng, 50.0 * NT / NR, 1e-15);
    assert_rel(r.tau_mot, -50.0 * NS / NR, 1e-15);
    assert_close(r.balance_residual, 0.0, 1e-12);
    assert_rel(r.tau_tx, 50.0, 1e-12);
    assert_power_conserved(&r);
    /* mechanical point (w_mot = 0) with motor power needed: infeasible */
    double w_tx0 = NT / NR * w_eng;
    assert_int_equal(hev_pg_hybrid_split(&d, w_tx0, 200.0, w_eng, 50.0, &r),
                     HEV_ERR_INFEASIBLE);
}

static void mesh_efficiency_by_direction(void **s)
{
    (void)s;
    hev_planetary_def d = seed_def();
    d.mesh_eff = 0.97;
    hev_pg_result r;
    hev_pg_input in = valid_input(HEV_PG_ENGINE_ONLY);
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_OK);
    assert_rel(r.p_tx, 0.97 * r.p_eng, 1e-14);
    assert_true(r.p_loss > 0.0);
    in = valid_input(HEV_PG_REGEN); /* wheels drive: motor receives 0.97 of it */
    assert_int_equal(hev_pg_eval(&d, &in, &r), HEV_OK);
    assert_rel(-r.p_mot, 0.97 * -r.p_tx, 1e-14);
    assert_true(r.p_loss > 0.0);
}

static void files(void **s)
{
    (void)s;
    hev_planetary_def d = hev_planetary_def_default();
    hev_error e;
    assert_int_equal(hev_planetary_def_load("transmissions/planetary_seed.yaml", &d, &e), HEV_OK);
    assert_true(d.n_sun == 30.0 && d.n_ring == 78.0 && d.mesh_eff == 1.0);
    char p[512];
    hev_test_write("pg_bad.yaml", "kind: planetary\nn_sun: 80\nn_ring: 78\n", p, sizeof p);
    assert_int_equal(hev_planetary_def_load(p, &d, &e), HEV_ERR_VALUE);
    assert_int_equal(e.line, 3);
    assert_string_equal(e.key, "n_ring");
    assert_true(d.n_sun == 30.0); /* untouched on failure */
    hev_test_write("pg_typo.yaml", "kind: planetary\nn_sun: 30\nn_rign: 78\n", p, sizeof p);
    assert_int_not_equal(hev_planetary_def_load(p, &d, &e), HEV_OK);
    assert_int_equal(e.line, 3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(constraint_and_power_every_mode),
        cmocka_unit_test(table_3_4_relations),
        cmocka_unit_test(speeds_solved_for_each_member),
        cmocka_unit_test(reflected_inertia_from_energy),
        cmocka_unit_test(invalid_commands_reported),
        cmocka_unit_test(hybrid_helpers),
        cmocka_unit_test(mesh_efficiency_by_direction),
        cmocka_unit_test(files),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
