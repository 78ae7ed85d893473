/*
 * test_descriptors.c — the descriptor of every built-in plugin, one row of
 * a table each, checked by one loop: the contract of descriptor_rules.h
 * (everything the host checks at load time, and stricter where a module
 * built against this header can be), then the row — kind, motor roles and
 * flags, which optional functions it provides, and its parameters in
 * order with their SI unit, default (or REQUIRED / DERIVED) and domain,
 * as model.md §6 gives them.  ∞ is allowed exactly where model.md §6 says.
 *
 * Every module of the build's plugin directory must have a row, and the
 * same check must reject the broken modules of tests/plugins/broken and a
 * built-in descriptor with any one of its expectations broken.
 *
 * PLUGIN_BUILD_DIR and BROKEN_PLUGIN_DIR come from tests/plugins/meson.build.
 */
#include "plugin_harness.h"

#include <dirent.h>
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* ---- the table ---- */

/* A parameter's domain, as (min, max) and the exclusivity of each bound. */
typedef enum domain {
    POSITIVE,     /* (0, ∞)                        */
    NON_NEGATIVE, /* [0, ∞)                        */
    ANY_REAL,     /* (-∞, ∞)                       */
    FRACTION,     /* (0, 1]                        */
    SWITCH,       /* [0, 1], BOOLEAN               */
    HALF_TURN     /* (-π/2, π/2), an angle, rad    */
} domain;

typedef struct param_row {
    const char *name;
    const char *unit;
    uint32_t presence;    /* LAMSA_PARAM_REQUIRED, _DERIVED, or 0: a default */
    double default_value; /* when presence is 0                              */
    domain domain;
} param_row;

#define REQUIRED(name, unit, dom)                                                                  \
    {                                                                                              \
        name, unit, LAMSA_PARAM_REQUIRED, NAN, dom                                                 \
    }
#define DERIVED(name, unit, dom)                                                                   \
    {                                                                                              \
        name, unit, LAMSA_PARAM_DERIVED, NAN, dom                                                  \
    }
#define DEFAULT(name, unit, value, dom)                                                            \
    {                                                                                              \
        name, unit, 0u, value, dom                                                                 \
    }

/* Optional functions a component provides. */
enum {
    HAS_PREPARE = 1 << 0,
    HAS_STATES = 1 << 1, /* state_count, state_initial, state_derivative */
    HAS_BREAKPOINTS = 1 << 2,
    HAS_POSITION_AT_RISE = 1 << 3,
    HAS_GEOMETRIC_FORCE = 1 << 4,
    HAS_END_KINEMATICS = 1 << 5,
    HAS_KINETIC_ENERGY = 1 << 6,
    HAS_LOAD_RANGE = 1 << 7
};

#define MAX_ROW_PARAMS 12

typedef struct builtin_row {
    const char *name; /* of the component and of its module, <name>.so */
    uint32_t kind;
    uint32_t roles;                   /* a motor's LAMSA_ROLE_* bits        */
    uint32_t motor_flags;             /* a motor's LAMSA_MOTOR_* bits       */
    uint32_t optional;                /* HAS_* bits                         */
    param_row params[MAX_ROW_PARAMS]; /* in order, up to a NULL name */
} builtin_row;

#define BOTH_ROLES (LAMSA_ROLE_LOADING | LAMSA_ROLE_UNLATCHING)

/* model.md §6.2: the parameters every spring of the library shares. */
#define SPRING_COMMON                                                                              \
    DEFAULT("mass", "kg", 0.0, NON_NEGATIVE), DEFAULT("F_max", "N", INFINITY, POSITIVE),           \
        DEFAULT("rest_length", "m", 0.01, POSITIVE)
