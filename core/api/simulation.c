/* simulation.c — the C API's simulations (<lamsa/lamsa.h>): made of
 * components by name or of a model file's spec, their parameter values and
 * solver settings set and read by name (runs: run.c). */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/param_check.h"
#include "base/suggest.h"
#include "api/simulation.h"

static void uninstantiate(lamsa_simulation *sim)
{
    if (sim->instantiated) lsa_system_destroy(&sim->system);
    sim->instantiated = 0;
    sim->ran[0] = sim->ran[1] = 0;
}

static void simulation_free(lamsa_simulation *sim)
{
    uninstantiate(sim);
    lsa_workspace_free(sim->workspace);
    lsa_api_series_free(&sim->series[LAMSA_SYSTEM_LAMSA]);
    lsa_api_series_free(&sim->series[LAMSA_SYSTEM_DIRECT]);
    for (int r = 0; r < LSA_ROLE_COUNT; r++) free(sim->values[r]);
    lsa_diag_free(&sim->diag);
    free(sim);
}

/* A parameter the plugin must be given (REQUIRED) still unset (NaN). */
static int report_unset(lamsa_simulation *sim)
{
    for (int r = 0; r < LSA_ROLE_COUNT; r++)
        for (uint32_t i = 0; i < sim->component[r]->param_count; i++) {
            const lamsa_param *p = lsa_param_at(sim->component[r], i);
            if ((p->flags & LAMSA_PARAM_REQUIRED) && isnan(sim->values[r][i]))
                lsa_diag_error(&sim->diag, NOWHERE,
                               "missing required parameter '%s' in %s (%s): set %s.%s", p->name,
                               lsa_role_name((lsa_role)r), sim->component[r]->name,
                               lsa_role_name((lsa_role)r), p->name);
        }
    return sim->diag.errors ? -1 : 0;
}

/* Creates the instances of the current values, if not yet done. */
int lsa_api_instantiate(lamsa_simulation *sim)
{
    if (sim->instantiated) return 0;
    if (report_unset(sim) != 0) return -1;
    lsa_system_spec spec;
    for (int r = 0; r < LSA_ROLE_COUNT; r++) {
        spec.component[r] = sim->component[r];
        spec.values[r] = sim->values[r];
        spec.file[r] = sim->file[r];
    }
    if (lsa_system_create(&sim->system, &spec, &sim->diag) != 0) return -1;
    sim->instantiated = 1;
    return 0;
}

static int copy_values(lamsa_simulation *sim, const lsa_system_spec *spec)
{
    for (int r = 0; r < LSA_ROLE_COUNT; r++) {
        uint32_t n = spec->component[r]->param_count;
        sim->component[r] = spec->component[r];
        sim->file[r] = spec->file[r];
        sim->values[r] = malloc((n ? n : 1) * sizeof(double));
        if (!sim->values[r]) return -1;
        if (n) memcpy(sim->values[r], spec->values[r], n * sizeof(double));
    }
    return 0;
}

lamsa_simulation *lsa_api_simulation_new(lamsa_context *ctx, const lsa_system_spec *spec,
                                         const lsa_solver_settings *settings, lsa_api_origin origin)
{
    lamsa_simulation *sim = calloc(1, sizeof *sim);
    if (!sim) return NULL;
    sim->ctx = ctx;
    sim->origin = origin;
    sim->solver = *settings;
    lsa_diag_init(&sim->diag);
    /* a model file's instances are made now, so that load reports their
     * errors; components' at the first run, when required values are set */
    int made = copy_values(sim, spec) == 0 && (sim->workspace = lsa_workspace_new()) != NULL &&
               (origin == LSA_API_COMPONENTS || lsa_api_instantiate(sim) == 0);
    lsa_api_hand_on(ctx, &sim->diag);
    if (!made) {
        simulation_free(sim);
        return NULL;
    }
    return sim;
}

/* ---- components without a model file ---- */

/* A component's parameter values before any set: the defaults, NaN for a
 * parameter without one (REQUIRED: set before a run; DERIVED: the plugin
 * derives it). */
static double *default_values(const lamsa_component *c)
{
    double *v = malloc((c->param_count ? c->param_count : 1) * sizeof *v);
    for (uint32_t i = 0; v && i < c->param_count; i++) {
        const lamsa_param *p = lsa_param_at(c, i);
        v[i] = (p->flags & (LAMSA_PARAM_REQUIRED | LAMSA_PARAM_DERIVED)) ? NAN : p->default_value;
    }
    return v;
}

