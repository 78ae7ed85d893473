/* test_validation.c — every rule the host checks in a descriptor
 * (core/host/registry.c: descriptor_problem, param_problem, kind_problem;
 * docs/plugin-abi.md, "What the host checks"), one defect at a time, on
 * descriptors handed to lsa_registry_add by an entry function linked into
 * this program.  Each defect must be refused with its own message, naming
 * the label (which stands for the file) and the component's index; and
 * the plugin tests' descriptor contract (tests/plugins/descriptor_rules.h)
 * must refuse each defect too, so that it is no weaker than the host. */
#include "host_test.h"
#include "descriptor_rules.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* ---- a valid component of each kind, with dummy functions ---- */

static lamsa_instance *fake_create(const lamsa_host *host, const double *values)
{
    (void)host, (void)values;
    return NULL;
}
static void fake_destroy(lamsa_instance *self) { (void)self; }
static double fake_force(const lamsa_instance *self, double t, double q, double qdot,
                         const double *state)
{
    (void)self, (void)t, (void)q, (void)qdot, (void)state;
    return 0.0;
}
static double fake_scalar(const lamsa_instance *self)
{
    (void)self;
    return 1.0;
}
static double fake_of_y(const lamsa_instance *self, double y)
{
    (void)self, (void)y;
    return 1.0;
}
static int fake_geometry(const lamsa_instance *self, double x, lamsa_latch_geometry *g)
{
    (void)self, (void)x;
    *g = (lamsa_latch_geometry){0, 0, 0};
    return 0;
}
static void fake_properties(const lamsa_instance *self, lamsa_latch_properties *p)
{
    (void)self, (void)p;
}
static uint32_t fake_state_count(const lamsa_instance *self)
{
    (void)self;
    return 1;
}
static void fake_state_initial(const lamsa_instance *self, const lamsa_loaded_state *loaded,
                               double *state)
{
    (void)self, (void)loaded;
    state[0] = 0.0;
}
static void fake_state_derivative(const lamsa_instance *self, double t, double q, double qdot,
                                  const double *state, double *rate)
{
    (void)self, (void)t, (void)q, (void)qdot, (void)state;
    rate[0] = 0.0;
}

static const lamsa_param good_params[2] = {
    {"k", "N/m", 1.0, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE, "A stiffness."},
    {"mass", "kg", 0.0, 0.0, INFINITY, 0u, "A mass."},
};
static const lamsa_motor_api good_motor = {sizeof(lamsa_motor_api), LAMSA_ROLE_LOADING, 0u,
                                           fake_force, fake_scalar};
static const lamsa_spring_api good_spring = {sizeof(lamsa_spring_api), fake_force, fake_scalar,
                                             fake_scalar};
static const lamsa_latch_api good_latch = {sizeof(lamsa_latch_api), fake_geometry, fake_properties,
                                           NULL, NULL};
static const lamsa_load_api good_load = {
    sizeof(lamsa_load_api), fake_of_y, fake_scalar, NULL, NULL, NULL, NULL};

/* The mutable copies a test case edits, and what the entry returns. */
static lamsa_param params[2];
static lamsa_motor_api motor;
static lamsa_spring_api spring;
static lamsa_latch_api latch;
static lamsa_load_api load;
static lamsa_component components[2];
static uint32_t ncomponents;

static const lamsa_component *entry(uint32_t index)
{
    return index < ncomponents ? &components[index] : NULL;
}

static lamsa_component good_component(lamsa_kind kind, const char *name)
{
    lamsa_component c = {
        .abi_major = LAMSA_ABI_MAJOR,
        .abi_minor = LAMSA_ABI_MINOR,
        .struct_size = sizeof(lamsa_component),
        .kind = kind,
        .name = name,
        .version = "1.0.0",
        .summary = "test",
        .citation = "none",
        .params = params,
        .param_count = 2,
        .param_size = sizeof(lamsa_param),
        .create = fake_create,
        .destroy = fake_destroy,
    };
    switch (kind) {
    case LAMSA_KIND_MOTOR: c.motor = &motor; break;
    case LAMSA_KIND_SPRING: c.spring = &spring; break;
    case LAMSA_KIND_LATCH: c.latch = &latch; break;
    case LAMSA_KIND_LOAD: c.load = &load; break;
    }
    return c;
}