/* model.md §6.2: a bar of material. */
#define EXTENSIONAL                                                                                \
    REQUIRED("E", "Pa", POSITIVE), REQUIRED("A", "m^2", POSITIVE), REQUIRED("L", "m", POSITIVE),   \
        DEFAULT("rho", "kg/m^3", 0.0, NON_NEGATIVE), DEFAULT("sigma_f", "Pa", INFINITY, POSITIVE)
/* model.md §6.3: the common latch parameters. */
#define LATCH_COMMON                                                                               \
    REQUIRED("mass", "kg", POSITIVE), DEFAULT("mu", "", 0.0, NON_NEGATIVE),                        \
        DEFAULT("v0", "m/s", 0.0, NON_NEGATIVE),                                                   \
        DEFAULT("min_latching_dist", "m", 0.0, NON_NEGATIVE),                                      \
        DEFAULT("max_latching_dist", "m", INFINITY, POSITIVE),                                     \
        DEFAULT("runway", "m", 0.0, ANY_REAL)

static const builtin_row rows[] = {
    /* model.md §6.1 */
    {"linear_motor",
     LAMSA_KIND_MOTOR,
     BOTH_ROLES,
     0u,
     0u,
     {REQUIRED("F_max", "N", POSITIVE), REQUIRED("v_max", "m/s", POSITIVE),
      REQUIRED("range", "m", POSITIVE), DEFAULT("voltage_fraction", "", 1.0, FRACTION),
      DEFAULT("braking", "", 0.0, SWITCH)}},
    {"hill_muscle",
     LAMSA_KIND_MOTOR,
     BOTH_ROLES,
     0u,
     HAS_BREAKPOINTS,
     {REQUIRED("F_max", "N", POSITIVE), REQUIRED("v_max", "m/s", POSITIVE),
      REQUIRED("L_opt", "m", POSITIVE), DERIVED("L_initial", "m", POSITIVE),
      REQUIRED("r_act", "1/s", POSITIVE), DEFAULT("a_L", "", 2.08, POSITIVE),
      DEFAULT("b_L", "", -2.89, ANY_REAL), DEFAULT("s", "", -0.75, ANY_REAL)}},
    {"two_part_muscle",
     LAMSA_KIND_MOTOR,
     BOTH_ROLES,
     0u,
     HAS_BREAKPOINTS,
     {REQUIRED("F_max", "N", POSITIVE), REQUIRED("l_CEopt", "m", POSITIVE),
      DEFAULT("L_PEE0", "", 0.9, POSITIVE), REQUIRED("L_initial", "m", POSITIVE),
      DEFAULT("r_act", "1/s", 200.0, POSITIVE), DEFAULT("dW_des", "", 0.15, POSITIVE),
      DEFAULT("dW_asc", "", 0.15, POSITIVE)}},
    {"deactivating_motor",
     LAMSA_KIND_MOTOR,
     LAMSA_ROLE_UNLATCHING,
     LAMSA_MOTOR_HOLDS_LATCH,
     HAS_PREPARE,
     {REQUIRED("r_deact", "1/s", POSITIVE)}},
    /* model.md §6.2 */
    {"linear_spring",
     LAMSA_KIND_SPRING,
     0u,
     0u,
     0u,
     {REQUIRED("k", "N/m", POSITIVE), SPRING_COMMON}},
    {"exponential_spring",
     LAMSA_KIND_SPRING,
     0u,
     0u,
     0u,
     {REQUIRED("k0", "N/m", POSITIVE), REQUIRED("l_c", "m", POSITIVE), SPRING_COMMON}},
    {"linear_elastic_extensional", LAMSA_KIND_SPRING, 0u, 0u, 0u, {EXTENSIONAL}},
    {"exponential_elastic_extensional",
     LAMSA_KIND_SPRING,
     0u,
     0u,
     0u,
     {EXTENSIONAL, REQUIRED("l_c", "m", POSITIVE)}},
    {"standard_linear_solid",
     LAMSA_KIND_SPRING,
     0u,
     0u,
     HAS_STATES,
     {REQUIRED("k_0", "N/m", POSITIVE), REQUIRED("k_inf", "N/m", POSITIVE),
      REQUIRED("eta", "N s/m", POSITIVE), DEFAULT("mass", "kg", 0.0, NON_NEGATIVE),
      DEFAULT("rest_length", "m", 0.01, POSITIVE)}},
    /* model.md §6.3 */
    {"rounded_latch",
     LAMSA_KIND_LATCH,
     0u,
     0u,
     HAS_POSITION_AT_RISE,
     {LATCH_COMMON, REQUIRED("radius", "m", POSITIVE)}},
    {"parabolic_latch",
     LAMSA_KIND_LATCH,
     0u,
     0u,
     HAS_POSITION_AT_RISE,
     {LATCH_COMMON, REQUIRED("coefficient", "1/m", POSITIVE), REQUIRED("width", "m", POSITIVE)}},
    /* model.md §6.4 */
    {"point_mass",
     LAMSA_KIND_LOAD,
     0u,
     0u,
     0u,
     {REQUIRED("mass", "kg", POSITIVE), DEFAULT("lever_mass", "kg", 0.0, NON_NEGATIVE),
      DEFAULT("EMA", "", 1.0, POSITIVE)}},
    {"rotating_mass",
     LAMSA_KIND_LOAD,
     0u,
     0u,
     HAS_GEOMETRIC_FORCE | HAS_END_KINEMATICS | HAS_KINETIC_ENERGY | HAS_LOAD_RANGE,
     {REQUIRED("mass", "kg", POSITIVE), DEFAULT("lever_mass", "kg", 0.0, NON_NEGATIVE),
      REQUIRED("L1", "m", POSITIVE), REQUIRED("L2", "m", POSITIVE),
      REQUIRED("theta0", "rad", HALF_TURN)}},
};
#define NROWS (sizeof rows / sizeof *rows)

