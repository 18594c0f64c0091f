/* store.c - one energy-store interface over battery and ultracap (store.h). */
#include "hevsim/store.h"

void hev_store_init_battery(hev_store *s, const hev_battery_def *def, double soc,
                            double temperature)
{
    s->kind = HEV_STORE_BATTERY;
    s->def.battery = *def;
    s->state.battery = hev_battery_state_init(soc, temperature);
}

void hev_store_init_ultracap(hev_store *s, const hev_ultracap_def *def, double soc,
                             double temperature)
{
    s->kind = HEV_STORE_ULTRACAP;
    s->def.ultracap = *def;
    s->state.ultracap = hev_ultracap_state_at_soc(def, soc, temperature);
}

hev_status hev_store_validate(const hev_store *s, hev_error *err)
{
    return s->kind == HEV_STORE_BATTERY ? hev_battery_def_validate(&s->def.battery, err)
                                        : hev_ultracap_def_validate(&s->def.ultracap, err);
}

hev_status hev_store_step_current(hev_store *s, double current, double dt, hev_store_out *out)
{
    return s->kind == HEV_STORE_BATTERY
               ? hev_battery_step_current(&s->def.battery, &s->state.battery, current, dt, out)
               : hev_ultracap_step_current(&s->def.ultracap, &s->state.ultracap, current, dt, out);
}

hev_status hev_store_step_power(hev_store *s, double power, double dt, hev_store_out *out)
{
    return s->kind == HEV_STORE_BATTERY
               ? hev_battery_step_power(&s->def.battery, &s->state.battery, power, dt, out)
               : hev_ultracap_step_power(&s->def.ultracap, &s->state.ultracap, power, dt, out);
}

hev_status hev_store_step_voltage(hev_store *s, double voltage, double dt, hev_store_out *out)
{
    return s->kind == HEV_STORE_BATTERY
               ? hev_battery_step_voltage(&s->def.battery, &s->state.battery, voltage, dt, out)
               : hev_ultracap_step_voltage(&s->def.ultracap, &s->state.ultracap, voltage, dt, out);
}

hev_status hev_store_power_limits(const hev_store *s, double dt, double *p_chg_max,
                                  double *p_dis_max)
{
    return s->kind == HEV_STORE_BATTERY
               ? hev_battery_power_limits(&s->def.battery, &s->state.battery, dt, p_chg_max,
                                          p_dis_max)
               : hev_ultracap_power_limits(&s->def.ultracap, &s->state.ultracap, dt, p_chg_max,
                                           p_dis_max);
}

hev_status hev_store_prepare(const hev_store *s, double dt, hev_store_prep *prep)
{
    prep->kind = s->kind;
    prep->battery.valid = false;
    prep->p_chg_max = prep->p_dis_max = 0.0;
    if (s->kind != HEV_STORE_BATTERY)
        return hev_ultracap_power_limits(&s->def.ultracap, &s->state.ultracap, dt,
                                         &prep->p_chg_max, &prep->p_dis_max);
    hev_status st = hev_battery_prepare(&s->def.battery, &s->state.battery, dt, &prep->battery);
    prep->p_chg_max = prep->battery.p_chg_max;
    prep->p_dis_max = prep->battery.p_dis_max;
    return st;
}

hev_status hev_store_step_power_prepared(hev_store *s, const hev_store_prep *prep, double power,
                                         double dt, hev_store_out *out)
{
    if (s->kind != HEV_STORE_BATTERY || !prep || prep->kind != HEV_STORE_BATTERY)
        return hev_store_step_power(s, power, dt, out);
    return hev_battery_step_power_prepared(&s->def.battery, &s->state.battery, &prep->battery,
                                           power, dt, out);
}

double hev_store_soc(const hev_store *s)
{
    return s->kind == HEV_STORE_BATTERY ? s->state.battery.soc
                                        : hev_ultracap_soc(&s->def.ultracap, &s->state.ultracap);
}

double hev_store_terminal_voltage(const hev_store *s, double current)
{
    return s->kind == HEV_STORE_BATTERY
               ? hev_battery_voltage(&s->def.battery, &s->state.battery, current)
               : hev_ultracap_voltage(&s->def.ultracap, &s->state.ultracap, current);
}

double hev_store_voltage(const hev_store *s)
{
    return hev_store_terminal_voltage(s, 0.0);
}

double hev_store_temperature(const hev_store *s)
{
    return s->kind == HEV_STORE_BATTERY ? s->state.battery.temperature
                                        : s->state.ultracap.temperature;
}

double hev_store_mass(const hev_store *s)
{
    return s->kind == HEV_STORE_BATTERY ? hev_battery_mass(&s->def.battery)
                                        : hev_ultracap_mass(&s->def.ultracap);
}

double hev_store_energy_capacity(const hev_store *s)
{
    return s->kind == HEV_STORE_BATTERY
               ? hev_battery_nominal_energy(&s->def.battery, s->state.battery.temperature)
               : hev_ultracap_usable_energy(&s->def.ultracap);
}
