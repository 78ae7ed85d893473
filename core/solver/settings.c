/* settings.c — the solver's settings as a table of parameters (name,
 * default, range, doc; docs/solver.md), read by name from a model file's
 * solver: section, --set solver.NAME and the C API. */
#include "solver/settings.h"

#include <string.h>

#include "base/suggest.h"

enum { RTOL, ATOL, MAX_STEPS, MAX_EVALUATIONS, SAMPLES, METHOD, SETTING_COUNT };

#define INT_LIMIT 2147483647.0
#define ATOL_LIMIT 1e-3

typedef struct setting {
    lamsa_param param;
    int integer;
    const char *default_name; /* a setting whose value is a name: its
                                 default (NULL: a number)            */
} setting;

static const setting settings[SETTING_COUNT] = {
    [RTOL] = {{"rtol", "", 1e-8, 0.0, 1.0, LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_MAX_EXCLUSIVE,
               "Relative tolerance of the integrator."},
              0,
              NULL},
    /* The states are SI lengths and velocities (m, m/s) of millimetre
     * and m/s scale: a tolerance of a millimetre or more accepts any
     * answer. */
    [ATOL] = {{"atol", "", 1e-12, 0.0, ATOL_LIMIT,
               LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_MAX_EXCLUSIVE,
               "Absolute tolerance of the integrator, in the states' SI units (m, m/s)."},
              0,
              NULL},
    [MAX_STEPS] = {{"max_steps", "", 1e6, 1.0, INT_LIMIT, 0,
                    "Most integrator steps per simulation (all its phases)."},
                   1,
                   NULL},
    [MAX_EVALUATIONS] = {{"max_evaluations", "", 0.0, 0.0, 9.0e15, 0,
                          "Most evaluations of the equations of motion per simulation "
                          "(integrator stages, events, extrema); 0: scaled to the model."},
                         1,
                         NULL},
    [SAMPLES] = {{"samples", "", 200.0, 2.0, INT_LIMIT, 0, "Time-series rows per phase."}, 1, NULL},
    [METHOD] = {{"method", "", 0.0, 0.0, 0.0, 0,
                 "Integrator backend: arkode (SUNDIALS ARKODE) or dopri5 (lamsa's own "
                 "Dormand-Prince 5(4))."},
                0,
                "dopri5"},
};

void lsa_solver_setting_store(lsa_solver_settings *s, int index, double v)
{
    switch (index) {
    case RTOL: s->rtol = v; break;
    case ATOL: s->atol = v; break;
    case MAX_STEPS: s->max_steps = (long)v; break;
    case MAX_EVALUATIONS: s->max_evaluations = (long)v; break;
    case SAMPLES: s->samples = (int)v; break;
    default: break;
    }
}

void lsa_solver_settings_default(lsa_solver_settings *s)
{
    for (int i = 0; i < SETTING_COUNT; i++) {
        if (settings[i].default_name)
            lsa_solver_setting_store_name(s, i, settings[i].default_name);
        else
            lsa_solver_setting_store(s, i, settings[i].param.default_value);
    }
}

int lsa_solver_setting_find(const char *name)
{
    for (int i = 0; i < SETTING_COUNT; i++)
        if (strcmp(settings[i].param.name, name) == 0) return i;
    return -1;
}

void lsa_solver_setting_unknown(lsa_diag *diag, lsa_pos pos, const char *name)
{
    lsa_names names;
    lsa_names_init(&names);
    for (int i = 0; i < SETTING_COUNT; i++) lsa_names_add(&names, settings[i].param.name);
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "unknown setting ");
    lsa_text_quote(&t, name, strlen(name));
    lsa_text_addf(&t, " in solver");
    lsa_text_suggestion(&t, name, &names, "settings");
    lsa_names_free(&names);
    lsa_diag_error(diag, pos, "%s", lsa_text_str(&t));
}

lsa_param_rule lsa_solver_setting_rule(int index)
{
    return (lsa_param_rule){&settings[index].param, settings[index].integer};
}

double lsa_solver_setting_value(const lsa_solver_settings *s, int index)
{
    switch (index) {
    case RTOL: return s->rtol;
    case ATOL: return s->atol;
    case MAX_STEPS: return (double)s->max_steps;
    case MAX_EVALUATIONS: return (double)s->max_evaluations;
    case SAMPLES: return s->samples;
    default: return 0.0;
    }
}

int lsa_solver_setting_is_name(int index) { return settings[index].default_name != NULL; }

int lsa_solver_setting_store_name(lsa_solver_settings *s, int index, const char *text)
{
    const lsa_integrator_type *type = index == METHOD ? lsa_integrator_type_find(text) : NULL;
    if (!type) return -1;
    s->method = type;
    return 0;
}

const char *lsa_solver_setting_name_value(const lsa_solver_settings *s, int index)
{
    return index == METHOD ? s->method->name : "";
}

void lsa_solver_setting_bad_name(lsa_diag *diag, lsa_pos pos, int index, const char *text,
                                 const char *kind)
{
    lsa_names names;
    lsa_names_init(&names);
    for (int i = 0; index == METHOD && i < LSA_INTEGRATOR_TYPE_COUNT; i++)
        lsa_names_add(&names, lsa_integrator_types[i]->name);
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "%s in solver: expected one of ", settings[index].param.name);
    lsa_text_names(&t, &names);
    lsa_text_addf(&t, ", got ");
    if (text) {
        lsa_text_quote(&t, text, strlen(text));
        const char *near = lsa_suggest(text, &names);
        if (near) lsa_text_addf(&t, "; did you mean '%s'?", near);
    } else {
        lsa_text_addf(&t, "%s", kind);
    }
    lsa_names_free(&names);
    lsa_diag_error(diag, pos, "%s", lsa_text_str(&t));
}