/* ---- the row's checks ---- */

/* model.md §6: ∞ is allowed for motors' v_max and r_act, springs' F_max
 * and sigma_f, and max_latching_dist; nowhere else. */
static int infinity_allowed(uint32_t kind, const char *name)
{
    switch (kind) {
    case LAMSA_KIND_MOTOR: return !strcmp(name, "v_max") || !strcmp(name, "r_act");
    case LAMSA_KIND_SPRING: return !strcmp(name, "F_max") || !strcmp(name, "sigma_f");
    case LAMSA_KIND_LATCH: return !strcmp(name, "max_latching_dist");
    default: return 0;
    }
}

/* The declaration a domain stands for: bounds and flag bits. */
static lamsa_param domain_declaration(domain d)
{
    /* rotating-mass.md: θ ∈ (-π/2, π/2), where cos θ > 0 */
    const double half_pi = 1.5707963267948966;
    switch (d) {
    case POSITIVE:
        return (lamsa_param){.min = 0.0, .max = INFINITY, .flags = LAMSA_PARAM_MIN_EXCLUSIVE};
    case NON_NEGATIVE: return (lamsa_param){.min = 0.0, .max = INFINITY};
    case ANY_REAL: return (lamsa_param){.min = -INFINITY, .max = INFINITY};
    case FRACTION: return (lamsa_param){.min = 0.0, .max = 1.0, .flags = LAMSA_PARAM_MIN_EXCLUSIVE};
    case SWITCH: return (lamsa_param){.min = 0.0, .max = 1.0, .flags = LAMSA_PARAM_BOOLEAN};
    default:
        return (lamsa_param){.min = -half_pi,
                             .max = half_pi,
                             .flags = LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_MAX_EXCLUSIVE};
    }
}