static const char *component_name(const lamsa_components *components, lsa_role role)
{
    const char *const names[LSA_ROLE_COUNT] = {components->loading_motor,
                                               components->unlatching_motor, components->spring,
                                               components->latch, components->load};
    return names[role];
}

/* Chooses the five components; 0, or -1 after reporting into diag. */
static int choose(const lsa_registry *reg, const lamsa_components *components,
                  lsa_system_spec *spec, lsa_diag *diag)
{
    for (int r = 0; r < LSA_ROLE_COUNT; r++) {
        const char *name = component_name(components, (lsa_role)r);
        if (!name)
            lsa_diag_error(diag, NOWHERE, "no component named for %s; %s",
                           lsa_role_name((lsa_role)r), "lamsa_components names all five");
        else
            spec->component[r] =
                lsa_registry_choose(reg, (lsa_role)r, name, NOWHERE, diag, &spec->file[r]);
    }
    return diag->errors ? -1 : 0;
}

API_EXPORT lamsa_simulation *lamsa_simulation_new(lamsa_context *ctx,
                                                  const lamsa_components *components)
{
    lsa_diag diag;
    lsa_diag_init(&diag);
    lsa_system_spec spec = {0};
    lamsa_simulation *sim = NULL;
    if (choose(lsa_api_registry(ctx), components, &spec, &diag) == 0) {
        int have_values = 1;
        for (int r = 0; r < LSA_ROLE_COUNT; r++)
            have_values &= (spec.values[r] = default_values(spec.component[r])) != NULL;
        lsa_solver_settings settings;
        lsa_solver_settings_default(&settings);
        if (have_values) sim = lsa_api_simulation_new(ctx, &spec, &settings, LSA_API_COMPONENTS);
        for (int r = 0; r < LSA_ROLE_COUNT; r++) free((double *)spec.values[r]);
    }
    lsa_api_hand_on(ctx, &diag);
    return sim;
}

/* ---- parameters by name: "ROLE.PARAMETER" or "solver.SETTING" ---- */

typedef struct named_value {
    int role;  /* -1: a solver setting */
    int index; /* parameter or setting */
} named_value;

/* "; did you mean 'latch.radius'?" for a near miss of a parameter. */
static void suggest_name(const lamsa_simulation *sim, const char *name, lsa_text *t)
{
    lsa_param_names pool;
    lsa_param_names_init(&pool, sim->component);
    const char *near = lsa_suggest(name, &pool.names);
    if (near) lsa_text_addf(t, "; did you mean '%s'?", near);
    lsa_param_names_free(&pool);
}

static int unknown_name(lamsa_simulation *sim, const char *name)
{
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "unknown parameter ");
    lsa_text_quote(&t, name, strlen(name));
    lsa_text_addf(&t, " (expected ROLE.PARAMETER or solver.SETTING)");
    suggest_name(sim, name, &t);
    lsa_diag_error(&sim->diag, NOWHERE, "%s", lsa_text_str(&t));
    return -1;
}

static int find_name(lamsa_simulation *sim, const char *name, named_value *out)
{
    const char *dot = strchr(name, '.');
    if (!dot) return unknown_name(sim, name);
    char section[32];
    size_t n = (size_t)(dot - name);
    if (n >= sizeof section) return unknown_name(sim, name);
    memcpy(section, name, n);
    section[n] = '\0';
    if (strcmp(section, "solver") == 0) {
        out->role = -1;
        out->index = lsa_solver_setting_find(dot + 1);
        if (out->index >= 0) return 0;
        lsa_solver_setting_unknown(&sim->diag, NOWHERE, dot + 1);
        return -1;
    }
    out->role = lsa_role_of_name(section);
    out->index = out->role < 0 ? -1 : lsa_param_index(sim->component[out->role], dot + 1);
    return out->index < 0 ? unknown_name(sim, name) : 0;
}

static lsa_param_rule rule_of(const lamsa_simulation *sim, named_value nv)
{
    if (nv.role < 0) return lsa_solver_setting_rule(nv.index);
    return (lsa_param_rule){lsa_param_at(sim->component[nv.role], (uint32_t)nv.index), 0};
}