static void reset(lamsa_kind kind)
{
    memcpy(params, good_params, sizeof params);
    motor = good_motor;
    spring = good_spring;
    latch = good_latch;
    load = good_load;
    components[0] = good_component(kind, "tested");
    ncomponents = 1;
}

/* ---- one defect per case ---- */

typedef struct defect {
    const char *what;
    lamsa_kind kind; /* the valid component it starts from */
    void (*apply)(lamsa_component *c);
    const char *problem; /* the message's problem text         */
    const char *shown;   /* how the message shows it, e.g.
                            "('tested', ABI 1.0" (NULL: default) */
} defect;

#define DEFECT(id, body)                                                                           \
    static void id(lamsa_component *c)                                                             \
    {                                                                                              \
        (void)c;                                                                                   \
        body;                                                                                      \
    }

DEFECT(major_0, c->abi_major = 0)
DEFECT(major_2, c->abi_major = 2)
DEFECT(minor_newer, c->abi_minor = LAMSA_ABI_MINOR + 1)
DEFECT(size_0, c->struct_size = 0)
DEFECT(size_one_less, c->struct_size = (uint32_t)sizeof(lamsa_component) - 1)
DEFECT(name_null, c->name = NULL)
DEFECT(name_empty, c->name = "")
DEFECT(name_digit, c->name = "2spring")
DEFECT(name_dash, c->name = "my-spring")
DEFECT(name_space, c->name = "my spring")
DEFECT(name_dot, c->name = "lamsa.spring")
DEFECT(version_null, c->version = NULL)
DEFECT(summary_null, c->summary = NULL)
DEFECT(citation_null, c->citation = NULL)
DEFECT(create_null, c->create = NULL)
DEFECT(destroy_null, c->destroy = NULL)
DEFECT(states_no_initial, c->state_count = fake_state_count;
       c->state_derivative = fake_state_derivative)
DEFECT(states_no_derivative, c->state_count = fake_state_count;
       c->state_initial = fake_state_initial)
DEFECT(states_of_a_latch, c->state_count = fake_state_count; c->state_initial = fake_state_initial;
       c->state_derivative = fake_state_derivative)
DEFECT(states_of_a_load, c->state_count = fake_state_count; c->state_initial = fake_state_initial;
       c->state_derivative = fake_state_derivative)
DEFECT(params_null, c->params = NULL)
DEFECT(param_size_short, c->param_size = (uint32_t)(sizeof(lamsa_param) - sizeof(char *)))
DEFECT(param_size_0, c->param_size = 0)
/* the table has 2 entries: the caps must keep the host from reading on */
DEFECT(param_count_huge, c->param_count = 1025)
DEFECT(param_count_max, c->param_count = UINT32_MAX)
DEFECT(param_size_huge, c->param_size = 4097)
DEFECT(param_size_max, c->param_size = UINT32_MAX)
DEFECT(param_name_null, params[1].name = NULL)
DEFECT(param_name_bad, params[1].name = "F max")
DEFECT(param_name_digit, params[0].name = "1k")
DEFECT(param_unit_null, params[0].unit = NULL)
DEFECT(param_doc_null, params[1].doc = NULL)
DEFECT(param_min_above_max, params[0].min = 2.0; params[0].max = 1.0)
DEFECT(param_min_nan, params[0].min = NAN)
DEFECT(param_max_nan, params[1].max = NAN)
DEFECT(param_named_plugin, params[1].name = "plugin")
DEFECT(param_name_twice, params[1].name = "k")
DEFECT(param_unknown_flag, params[0].flags |= 0x80000000u)
DEFECT(param_required_derived, params[0].flags |= LAMSA_PARAM_REQUIRED | LAMSA_PARAM_DERIVED)
DEFECT(param_boolean_bounds, params[1].flags = LAMSA_PARAM_BOOLEAN; params[1].max = 2.0)
DEFECT(param_default_below, params[0].default_value = 0.0)    /* min 0 exclusive */
DEFECT(param_default_inf, params[1].default_value = INFINITY) /* ∞ not allowed */
DEFECT(spring_and_motor_tables, c->motor = &motor)
DEFECT(kind_0, c->kind = 0)
DEFECT(kind_5, c->kind = 5)
DEFECT(motor_table_null, c->motor = NULL)
DEFECT(motor_table_short, motor.struct_size = (uint32_t)sizeof(lamsa_motor_api) - 1)
DEFECT(motor_force_null, motor.force = NULL)
DEFECT(motor_range_null, motor.range = NULL)
DEFECT(motor_no_role, motor.roles = 0)
DEFECT(motor_unknown_role_only, motor.roles = 0x100u)
DEFECT(spring_table_null, c->spring = NULL)
DEFECT(spring_table_motor_instead, c->spring = NULL; c->motor = &motor)
DEFECT(spring_table_short, spring.struct_size = (uint32_t)sizeof(lamsa_spring_api) - 1)
DEFECT(spring_force_null, spring.force = NULL)
DEFECT(spring_mass_null, spring.mass = NULL)
DEFECT(spring_range_null, spring.range = NULL)
DEFECT(latch_table_null, c->latch = NULL)
DEFECT(latch_table_short,
       latch.struct_size = (uint32_t)offsetof(lamsa_latch_api, position_at_rise) - 1)