/* Parameter p of c is what `want` says: name, unit, flags, bounds, default. */
static int param_mismatch(const lamsa_component *c, const lamsa_param *p, const param_row *want,
                          char *why, size_t size)
{
    if (strcmp(p->name, want->name) != 0)
        return broken_rule(why, size, "%s: parameter %s where %s is expected", c->name, p->name,
                           want->name);
    if (strcmp(p->unit, want->unit) != 0)
        return broken_rule(why, size, "%s.%s: unit '%s', expected '%s'", c->name, p->name, p->unit,
                           want->unit);
    lamsa_param d = domain_declaration(want->domain);
    uint32_t flags =
        want->presence | d.flags | (infinity_allowed(c->kind, p->name) ? LAMSA_PARAM_INF_OK : 0u);
    if (p->flags != flags)
        return broken_rule(why, size, "%s.%s: flags 0x%x, expected 0x%x", c->name, p->name,
                           p->flags, flags);
    if (p->min != d.min || p->max != d.max)
        return broken_rule(why, size, "%s.%s: bounds [%g, %g], expected [%g, %g]", c->name, p->name,
                           p->min, p->max, d.min, d.max);
    if (!want->presence && p->default_value != want->default_value)
        return broken_rule(why, size, "%s.%s: default %.17g, expected %.17g", c->name, p->name,
                           p->default_value, want->default_value);
    return 0;
}

/* The HAS_* bits of what c provides. */
static uint32_t optional_functions(const lamsa_component *c)
{
    uint32_t has = (c->prepare ? HAS_PREPARE : 0u) | (c->state_count ? HAS_STATES : 0u) |
                   (c->breakpoints ? HAS_BREAKPOINTS : 0u);
    if (c->latch && c->latch->position_at_rise) has |= HAS_POSITION_AT_RISE;
    if (c->load)
        has |= (c->load->geometric_force ? HAS_GEOMETRIC_FORCE : 0u) |
               (c->load->end_kinematics ? HAS_END_KINEMATICS : 0u) |
               (c->load->kinetic_energy ? HAS_KINETIC_ENERGY : 0u) |
               (c->load->range ? HAS_LOAD_RANGE : 0u);
    return has;
}

/* c, which meets the contract, is what `row` says. */
static int row_mismatch(const builtin_row *row, const lamsa_component *c, char *why, size_t size)
{
    if (strcmp(c->name, row->name) != 0 || c->kind != row->kind)
        return broken_rule(why, size, "%s (kind %u) where %s (kind %u) is expected", c->name,
                           c->kind, row->name, row->kind);
    if (c->motor && (c->motor->roles != row->roles || c->motor->flags != row->motor_flags))
        return broken_rule(why, size, "%s: roles 0x%x, flags 0x%x, expected 0x%x, 0x%x", c->name,
                           c->motor->roles, c->motor->flags, row->roles, row->motor_flags);
    if (optional_functions(c) != row->optional)
        return broken_rule(why, size, "%s: optional functions 0x%x, expected 0x%x", c->name,
                           optional_functions(c), row->optional);
    uint32_t n = 0;
    while (n < MAX_ROW_PARAMS && row->params[n].name) n++;
    if (c->param_count != n)
        return broken_rule(why, size, "%s: %u parameters, expected %u", c->name, c->param_count, n);
    for (uint32_t i = 0; i < n; i++)
        if (param_mismatch(c, &c->params[i], &row->params[i], why, size)) return 1;
    return 0;
}

/* ---- the one check: a module ---- */

/* The host's cap on the descriptors of one file (docs/plugin-abi.md §2). */
#define MAX_DESCRIPTORS 1024u

/* The descriptors `entry` enumerates meet the contract (and, given a row,
 * there is exactly one and it is the row's); 0, or 1 with why. */
static int entry_problem(lamsa_plugin_entry_fn entry, const builtin_row *row, char *why,
                         size_t size)
{
    const lamsa_component *first = entry(0);
    if (!first) return broken_rule(why, size, "no descriptor at index 0");
    uint32_t i = 0;
    for (const lamsa_component *c = first; c && i < MAX_DESCRIPTORS; c = entry(++i)) {
        if (i > 0 && c == first) return broken_rule(why, size, "the entry point ignores its index");
        if (descriptor_problem(c, why, size)) return 1;
    }
    if (row && i != 1) return broken_rule(why, size, "%u descriptors, a built-in has one", i);
    return row ? row_mismatch(row, first, why, size) : 0;
}