/* A name-valued setting given a number, or a number-valued one a name. */
static int wrong_kind(lamsa_simulation *sim, const char *name, int is_name)
{
    lsa_diag_error(&sim->diag, NOWHERE,
                   is_name ? "%s takes a name, not a number: set it with lamsa_simulation_set_name"
                           : "%s takes a number: set it with lamsa_simulation_set",
                   name);
    return -1;
}

static int set_value(lamsa_simulation *sim, const char *name, double value)
{
    named_value nv;
    if (find_name(sim, name, &nv) != 0) return -1;
    if (nv.role < 0 && lsa_solver_setting_is_name(nv.index)) return wrong_kind(sim, name, 1);
    if (nv.role >= 0 && sim->origin == LSA_API_MODEL_FILE) {
        lsa_diag_error(&sim->diag, NOWHERE,
                       "%s: a simulation of a model file takes its component parameters from "
                       "the file (give overrides to lamsa_simulation_load); only solver "
                       "settings can be set",
                       name);
        return -1;
    }
    lsa_diag why;
    lsa_diag_init(&why);
    if (lsa_value_check(value, rule_of(sim, nv), &why) != 0) {
        lsa_text t;
        lsa_text_init(&t);
        lsa_text_number(&t, value);
        lsa_diag_error(&sim->diag, NOWHERE, "%s: %s %s", name, lsa_text_str(&t),
                       lsa_diag_last_error(&why));
        lsa_diag_free(&why);
        return -1;
    }
    if (nv.role < 0) {
        lsa_solver_setting_store(&sim->solver, nv.index, value);
    } else {
        sim->values[nv.role][nv.index] = value;
        uninstantiate(sim); /* the next run creates instances of the new values */
    }
    sim->ran[0] = sim->ran[1] = 0;
    return 0;
}

API_EXPORT int lamsa_simulation_set(lamsa_simulation *sim, const char *name, double value)
{
    int rc = set_value(sim, name, value);
    lsa_api_hand_on(sim->ctx, &sim->diag);
    return rc;
}

static int set_name(lamsa_simulation *sim, const char *name, const char *value)
{
    named_value nv;
    if (find_name(sim, name, &nv) != 0) return -1;
    if (nv.role >= 0 || !lsa_solver_setting_is_name(nv.index)) return wrong_kind(sim, name, 0);
    if (lsa_solver_setting_store_name(&sim->solver, nv.index, value) != 0) {
        lsa_solver_setting_bad_name(&sim->diag, NOWHERE, nv.index, value, "no name");
        return -1;
    }
    sim->ran[0] = sim->ran[1] = 0;
    return 0;
}

API_EXPORT int lamsa_simulation_set_name(lamsa_simulation *sim, const char *name, const char *value)
{
    int rc = value ? set_name(sim, name, value) : -1;
    if (!value) lsa_diag_error(&sim->diag, NOWHERE, "%s: no value (NULL)", name);
    lsa_api_hand_on(sim->ctx, &sim->diag);
    return rc;
}

API_EXPORT const char *lamsa_simulation_get_name(lamsa_simulation *sim, const char *name)
{
    named_value nv;
    int rc = find_name(sim, name, &nv);
    if (rc == 0 && (nv.role >= 0 || !lsa_solver_setting_is_name(nv.index)))
        rc = wrong_kind(sim, name, 0);
    lsa_api_hand_on(sim->ctx, &sim->diag);
    return rc == 0 ? lsa_solver_setting_name_value(&sim->solver, nv.index) : NULL;
}

API_EXPORT int lamsa_simulation_get(lamsa_simulation *sim, const char *name, double *value)
{
    named_value nv;
    int rc = find_name(sim, name, &nv);
    if (rc == 0 && nv.role < 0 && lsa_solver_setting_is_name(nv.index))
        rc = wrong_kind(sim, name, 1);
    lsa_api_hand_on(sim->ctx, &sim->diag);
    if (rc != 0) return -1;
    *value = nv.role < 0 ? lsa_solver_setting_value(&sim->solver, nv.index)
                         : sim->values[nv.role][nv.index];
    return 0;
}

API_EXPORT void lamsa_simulation_free(lamsa_simulation *sim)
{
    if (sim) simulation_free(sim);
}