DEFECT(latch_geometry_null, latch.geometry = NULL)
DEFECT(latch_properties_null, latch.properties = NULL)
DEFECT(load_table_null, c->load = NULL)
DEFECT(load_table_short, load.struct_size = (uint32_t)offsetof(lamsa_load_api, geometric_force) - 1)
DEFECT(load_mass_null, load.effective_mass = NULL)
DEFECT(load_ema_null, load.ema = NULL)

#define NAME_PROBLEM "component name is not an identifier"
#define TEXT_PROBLEM "version, summary or citation missing"
#define CREATE_PROBLEM "create or destroy is NULL"
#define STATE_PROBLEM "declares internal states without state_initial/state_derivative"
#define TABLE_PROBLEM "parameter table missing or its entries too short"
#define COUNT_PROBLEM "param_count exceeds 1024 (the table is not read)"
#define STRIDE_PROBLEM "param_size exceeds 4096 bytes (the table is not read)"
#define PARAM_PROBLEM "a parameter lacks a valid name, unit or doc"
#define BOUNDS_PROBLEM "a parameter has min > max or NaN bounds"

static const defect defects[] = {
    {"abi_major 0", LAMSA_KIND_SPRING, major_0, "ABI major version mismatch", "('?', ABI 0.2"},
    {"abi_major 2", LAMSA_KIND_SPRING, major_2, "ABI major version mismatch", "('?', ABI 2.2"},
    {"newer minor", LAMSA_KIND_SPRING, minor_newer, "built against a newer ABI minor version",
     "('tested', ABI 1.3"}, /* LAMSA_ABI_MINOR + 1 */
    {"struct_size 0", LAMSA_KIND_SPRING, size_0, "descriptor struct_size too small",
     "struct_size 0)"},
    {"struct_size - 1", LAMSA_KIND_SPRING, size_one_less, "descriptor struct_size too small", NULL},
    {"name NULL", LAMSA_KIND_SPRING, name_null, NAME_PROBLEM, "('?'"},
    {"name empty", LAMSA_KIND_SPRING, name_empty, NAME_PROBLEM, "(''"},
    {"name digit", LAMSA_KIND_SPRING, name_digit, NAME_PROBLEM, "('2spring'"},
    {"name dash", LAMSA_KIND_SPRING, name_dash, NAME_PROBLEM, NULL},
    {"name space", LAMSA_KIND_SPRING, name_space, NAME_PROBLEM, NULL},
    {"name dot", LAMSA_KIND_SPRING, name_dot, NAME_PROBLEM, NULL},
    {"version NULL", LAMSA_KIND_SPRING, version_null, TEXT_PROBLEM, NULL},
    {"summary NULL", LAMSA_KIND_SPRING, summary_null, TEXT_PROBLEM, NULL},
    {"citation NULL", LAMSA_KIND_SPRING, citation_null, TEXT_PROBLEM, NULL},
    {"create NULL", LAMSA_KIND_SPRING, create_null, CREATE_PROBLEM, NULL},
    {"destroy NULL", LAMSA_KIND_SPRING, destroy_null, CREATE_PROBLEM, NULL},
    {"states, no state_initial", LAMSA_KIND_SPRING, states_no_initial, STATE_PROBLEM, NULL},
    {"states, no state_derivative", LAMSA_KIND_MOTOR, states_no_derivative, STATE_PROBLEM, NULL},
    {"states of a latch", LAMSA_KIND_LATCH, states_of_a_latch,
     "a latch cannot declare internal states (state_count is set): the host integrates only "
     "springs' and motors'",
     "('tested', "},
    {"states of a load", LAMSA_KIND_LOAD, states_of_a_load,
     "a load cannot declare internal states (state_count is set): the host integrates only "
     "springs' and motors'",
     "('tested', "},
    {"params NULL", LAMSA_KIND_SPRING, params_null, TABLE_PROBLEM, NULL},
    {"param_size short", LAMSA_KIND_SPRING, param_size_short, TABLE_PROBLEM, NULL},
    {"param_size 0", LAMSA_KIND_SPRING, param_size_0, TABLE_PROBLEM, NULL},
    {"param_count 1025", LAMSA_KIND_SPRING, param_count_huge, COUNT_PROBLEM, NULL},
    {"param_count UINT32_MAX", LAMSA_KIND_SPRING, param_count_max, COUNT_PROBLEM, NULL},
    {"param_size 4097", LAMSA_KIND_SPRING, param_size_huge, STRIDE_PROBLEM, NULL},
    {"param_size UINT32_MAX", LAMSA_KIND_SPRING, param_size_max, STRIDE_PROBLEM, NULL},
    {"param name NULL", LAMSA_KIND_SPRING, param_name_null, PARAM_PROBLEM, NULL},
    {"param name with space", LAMSA_KIND_SPRING, param_name_bad, PARAM_PROBLEM, NULL},
    {"param name digit", LAMSA_KIND_SPRING, param_name_digit, PARAM_PROBLEM, NULL},
    {"param unit NULL", LAMSA_KIND_SPRING, param_unit_null, PARAM_PROBLEM, NULL},
    {"param doc NULL", LAMSA_KIND_SPRING, param_doc_null, PARAM_PROBLEM, NULL},
    {"param min > max", LAMSA_KIND_SPRING, param_min_above_max, BOUNDS_PROBLEM, NULL},
    {"param min NaN", LAMSA_KIND_SPRING, param_min_nan, BOUNDS_PROBLEM, NULL},
    {"param max NaN", LAMSA_KIND_SPRING, param_max_nan, BOUNDS_PROBLEM, NULL},
    {"param named plugin", LAMSA_KIND_SPRING, param_named_plugin,
     "a parameter is named 'plugin' (reserved)", NULL},
    {"param name twice", LAMSA_KIND_SPRING, param_name_twice, "two parameters have the same name",
     NULL},
    {"param unknown flag", LAMSA_KIND_SPRING, param_unknown_flag,
     "a parameter has unknown flag bits", NULL},
    {"param required and derived", LAMSA_KIND_SPRING, param_required_derived,
     "a parameter is both REQUIRED and DERIVED", NULL},
    {"boolean bounds", LAMSA_KIND_SPRING, param_boolean_bounds,
     "a BOOLEAN parameter's bounds are not [0, 1]", NULL},
    {"default below min", LAMSA_KIND_SPRING, param_default_below,
     "a parameter's default lies outside its own range", NULL},
    {"default inf not allowed", LAMSA_KIND_SPRING, param_default_inf,
     "a parameter's default lies outside its own range", NULL},
    {"two kind tables", LAMSA_KIND_SPRING, spring_and_motor_tables,
     "tables of more than one kind are set", NULL},
    {"kind 0", LAMSA_KIND_SPRING, kind_0, "unknown component kind", NULL},
    {"kind 5", LAMSA_KIND_SPRING, kind_5, "unknown component kind", NULL},
    {"motor table NULL", LAMSA_KIND_MOTOR, motor_table_null, "kind motor but no motor table", NULL},
    {"motor table short", LAMSA_KIND_MOTOR, motor_table_short, "motor table too short", NULL},
    {"motor force NULL", LAMSA_KIND_MOTOR, motor_force_null, "motor table lacks force or range",
     NULL},
    {"motor range NULL", LAMSA_KIND_MOTOR, motor_range_null, "motor table lacks force or range",
     NULL},
    {"motor roles 0", LAMSA_KIND_MOTOR, motor_no_role,
     "motor declares neither loading nor unlatching role", NULL},
    {"motor unknown role bit", LAMSA_KIND_MOTOR, motor_unknown_role_only,
     "motor declares neither loading nor unlatching role", NULL},
    {"spring table NULL", LAMSA_KIND_SPRING, spring_table_null, "kind spring but no spring table",
     NULL},
    {"spring kind, motor table", LAMSA_KIND_SPRING, spring_table_motor_instead,
     "kind spring but no spring table", NULL},
    {"spring table short", LAMSA_KIND_SPRING, spring_table_short, "spring table too short", NULL},
    {"spring force NULL", LAMSA_KIND_SPRING, spring_force_null,
     "spring table lacks force, mass or range", NULL},
    {"spring mass NULL", LAMSA_KIND_SPRING, spring_mass_null,
     "spring table lacks force, mass or range", NULL},
    {"spring range NULL", LAMSA_KIND_SPRING, spring_range_null,
     "spring table lacks force, mass or range", NULL},
    {"latch table NULL", LAMSA_KIND_LATCH, latch_table_null, "kind latch but no latch table", NULL},
    {"latch table short", LAMSA_KIND_LATCH, latch_table_short, "latch table too short", NULL},
    {"latch geometry NULL", LAMSA_KIND_LATCH, latch_geometry_null,
     "latch table lacks geometry or properties", NULL},
    {"latch properties NULL", LAMSA_KIND_LATCH, latch_properties_null,
     "latch table lacks geometry or properties", NULL},
    {"load table NULL", LAMSA_KIND_LOAD, load_table_null, "kind load but no load table", NULL},
    {"load table short", LAMSA_KIND_LOAD, load_table_short, "load table too short", NULL},
    {"load effective_mass NULL", LAMSA_KIND_LOAD, load_mass_null,
     "load table lacks effective_mass or ema", NULL},
    {"load ema NULL", LAMSA_KIND_LOAD, load_ema_null, "load table lacks effective_mass or ema",
     NULL},
};