static int module_problem(const char *path, const builtin_row *row, char *why, size_t size)
{
    lamsa_plugin_entry_fn entry;
    void *handle = harness_open(path, &entry, why, size);
    if (!handle) return 1;
    int problem = entry_problem(entry, row, why, size);
    dlclose(handle);
    return problem;
}

static const builtin_row *row_named(const char *name, size_t length)
{
    for (size_t i = 0; i < NROWS; i++)
        if (strlen(rows[i].name) == length && !strncmp(rows[i].name, name, length)) return &rows[i];
    return NULL;
}

/* ---- the tests ---- */

static void every_builtin_meets_its_row(void **state)
{
    (void)state;
    for (size_t i = 0; i < NROWS; i++) {
        char path[4096], why[512];
        snprintf(path, sizeof path, "%s/%s.so", PLUGIN_BUILD_DIR, rows[i].name);
        if (module_problem(path, &rows[i], why, sizeof why)) fail_msg("%s: %s", path, why);
    }
}

/* A module added to the build without a row fails here. */
static void every_builtin_has_a_row(void **state)
{
    (void)state;
    DIR *d = opendir(PLUGIN_BUILD_DIR);
    assert_non_null(d);
    size_t modules = 0;
    for (struct dirent *e; (e = readdir(d));) {
        size_t n = strlen(e->d_name);
        if (n < 4 || strcmp(e->d_name + n - 3, ".so") != 0) continue;
        modules++;
        if (!row_named(e->d_name, n - 3))
            fail_msg("%s/%s has no row in the table", PLUGIN_BUILD_DIR, e->d_name);
    }
    closedir(d);
    assert_int_equal(modules, NROWS);
}

/* Each broken module (each breaks one rule of a valid minimal spring,
 * good_extra) is rejected by the same check; good_extra passes it. */
static void broken_modules_are_rejected(void **state)
{
    (void)state;
    static const char *const broken[] = {"no_entry",     "wrong_major", "newer_minor",
                                         "short_struct", "null_create", "wrong_kind_table"};
    char path[4096], why[512];
    for (size_t i = 0; i < sizeof broken / sizeof *broken; i++) {
        snprintf(path, sizeof path, "%s/%s.so", BROKEN_PLUGIN_DIR, broken[i]);
        if (!module_problem(path, NULL, why, sizeof why))
            fail_msg("%s passes the descriptor check", path);
        print_message("%-18s -> %s\n", broken[i], why);
    }
    snprintf(path, sizeof path, "%s/good_extra.so", BROKEN_PLUGIN_DIR);
    if (module_problem(path, NULL, why, sizeof why)) fail_msg("%s: %s", path, why);
}

/* The units of plugin.h's examples and the library pass; others do not. */
static void si_units(void **state)
{
    (void)state;
    static const char *const si[] = {"",    "N",  "m/s", "1/s",    "kg",     "N/m",
                                     "1/m", "Pa", "rad", "N s/m",  "m^2",    "kg/m^3",
                                     "J",   "W",  "1",   "kg m^2", "N m/rad"};
    static const char *const other[] = {"ft/s", "m/",   "/s", "m s ", "m^", "m^x", "ms",
                                        "m^2s", "N  m", "mm", "g",    " m", "m-s"};
    for (size_t i = 0; i < sizeof si / sizeof *si; i++)
        if (!is_si_unit(si[i])) fail_msg("'%s' is refused", si[i]);
    for (size_t i = 0; i < sizeof other / sizeof *other; i++)
        if (is_si_unit(other[i])) fail_msg("'%s' is accepted", other[i]);
    assert_false(is_si_unit(NULL));
}

