/* header_selfcontained.c — <lamsa/plugin.h> compiles on its own, included
 * first, with -Wall -Wextra -Wpedantic -Werror and stricter warnings, as
 * C99 and as C17 (tests/host/meson.build builds this file both ways into
 * static libraries).  Everything here is checked at compile time: a check
 * that breaks fails the build. */
#include <lamsa/plugin.h>

/* Only for offsetof in the checks below; the header needs nothing. */
#include <stddef.h>

#define STATIC_CHECK(cond) STATIC_CHECK_AT(__LINE__, cond)
#define STATIC_CHECK_AT(line, cond) STATIC_CHECK_AT_(line, cond)
#define STATIC_CHECK_AT_(line, cond) typedef char static_check_line_##line[(cond) ? 1 : -1]

STATIC_CHECK(LAMSA_ABI_MAJOR == 1u);
STATIC_CHECK(sizeof(uint32_t) == 4);
/* The descriptor begins with major, minor, struct_size: the part every
 * major version keeps so a host can read and refuse another major. */
STATIC_CHECK(offsetof(lamsa_component, abi_major) == 0);
STATIC_CHECK(offsetof(lamsa_component, abi_minor) == 4);
STATIC_CHECK(offsetof(lamsa_component, struct_size) == 8);
/* The 1.0 descriptor ends after the `load` pointer (no tail padding). */
STATIC_CHECK(sizeof(lamsa_component) == offsetof(lamsa_component, load) + sizeof(void *));
/* Versioned kind tables and contexts begin with their size. */
STATIC_CHECK(offsetof(lamsa_host, struct_size) == 0);
STATIC_CHECK(offsetof(lamsa_loaded_state, struct_size) == 0);
STATIC_CHECK(offsetof(lamsa_motor_api, struct_size) == 0);
STATIC_CHECK(offsetof(lamsa_spring_api, struct_size) == 0);
STATIC_CHECK(offsetof(lamsa_latch_api, struct_size) == 0);
STATIC_CHECK(offsetof(lamsa_load_api, struct_size) == 0);
STATIC_CHECK(offsetof(lamsa_latch_properties, struct_size) == 0);

/* The function-pointer types a plugin fills in accept plain definitions. */
static double force(const lamsa_instance *self, double t, double q, double qdot,
                    const double *state)
{
    (void)self, (void)t, (void)q, (void)qdot, (void)state;
    return 0.0;
}

static const lamsa_spring_api spring_api = {
    .struct_size = sizeof(lamsa_spring_api),
    .force = force,
};

static const lamsa_param params[1] = {
    {"k", "N/m", 1.0, 0.0, 1e300, LAMSA_PARAM_MIN_EXCLUSIVE, "Stiffness."},
};

/* A descriptor written out field by field ... */
static const lamsa_component spelt_out = {
    .abi_major = LAMSA_ABI_MAJOR,
    .abi_minor = LAMSA_ABI_MINOR,
    .struct_size = sizeof(lamsa_component),
    .kind = LAMSA_KIND_SPRING,
    .name = "spelt_out",
    .params = params,
    .param_count = 1,
    .param_size = sizeof(lamsa_param),
    .spring = &spring_api,
};

/* ... and with the header's conveniences. */
static const lamsa_component with_macros = {
    LAMSA_COMPONENT_HEAD,      .kind = LAMSA_KIND_SPRING, .name = "with_macros",
    LAMSA_PARAM_TABLE(params), .spring = &spring_api,
};

STATIC_CHECK(sizeof(params) / sizeof(params[0]) == 1);

/* The entry point of a one-component file, as the convenience writes it:
 * checks the definition against the header's declaration (with
 * -Wmissing-prototypes, that the header declares it). */
LAMSA_PLUGIN_SINGLE(with_macros)

/* The declaration agrees with the entry function-pointer type. */
extern const lamsa_plugin_entry_fn header_check_entry;
const lamsa_plugin_entry_fn header_check_entry = LAMSA_PLUGIN_ENTRY;

/* Both descriptors referenced (no unused-variable warning). */
extern const lamsa_component *const header_check_descriptors[2];
const lamsa_component *const header_check_descriptors[2] = {&spelt_out, &with_macros};
