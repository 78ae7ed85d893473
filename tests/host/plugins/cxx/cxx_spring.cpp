// cxx_spring.cpp — <lamsa/plugin.h> used from C++: the header compiles as
// C++ with -Wall -Wextra -Wpedantic -Werror, and its extern "C" block gives
// the entry point C linkage, so the module exports the unmangled
// lamsa_plugin_descriptor (check_exports.sh runs on this module).
#include <lamsa/plugin.h>

#include <cmath>
#include <cstdlib>

struct lamsa_instance {
    double k;
};

namespace {

lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance *self = static_cast<lamsa_instance *>(std::malloc(sizeof *self));
    if (!self) {
        host->error(host->context, nullptr, "out of memory");
        return nullptr;
    }
    self->k = values[0];
    return self;
}

void destroy(lamsa_instance *self) { std::free(self); }

double force(const lamsa_instance *self, double, double y, double, const double *)
{
    return -self->k * y;
}

double mass(const lamsa_instance *) { return 0.0; }
double range(const lamsa_instance *) { return HUGE_VAL; }

const lamsa_param params[1] = {
    {"k", "N/m", 1000.0, 0.0, HUGE_VAL, LAMSA_PARAM_MIN_EXCLUSIVE, "Stiffness."},
};

const lamsa_spring_api spring = {sizeof(lamsa_spring_api), force, mass, range};

const lamsa_component descriptor = {
    LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR, sizeof(lamsa_component), LAMSA_KIND_SPRING,
    "cxx_spring", "1.0.0", "C++ test spring", "none (test)",
    params, 1, sizeof(lamsa_param),
    create, destroy, nullptr, nullptr, nullptr, nullptr, nullptr,
    nullptr, &spring, nullptr, nullptr,
};

} // namespace

LAMSA_EXPORT const lamsa_component *LAMSA_PLUGIN_ENTRY(uint32_t index)
{
    return index == 0 ? &descriptor : nullptr;
}