/* ---- one expectation broken at a time ---- */

/* Mutable copies of a built-in's descriptor and tables. */
static lamsa_component copy;
static lamsa_param copy_params[MAX_ROW_PARAMS];
static lamsa_motor_api copy_motor;
static lamsa_load_api copy_load;

static const lamsa_component *copy_entry(uint32_t index) { return index == 0 ? &copy : NULL; }

static double fake_range(const lamsa_instance *self)
{
    (void)self;
    return 1.0;
}

static lamsa_status fake_prepare(lamsa_instance *self, const lamsa_loaded_state *loaded)
{
    (void)self, (void)loaded;
    return LAMSA_STATUS_OK;
}

typedef struct defect {
    const char *what;
    const char *plugin; /* the built-in it starts from */
    void (*apply)(void);
} defect;

#define DEFECT(id, body)                                                                           \
    static void id(void) { body; }

DEFECT(minor_older, copy.abi_minor = 0)
DEFECT(size_larger, copy.struct_size += 8)
DEFECT(version_two_parts, copy.version = "1.0")
DEFECT(summary_empty, copy.summary = "")
DEFECT(citation_two_lines, copy.citation = "one\ntwo")
DEFECT(renamed, copy.name = "hill")
DEFECT(kind_spring, copy.kind = LAMSA_KIND_SPRING)
DEFECT(motor_table_short, copy_motor.struct_size -= 1)
DEFECT(roles_loading_only, copy_motor.roles = LAMSA_ROLE_LOADING)
DEFECT(roles_unknown_bit, copy_motor.roles |= 0x4u)
DEFECT(motor_holds_latch, copy_motor.flags = LAMSA_MOTOR_HOLDS_LATCH)
DEFECT(no_breakpoints, copy.breakpoints = NULL)
DEFECT(prepared, copy.prepare = fake_prepare)
DEFECT(one_param_less, copy.param_count -= 1)
DEFECT(params_swapped, copy_params[0] = copy_params[1]; copy_params[1].name = "F_max")
DEFECT(param_size_larger, copy.param_size += 8)
DEFECT(unit_not_si, copy_params[1].unit = "ft/s")
DEFECT(unit_other, copy_params[1].unit = "m s")
DEFECT(doc_empty, copy_params[0].doc = "")
DEFECT(doc_no_stop, copy_params[0].doc = "Maximum isometric force")
DEFECT(default_other, copy_params[5].default_value = 2.0)
DEFECT(default_outside, copy_params[5].default_value = -1.0)
DEFECT(inf_ok_added, copy_params[0].flags |= LAMSA_PARAM_INF_OK)
DEFECT(inf_ok_dropped, copy_params[1].flags &= ~LAMSA_PARAM_INF_OK)
DEFECT(min_inclusive, copy_params[0].flags &= ~LAMSA_PARAM_MIN_EXCLUSIVE)
DEFECT(no_longer_derived, copy_params[3].flags &= ~LAMSA_PARAM_DERIVED)
DEFECT(max_finite, copy_params[2].max = 1.0)
DEFECT(unknown_flag, copy_params[2].flags |= 0x40u)
DEFECT(load_range_dropped, copy_load.range = NULL)
DEFECT(load_table_short, copy_load.struct_size -= (uint32_t)sizeof(void *))
DEFECT(turn_inclusive, copy_params[4].flags &= ~LAMSA_PARAM_MAX_EXCLUSIVE)
DEFECT(point_mass_range, copy_load.range = fake_range)

