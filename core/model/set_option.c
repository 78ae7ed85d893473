/* set_option.c — --set "section.parameter=value": a parameter of a
 * component section or a solver setting, overriding the file.  The value is
 * read exactly as a plain YAML scalar in the file would be.  A section's
 * plugin cannot be changed this way (its parameters would no longer fit). */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "loader.h"
#include "base/suggest.h"

#define SOLVER "solver"

typedef struct set_parts {
    char *section;
    char *param;
    char *value;
} set_parts;

static char *trim(char *s)
{
    while (isspace((unsigned char)*s)) s++;
    size_t n = strlen(s);
    while (n > 0 && isspace((unsigned char)s[n - 1])) s[--n] = '\0';
    return s;
}

/* Splits a copy `buf` of the option in place; 0 if well formed. */
static int split(char *buf, set_parts *parts)
{
    char *eq = strchr(buf, '=');
    if (!eq) return -1;
    *eq = '\0';
    char *dot = strchr(buf, '.');
    if (!dot) return -1;
    *dot = '\0';
    parts->section = trim(buf);
    parts->param = trim(dot + 1);
    parts->value = trim(eq + 1);
    return parts->section[0] && parts->param[0] ? 0 : -1;
}

/* Longest option echoed whole in a label, in bytes. */
#define LABEL_OPTION_MAX 64

/* "--set 'OPTION'" (a long OPTION shortened: the message after it says
 * what is wrong), kept by the model for the positions of its values. */
static const char *make_label(lsa_loader *ld, const char *option)
{
    lsa_model *m = ld->model;
    size_t n = LABEL_OPTION_MAX + sizeof "--set '...'";
    char *label = malloc(n);
    char **grown = realloc(m->set_labels, (m->set_label_count + 1) * sizeof *grown);
    if (grown) m->set_labels = grown;
    if (!label || !grown) {
        free(label);
        return NULL;
    }
    if (strlen(option) <= LABEL_OPTION_MAX)
        snprintf(label, n, "--set '%s'", option);
    else
        snprintf(label, n, "--set '%.*s...'", LABEL_OPTION_MAX, option);
    m->set_labels[m->set_label_count++] = label;
    return label;
}

static void unknown_section(lsa_loader *ld, const char *name, lsa_pos pos)
{
    lsa_names names;
    lsa_names_init(&names);
    for (int r = 0; r < LSA_ROLE_COUNT; r++) lsa_names_add(&names, lsa_role_name((lsa_role)r));
    lsa_names_add(&names, SOLVER);
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "unknown section ");
    lsa_text_quote(&t, name, strlen(name));
    lsa_text_suggestion(&t, name, &names, "sections");
    lsa_names_free(&names);
    lsa_diag_error(ld->diag, pos, "%s", lsa_text_str(&t));
}

static void set_role_param(lsa_loader *ld, lsa_role role, const set_parts *parts, lsa_pos pos)
{
    const lsa_model_component *mc = &ld->model->component[role];
    if (strcmp(parts->param, "plugin") == 0) {
        lsa_diag_error(ld->diag, pos,
                       "--set cannot change the plugin of %s (its "
                       "parameters would not fit); edit 'plugin:' in the "
                       "model file instead",
                       lsa_role_name(role));
        return;
    }
    if (!mc->desc || !mc->values) return; /* the section's own error has been reported */
    int index = lsa_role_param_find(ld, role, parts->param, pos);
    if (index < 0) return;
    lsa_value_src src = {pos, parts->value, NULL, 0, 0};
    lsa_role_param_assign(ld, role, index, &src);
}

static void apply_parts(lsa_loader *ld, const set_parts *parts, lsa_pos pos)
{
    if (strcmp(parts->section, SOLVER) == 0) {
        lsa_value_src src = {pos, parts->value, NULL, 0, 0};
        lsa_solver_assign(ld, parts->param, pos, &src);
        return;
    }
    int role = lsa_role_of_name(parts->section);
    if (role < 0)
        unknown_section(ld, parts->section, pos);
    else
        set_role_param(ld, (lsa_role)role, parts, pos);
}

static void apply_one(lsa_loader *ld, const char *option)
{
    const char *label = make_label(ld, option);
    char *buf = lsa_copy_string(option);
    if (!label || !buf) {
        free(buf);
        lsa_diag_error(ld->diag, (lsa_pos){NULL, 0, 0}, "out of memory");
        return;
    }
    lsa_pos pos = {label, 0, 0};
    set_parts parts;
    if (split(buf, &parts) == 0)
        apply_parts(ld, &parts, pos);
    else
        lsa_diag_error(ld->diag, pos,
                       "expected SECTION.PARAMETER=VALUE (e.g. latch.mu=0.1 "
                       "or solver.rtol=1e-6)");
    free(buf);
}

void lsa_sets_apply(lsa_loader *ld, const char *const *sets, size_t nsets)
{
    for (size_t i = 0; i < nsets; i++)
        if (sets && sets[i]) apply_one(ld, sets[i]);
}