static void each_defect_is_refused_with_its_message(void **state)
{
    (void)state;
    char why[512];
    for (size_t i = 0; i < sizeof defects / sizeof *defects; i++) {
        const defect *d = &defects[i];
        reset(d->kind);
        if (descriptor_problem(&components[0], why, sizeof why))
            fail_msg("the valid %s fails the plugin tests' contract: %s", d->what, why);
        d->apply(&components[0]);
        if (!descriptor_problem(&components[0], why, sizeof why))
            fail_msg("defect \"%s\" passes the plugin tests' contract", d->what);
        char label[128], problem[256];
        snprintf(label, sizeof label, "<%s>", d->what);
        snprintf(problem, sizeof problem, "): %s (host ABI %u.%u)", d->problem, LAMSA_ABI_MAJOR,
                 LAMSA_ABI_MINOR);
        lsa_diag diag;
        lsa_diag_init(&diag);
        lsa_registry *r = lsa_registry_new();
        assert_non_null(r);
        int rc = lsa_registry_add(r, entry, label, &diag);
        if (rc != -1 || lsa_registry_count(r) != 0) fail_msg("defect \"%s\" was accepted", d->what);
        print_message("%-28s -> %s\n", d->what, diag.count ? diag.messages[0] : "(nothing)");
        expect_warning(&diag, label, "plugin rejected: component 0 (", problem, d->shown);
        expect_counts(&diag, 1, 0);
        lsa_registry_close(r);
        lsa_diag_free(&diag);
    }
}

