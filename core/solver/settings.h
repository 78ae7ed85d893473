/* settings.h — how the solver integrates (model.md §7's default tolerances;
 * docs/solver.md): its one settings type, filled by whoever builds the run
 * (a model file's solver: section, the C API). */
#ifndef LSA_SETTINGS_H
#define LSA_SETTINGS_H

#include "base/diag.h"
#include "base/param_check.h"
#include "solver/integrator.h"

typedef struct lsa_solver_settings {
    double rtol;                       /* relative tolerance (model.md §7 default 1e-8)       */
    double atol;                       /* absolute tolerance (model.md §7 default 1e-12)      */
    long max_steps;                    /* integrator steps per simulation                 */
    long max_evaluations;              /* evaluations of the equations of motion per
                                          simulation; 0: scaled to the model
                                          (solver/budget.c)                          */
    int samples;                       /* time-series rows per phase                      */
    const lsa_integrator_type *method; /* the integrator backend        */
} lsa_solver_settings;

/* The settings as a table of parameters (solver/settings.c): each has a
 * name ("rtol", ...), a default, a range and a doc, like a plugin's. */
void lsa_solver_settings_default(lsa_solver_settings *s);
/* Index of the setting `name`, or -1. */
int lsa_solver_setting_find(const char *name);
/* Setting `index` as values are checked against it. */
lsa_param_rule lsa_solver_setting_rule(int index);
void lsa_solver_setting_store(lsa_solver_settings *s, int index, double v);
double lsa_solver_setting_value(const lsa_solver_settings *s, int index);
/* Reports at pos that `name` is no setting, suggesting the nearest. */
void lsa_solver_setting_unknown(lsa_diag *diag, lsa_pos pos, const char *name);

/* Settings whose value is a name, not a number (method: a backend of
 * lsa_integrator_types).  Their rule is not for checking numbers. */
int lsa_solver_setting_is_name(int index);
/* Stores the value named `text`; 0, or -1 if setting `index` has no value
 * of that name (nothing changed). */
int lsa_solver_setting_store_name(lsa_solver_settings *s, int index, const char *text);
/* The name of the current value. */
const char *lsa_solver_setting_name_value(const lsa_solver_settings *s, int index);
/* Reports at pos that `text` (or, if NULL, a value of this `kind`: "a
 * mapping") is no value of the name-valued setting `index`, naming the
 * values it takes. */
void lsa_solver_setting_bad_name(lsa_diag *diag, lsa_pos pos, int index, const char *text,
                                 const char *kind);

#endif