static const defect defects[] = {
    {"ABI minor older than the header's", "hill_muscle", minor_older},
    {"struct_size not sizeof", "hill_muscle", size_larger},
    {"version not MAJOR.MINOR.PATCH", "hill_muscle", version_two_parts},
    {"summary empty", "hill_muscle", summary_empty},
    {"citation of two lines", "hill_muscle", citation_two_lines},
    {"another name", "hill_muscle", renamed},
    {"another kind", "hill_muscle", kind_spring},
    {"motor table short", "hill_muscle", motor_table_short},
    {"loading role only", "hill_muscle", roles_loading_only},
    {"unknown role bit", "hill_muscle", roles_unknown_bit},
    {"holds the latch", "hill_muscle", motor_holds_latch},
    {"no breakpoints", "hill_muscle", no_breakpoints},
    {"a prepare function", "hill_muscle", prepared},
    {"a parameter less", "hill_muscle", one_param_less},
    {"parameters out of order", "hill_muscle", params_swapped},
    {"param_size not sizeof", "hill_muscle", param_size_larger},
    {"unit not SI", "hill_muscle", unit_not_si},
    {"another SI unit", "hill_muscle", unit_other},
    {"doc empty", "hill_muscle", doc_empty},
    {"doc not a sentence", "hill_muscle", doc_no_stop},
    {"another default", "hill_muscle", default_other},
    {"default outside its range", "hill_muscle", default_outside},
    {"inf where model.md does not allow it", "hill_muscle", inf_ok_added},
    {"no inf where model.md allows it", "hill_muscle", inf_ok_dropped},
    {"inclusive lower bound", "hill_muscle", min_inclusive},
    {"DERIVED dropped", "hill_muscle", no_longer_derived},
    {"finite upper bound", "hill_muscle", max_finite},
    {"unknown flag bit", "hill_muscle", unknown_flag},
    {"load range dropped", "rotating_mass", load_range_dropped},
    {"load table short", "rotating_mass", load_table_short},
    {"angle bound inclusive", "rotating_mass", turn_inclusive},
    {"a load range added", "point_mass", point_mass_range},
};

/* copy := the built-in's descriptor, with its own copies of its tables. */
static void copy_builtin(const lamsa_component *c)
{
    assert_true(c->param_count <= MAX_ROW_PARAMS);
    copy = *c;
    memcpy(copy_params, c->params, c->param_count * sizeof *copy_params);
    copy.params = copy_params;
    if (c->motor) {
        copy_motor = *c->motor;
        copy.motor = &copy_motor;
    }
    if (c->load) {
        copy_load = *c->load;
        copy.load = &copy_load;
    }
}

/* Loads `plugin` from the build, copies its descriptor, and confirms the
 * unbroken copy passes; returns the module's handle. */
static void *load_copy(const char *plugin, const builtin_row **row)
{
    char path[4096], why[512];
    snprintf(path, sizeof path, "%s/%s.so", PLUGIN_BUILD_DIR, plugin);
    lamsa_plugin_entry_fn entry;
    void *handle = harness_open(path, &entry, why, sizeof why);
    if (!handle) fail_msg("%s", why);
    *row = row_named(plugin, strlen(plugin));
    assert_non_null(*row);
    copy_builtin(entry(0));
    if (entry_problem(copy_entry, *row, why, sizeof why))
        fail_msg("the unbroken copy of %s fails: %s", plugin, why);
    return handle;
}

static void each_broken_expectation_is_found(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof defects / sizeof *defects; i++) {
        const builtin_row *row;
        void *handle = load_copy(defects[i].plugin, &row);
        defects[i].apply();
        char why[512];
        if (!entry_problem(copy_entry, row, why, sizeof why))
            fail_msg("%s (%s) passes the check", defects[i].what, defects[i].plugin);
        print_message("%-36s -> %s\n", defects[i].what, why);
        dlclose(handle);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_builtin_meets_its_row),
        cmocka_unit_test(every_builtin_has_a_row),
        cmocka_unit_test(broken_modules_are_rejected),
        cmocka_unit_test(si_units),
        cmocka_unit_test(each_broken_expectation_is_found),
    };
    return cmocka_run_group_tests_name("plugin descriptors", tests, NULL, NULL);
}