/* ---- what is accepted ---- */

static void expect_accepted(const char *what)
{
    lsa_diag diag;
    lsa_diag_init(&diag);
    lsa_registry *r = lsa_registry_new();
    assert_non_null(r);
    if (lsa_registry_add(r, entry, what, &diag) != 0 || diag.count != 0) {
        print_diag(&diag);
        fail_msg("valid component (%s) refused", what);
    }
    assert_int_equal(lsa_registry_count(r), ncomponents);
    const char *path = NULL;
    assert_ptr_equal(lsa_registry_find(r, components[0].name, &path), &components[0]);
    assert_string_equal(path, what); /* the label stands for the file */
    lsa_registry_close(r);
    lsa_diag_free(&diag);
}

static void valid_components_are_accepted(void **state)
{
    (void)state;
    const lamsa_kind kinds[] = {LAMSA_KIND_MOTOR, LAMSA_KIND_SPRING, LAMSA_KIND_LATCH,
                                LAMSA_KIND_LOAD};
    for (size_t i = 0; i < 4; i++) {
        reset(kinds[i]);
        expect_accepted("each kind");
    }
    /* identifiers: a leading underscore, capitals, digits after the first */
    reset(LAMSA_KIND_SPRING);
    components[0].name = "_My_Spring2";
    expect_accepted("identifier");
    /* no parameters at all: params may then be NULL */
    reset(LAMSA_KIND_SPRING);
    components[0].param_count = 0;
    components[0].params = NULL;
    components[0].param_size = 0;
    expect_accepted("no parameters");
    /* min == max, infinite bounds, an empty unit */
    reset(LAMSA_KIND_SPRING);
    params[0].min = params[0].max = params[0].default_value = 3.0;
    params[0].flags = 0u; /* a one-point range is inclusive */
    params[1].min = -INFINITY;
    params[1].unit = "";
    expect_accepted("bounds");
    /* internal states with all three functions */
    reset(LAMSA_KIND_SPRING);
    components[0].state_count = fake_state_count;
    components[0].state_initial = fake_state_initial;
    components[0].state_derivative = fake_state_derivative;
    expect_accepted("internal states");
    /* optional entries absent: latch without position_at_rise, load with
     * only effective_mass and ema (struct_size ending before them) */
    reset(LAMSA_KIND_LATCH);
    latch.struct_size = (uint32_t)offsetof(lamsa_latch_api, position_at_rise);
    expect_accepted("short latch table");
    reset(LAMSA_KIND_LOAD);
    load.struct_size = (uint32_t)offsetof(lamsa_load_api, geometric_force);
    expect_accepted("short load table");
    /* an unlatching-only motor holding its latch */
    reset(LAMSA_KIND_MOTOR);
    motor.roles = LAMSA_ROLE_UNLATCHING;
    motor.flags = LAMSA_MOTOR_HOLDS_LATCH;
    expect_accepted("unlatching motor");
    assert_false(lsa_role_accepts(LSA_ROLE_LOADING_MOTOR, &components[0]));
    assert_true(lsa_role_accepts(LSA_ROLE_UNLATCHING_MOTOR, &components[0]));
}

