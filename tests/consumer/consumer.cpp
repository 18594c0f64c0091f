// consumer.cpp - the C++ twin of consumer.c: the public headers' extern "C"
// lets a C++ program link libhevsim (built with
// `c++ consumer.cpp $(pkg-config --cflags --libs hevsim)`, tests/cli_install.sh).
//   consumer_cpp [VEHICLE [CYCLE]]      defaults: power-split udds
// Prints "fuel_l_per_100km V" with 17 significant digits.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include <hevsim/hevsim.h>

namespace {

struct vehicle_deleter {
    void operator()(hev_vehicle *v) const { hev_vehicle_free(v); }
};
using vehicle_ptr = std::unique_ptr<hev_vehicle, vehicle_deleter>;

// An hev_error as an exception carrying its formatted "file:line:col: key: what".
std::runtime_error to_exception(const hev_error &err)
{
    char msg[1200];
    hev_error_format(&err, msg, sizeof msg);
    return std::runtime_error(msg);
}

double fuel_l_per_100km(const std::string &vehicle, const std::string &cycle_name)
{
    hev_error err;
    hev_vehicle *raw = nullptr;
    if (hev_vehicle_load_by_name(vehicle.c_str(), &raw, &err) != HEV_OK)
        throw to_exception(err);
    vehicle_ptr veh(raw);
    hev_cycle cycle = {};
    if (hev_cycle_load(cycle_name.c_str(), &cycle, &err) != HEV_OK)
        throw to_exception(err);
    hev_sim_options opt = hev_sim_options_default();
    hev_results res;
    hev_status s = hev_simulate(veh.get(), &cycle, &opt, &res, &err);
    hev_cycle_free(&cycle);
    if (s != HEV_OK)
        throw to_exception(err);
    return res.fuel_l_per_100km;
}

} // namespace

int main(int argc, char **argv)
{
    try {
        double f = fuel_l_per_100km(argc > 1 ? argv[1] : "power-split", argc > 2 ? argv[2] : "udds");
        std::printf("libhevsim %s (C++)\n", hev_version());
        std::printf("fuel_l_per_100km %.17g\n", f);
    } catch (const std::exception &e) {
        std::fprintf(stderr, "consumer_cpp: %s\n", e.what());
        return 1;
    }
    return 0;
}