/* A parameter table whose entries are larger than this header's
 * lamsa_param is read with the descriptor's stride (param_size). */
static void parameter_stride_is_param_size(void **state)
{
    (void)state;
    static struct {
        lamsa_param p;
        double appended; /* a field a later minor might append */
    } wide[2] = {
        {{"a", "m", 1.0, 0.0, 2.0, 0u, "first"}, -1.0},
        {{"b", "s", 3.0, 0.0, 4.0, 0u, "second"}, -1.0},
    };
    reset(LAMSA_KIND_SPRING);
    components[0].params = &wide[0].p;
    components[0].param_size = sizeof wide[0];
    expect_accepted("wide parameters");
    assert_string_equal(lsa_param_at(&components[0], 1)->name, "b");
    assert_true(lsa_param_at(&components[0], 1)->default_value == 3.0);
    /* validation walks the table with the same stride: a defect in entry
     * 1 is found there */
    wide[1].p.name = "b b";
    lsa_diag diag;
    lsa_diag_init(&diag);
    lsa_registry *r = lsa_registry_new();
    assert_int_equal(lsa_registry_add(r, entry, "wide", &diag), -1);
    expect_warning(&diag, "wide", "a parameter lacks a valid name, unit or doc");
    lsa_registry_close(r);
    lsa_diag_free(&diag);
}

/* At the caps themselves: 1024 distinct parameters, and entries of 4096
 * bytes, are accepted; 1024 with one name repeated (first and last, far
 * apart once sorted by nothing but name) are not. */
static void parameter_caps_are_inclusive(void **state)
{
    (void)state;
    static lamsa_param many[1024];
    static char names[1024][8];
    for (int i = 0; i < 1024; i++) {
        snprintf(names[i], sizeof names[i], "p%d", i);
        many[i] = (lamsa_param){names[i], "1", 0.0, 0.0, 1.0, 0u, "doc"};
    }
    reset(LAMSA_KIND_SPRING);
    components[0].params = many;
    components[0].param_count = 1024;
    expect_accepted("1024 parameters");
    many[1023].name = "p0";
    lsa_diag diag;
    lsa_diag_init(&diag);
    lsa_registry *r = lsa_registry_new();
    assert_non_null(r);
    assert_int_equal(lsa_registry_add(r, entry, "<repeated>", &diag), -1);
    expect_warning(&diag, "<repeated>", ": two parameters have the same name");
    expect_counts(&diag, 1, 0);
    lsa_registry_close(r);
    lsa_diag_free(&diag);
    static union {
        lamsa_param p;
        char bytes[4096];
    } wide[2];
    wide[0].p = good_params[0];
    wide[1].p = good_params[1];
    reset(LAMSA_KIND_SPRING);
    components[0].params = &wide[0].p;
    components[0].param_size = sizeof wide[0];
    assert_int_equal(sizeof wide[0], 4096);
    expect_accepted("4096-byte parameters");
}

/* Enumeration: indices 0, 1, ... until NULL; a refused component does not
 * stop the others, and messages give its index. */
static void enumeration_goes_past_a_refused_component(void **state)
{
    (void)state;
    for (int bad_first = 0; bad_first < 2; bad_first++) {
        reset(LAMSA_KIND_SPRING);
        lamsa_component good = good_component(LAMSA_KIND_MOTOR, "good_motor");
        lamsa_component bad = good_component(LAMSA_KIND_SPRING, "bad_spring");
        bad.create = NULL;
        components[0] = bad_first ? bad : good;
        components[1] = bad_first ? good : bad;
        ncomponents = 2;
        lsa_diag diag;
        lsa_diag_init(&diag);
        lsa_registry *r = lsa_registry_new();
        assert_int_equal(lsa_registry_add(r, entry, "two", &diag), 0);
        assert_int_equal(lsa_registry_count(r), 1);
        assert_non_null(lsa_registry_find(r, "good_motor", NULL));
        expect_warning(&diag, "two",
                       bad_first ? "component 0 ('bad_spring'" : "component 1 ('bad_spring'",
                       CREATE_PROBLEM);
        expect_counts(&diag, 1, 0);
        lsa_registry_close(r);
        lsa_diag_free(&diag);
    }
    /* both valid: both indexed */
    reset(LAMSA_KIND_SPRING);
    components[1] = good_component(LAMSA_KIND_LOAD, "second_component");
    ncomponents = 2;
    expect_accepted("two valid");
    ncomponents = 1;
}

/* Two entries (files) defining one name: the second is refused, the
 * message names both labels. */
static void duplicate_across_entries(void **state)
{
    (void)state;
    reset(LAMSA_KIND_SPRING);
    lsa_diag diag;
    lsa_diag_init(&diag);
    lsa_registry *r = lsa_registry_new();
    assert_int_equal(lsa_registry_add(r, entry, "first.so", &diag), 0);
    assert_int_equal(lsa_registry_add(r, entry, "second.so", &diag), -1);
    expect_error(&diag, "second.so",
                 "component 'tested' is defined twice: in first.so and in second.so");
    expect_counts(&diag, 1, 1);
    const char *path = NULL;
    assert_non_null(lsa_registry_find(r, "tested", &path));
    assert_string_equal(path, "first.so");
    lsa_registry_close(r);
    lsa_diag_free(&diag);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(each_defect_is_refused_with_its_message),
        cmocka_unit_test(valid_components_are_accepted),
        cmocka_unit_test(parameter_stride_is_param_size),
        cmocka_unit_test(parameter_caps_are_inclusive),
        cmocka_unit_test(enumeration_goes_past_a_refused_component),
        cmocka_unit_test(duplicate_across_entries),
    };
    return cmocka_run_group_tests_name("descriptor validation", tests, NULL, NULL);
}
